#!/usr/bin/env python3
"""Wall time of a 36-frame 1024x1024 turntable of the Stanford bunny, `orbit turntable MODEL -o DIR
--frames 36 --size 1024x1024 --timings`, at 4 samples (the default) and at 1, measured in one run.
Prints the median and minimum whole-command time of each, and from the median run's --timings
the per-frame medians: a frame's wall time against its draw plus readback (PNG encoding runs on a
second thread, so the target is at most 1.3), and the whole command against 2 s. When f3d and
Xvfb are installed it also times one F3D render of the same model at the same size (the nearest
peer needs one process per view) and prints 36 times that, as the issue compares.
  bench/turntable_bench.py [--orbit build/bin/orbit] [--repeat 3] [--frames 36] [--model M.obj]"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
PER_FRAME = re.compile(r"draw ([\d.]+), readback ([\d.]+), encoding and writing ([\d.]+).*"
                       r"wall ([\d.]+) = ([\d.]+) x")


def fail(message, code=1):
    print(f"turntable_bench: {message}", file=sys.stderr)
    sys.exit(code)


def run_orbit(cmd, env):
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        fail(f"failed (exit status {proc.returncode}): {' '.join(cmd)}\n{proc.stderr}".rstrip())
    match = PER_FRAME.search(proc.stderr)
    if not match:
        fail(f"no per-frame timings in the output of {' '.join(cmd)}:\n{proc.stderr}")
    return seconds, [float(v) for v in match.groups()], proc.stderr


def time_f3d(model, size, tmp):
    """One F3D render of the model (after a warm-up), or None when f3d or Xvfb is missing."""
    if not (shutil.which("f3d") and shutil.which("Xvfb")):
        return None
    sys.path.insert(0, str(HERE))
    import render_vs_f3d  # noqa: E402  (its Xvfb start-up and timed run)
    width, height = size
    xvfb, display = render_vs_f3d.start_xvfb(width, height)
    try:
        env = dict(os.environ, DISPLAY=display, XDG_RUNTIME_DIR=str(tmp))
        out = tmp / "f3d.png"
        cmd = ["f3d", "--dry-run", "--quiet", f"--output={out}", f"--resolution={width},{height}", str(model)]
        render_vs_f3d.run(cmd, env, out, "f3d")
        return statistics.median(render_vs_f3d.run(cmd, env, out, "f3d") for _ in range(3))
    finally:
        xvfb.terminate()
        xvfb.wait()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbit", default="build/bin/orbit")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frames", type=int, default=36)
    ap.add_argument("--model", type=Path, default=BUNNY)
    args = ap.parse_args()
    if not args.model.is_file():
        print(f"turntable_bench: {args.model} not found, nothing to measure")
        return 0
    print(bench_device.describe(args.orbit))
    size = (1024, 1024)
    with tempfile.TemporaryDirectory(prefix="turntable_bench.") as tmp:
        tmp = Path(tmp)
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        env["XDG_RUNTIME_DIR"] = str(tmp)
        results = {}
        for samples in ("4", "1"):
            cmd = [args.orbit, "turntable", str(args.model), "-o", str(tmp / f"turn{samples}"), "--frames",
                   str(args.frames), "--size", f"{size[0]}x{size[1]}", "--samples", samples, "--timings", "-q"]
            run_orbit(cmd, env)  # warm-up: page cache, Mesa's shader cache
            results[samples] = [run_orbit(cmd, env) for _ in range(args.repeat)]
        f3d = time_f3d(args.model, size, tmp)

    print(f"{args.model.name}, {args.frames} frames at {size[0]}x{size[1]}, {args.repeat} runs each")
    print(f"{'samples':>7}  {'median (min) s':>16}  {'draw':>6}  {'readback':>8}  {'encode':>6}  {'frame':>6}"
          f"  {'frame/(draw+readback)':>21}  under 2 s")
    for samples, runs in results.items():
        walls = [r[0] for r in runs]
        middle = sorted(runs, key=lambda r: r[0])[len(runs) // 2]
        draw, readback, encode, frame, ratio = middle[1]
        med = statistics.median(walls)
        print(f"{samples:>7}  {med:>7.2f} ({min(walls):.2f})  {draw:>6.1f}  {readback:>8.1f}  {encode:>6.1f}"
              f"  {frame:>6.1f}  {ratio:>14.2f} {'PASS' if ratio <= 1.3 else 'MISS'}  "
              f"{'PASS' if med < 2.0 else 'MISS'}")
    if f3d is not None:
        print(f"f3d: {f3d:.2f} s for one view, so about {args.frames * f3d:.1f} s for {args.frames} views")
    else:
        print("f3d: not installed (apt-get install -y --no-install-recommends f3d xvfb xauth), no comparison")
    return 0


if __name__ == "__main__":
    sys.exit(main())
