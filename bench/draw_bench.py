#!/usr/bin/env python3
"""Steady draw of the Stanford bunny framed at 1024x1024 (issue 13), side by side in one run:
the plain baseline (bench/plain_draw.cpp: position and normal, Lambert, UNORM, D32, culled and
two-sided, 1 and 4 samples, the triangles in the vertex-cache order sequences draw them in) and Orbit's own draw (`orbit turntable --timings`, the per-frame
draw median after the first frame), at 1 and 4 samples. Prints each figure and the two ratios
the issue sets targets for: Orbit's 1-sample draw against the plain culled draw (<= 1.5), and
Orbit's 4-sample draw against its 1-sample draw (<= 2.5). Names the Mesa it ran on.

  bench/draw_bench.py [--build build] [--model M.obj] [--repeat 3] [--frames 12]"""
import argparse
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
PLAIN = re.compile(r"median ([\d.]+) ms")
ORBIT = re.compile(r"per frame after the first, medians \(ms\): pose [\d.]+, draw ([\d.]+)")


def output(cmd):
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"draw_bench: {' '.join(map(str, cmd))} failed ({proc.returncode}):\n{proc.stderr}")
    return proc.stdout + proc.stderr


def median_of(cmd, pattern, repeat):
    values = []
    for _ in range(repeat):
        match = pattern.search(output(cmd))
        if not match:
            sys.exit(f"draw_bench: no timing in the output of {' '.join(map(str, cmd))}")
        values.append(float(match.group(1)))
    return statistics.median(values)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=str(HERE.parent / "build"))
    parser.add_argument("--model", default=str(BUNNY))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--frames", type=int, default=12)
    args = parser.parse_args()
    if not Path(args.model).exists():
        sys.exit(f"draw_bench: {args.model} is missing (../shared/models holds the bunny)")
    bin_dir = Path(args.build) / "bin"
    orbit, plain = bin_dir / "orbit", bin_dir / "orbit_plain_draw"
    print(bench_device.describe(orbit))
    size = ["--size", "1024x1024"]
    rows = {}
    for cull in ("back", "none"):
        rows[f"plain, cull {cull}, 1 sample"] = median_of(
            [plain, args.model, *size, "--cull", cull, "--frames", "20"], PLAIN, args.repeat)
    rows["plain, cull none, 4 samples"] = median_of(
        [plain, args.model, *size, "--cull", "none", "--samples", "4", "--frames", "20"], PLAIN, args.repeat)
    with tempfile.TemporaryDirectory(prefix="orbit-draw-bench-") as tmp:
        for samples in ("1", "4"):
            cmd = [orbit, "turntable", args.model, "-o", tmp, *size, "--samples", samples, "--frames",
                   str(args.frames), "--poses", "none", "-q", "--timings"]
            rows[f"orbit, {samples} sample{'s' if samples == '4' else ''}"] = median_of(cmd, ORBIT, args.repeat)
    print(f"steady draw, medians of {args.repeat} runs (ms):")
    for name, ms in rows.items():
        print(f"  {name:32} {ms:8.2f}")
    one = rows["orbit, 1 sample"] / rows["plain, cull back, 1 sample"]
    four = rows["orbit, 4 samples"] / rows["orbit, 1 sample"]
    print(f"orbit 1 sample / plain culled:   {one:5.2f}  (target <= 1.5)")
    print(f"orbit 4 samples / orbit 1 sample: {four:5.2f}  (target <= 2.5)")


if __name__ == "__main__":
    main()
