#!/usr/bin/env python3
"""Memory of many instances (issue 12), measured side by side in one run:

- 2,000 built-in teapots (24.5 million posed vertices, 45 million triangles) rendered at
  512x512 with the default 4 samples and with 1: the GPU memory the scene's buffers and images
  need (from `orbit render --timings`) against the process's peak resident memory (getrusage of
  the child). The target is a ratio of at most 1.5.
- 20,000 teapots: refused (more than lavapipe's 2 GiB heap; ORBIT_DEVICE_MEMORY_LIMIT=2G makes
  any device the same) or rendered, in under one second of set-up: the whole command's wall
  time and peak memory are printed.

  bench/memory_bench.py [--orbit build/bin/orbit] [--repeat 3]"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import bench_device

HERE = Path(__file__).resolve().parent
NEEDED = re.compile(r"GPU memory \(MiB\): ([\d.]+) needed of ([\d.]+) \(([^)]*)\)")


def teapots(n, path):
    meshes = [{"mesh": "builtin:teapot", "position": [(i % 50) * 2.0, (i // 50 % 40) * 2.0, (i // 2000) * 2.0]}
              for i in range(n)]
    path.write_text(json.dumps({"meshes": meshes}))


def peak_of_one(cmd, env):
    """Wall seconds, peak resident MiB, exit status and stderr of one run. RUSAGE_CHILDREN keeps
    the largest child so far, so each run is measured by a fresh helper process."""
    code = ("import resource,subprocess,sys,time;t=time.perf_counter();"
            "p=subprocess.run(sys.argv[1:],capture_output=True,text=True);"
            "w=time.perf_counter()-t;"
            "print(w, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, p.returncode);"
            "sys.stderr.write(p.stderr)")
    proc = subprocess.run([sys.executable, "-c", code, *cmd], env=env, capture_output=True, text=True)
    wall, kib, status = proc.stdout.split()
    return float(wall), int(kib) / 1024.0, int(status), proc.stderr


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--orbit", default=str(HERE.parent / "build" / "bin" / "orbit"))
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    if not os.access(args.orbit, os.X_OK):
        sys.exit(f"memory_bench: {args.orbit} is not an executable (build first)")
    print(bench_device.describe(args.orbit))
    env = dict(os.environ, ORBIT_DEVICE_MEMORY_LIMIT="2G")
    with tempfile.TemporaryDirectory(prefix="orbit-memory-bench-") as tmp:
        tmp = Path(tmp)
        teapots(2000, tmp / "t2000.json")
        teapots(20000, tmp / "t20000.json")
        print("scene            samples  needed MiB  peak MiB  peak/needed  wall s   (medians of", args.repeat, "runs)")
        for samples in ("4", "1"):
            rows = []
            for _ in range(args.repeat):
                cmd = [args.orbit, "render", str(tmp / "t2000.json"), "--size", "512x512", "--samples", samples,
                       "-o", str(tmp / "out.png"), "--timings"]
                wall, peak, status, err = peak_of_one(cmd, env)
                match = NEEDED.search(err)
                if status != 0 or not match:
                    sys.exit(f"memory_bench: {' '.join(cmd)} failed ({status}):\n{err}")
                rows.append((float(match.group(1)), peak, wall))
            needed = statistics.median(r[0] for r in rows)
            peak = statistics.median(r[1] for r in rows)
            wall = statistics.median(r[2] for r in rows)
            print(f"2,000 teapots    {samples:>7}  {needed:10.1f}  {peak:8.1f}  {peak / needed:11.2f}  {wall:6.2f}")
        walls, peaks = [], []
        for _ in range(args.repeat):
            cmd = [args.orbit, "render", str(tmp / "t20000.json"), "--size", "512x512", "-o", str(tmp / "out20k.png")]
            wall, peak, status, err = peak_of_one(cmd, env)
            walls.append(wall)
            peaks.append(peak)
        outcome = "refused: " + err.strip() if status != 0 else "rendered"
        print(f"20,000 teapots: {statistics.median(walls):.3f} s, peak {statistics.median(peaks):.1f} MiB, exit {status}")
        print(f"  {outcome}")


if __name__ == "__main__":
    main()
