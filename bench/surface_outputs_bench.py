#!/usr/bin/env python3
"""What the surface outputs cost a turntable (issue 15): `orbit turntable MODEL --size 1024x1024
--frames N --timings` of the Stanford bunny with colour alone, and with `--outputs
color,depth,normal,mask` for each `--exr-compression` (rle, the default; none; zip), measured in
one run, the configurations interleaved round by round so that the machine's load falls on all
of them alike. Prints per configuration the median whole-command time, the per-frame medians from
--timings (draw, readback, the encoding thread's time, the frame's wall time), the bytes written a
frame, and the frame's wall time against colour alone (the target: at most 1.5).
  bench/surface_outputs_bench.py [--orbit build/bin/orbit] [--repeat 3] [--frames 12] [--model M.obj]"""
import argparse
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
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
PER_FRAME = re.compile(r"draw ([\d.]+), readback ([\d.]+), encoding and writing ([\d.]+).*wall ([\d.]+) =")
CONFIGS = [
    ("colour only", []),
    ("all, rle", ["--outputs", "color,depth,normal,mask"]),
    ("all, none", ["--outputs", "color,depth,normal,mask", "--exr-compression", "none"]),
    ("all, zip", ["--outputs", "color,depth,normal,mask", "--exr-compression", "zip"]),
]


def fail(message):
    print(f"surface_outputs_bench: {message}", file=sys.stderr)
    sys.exit(1)


def run(cmd, env, out):
    subprocess.run(["rm", "-rf", str(out)], check=True)
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        fail(f"failed (exit status {proc.returncode}): {' '.join(cmd)}\n{proc.stderr}".rstrip())
    match = PER_FRAME.search(proc.stderr)
    if not match:
        fail(f"no per-frame timings in the output of {' '.join(cmd)}:\n{proc.stderr}")
    written = sum(f.stat().st_size for f in out.iterdir() if f.name.startswith("frame_"))
    return seconds, [float(v) for v in match.groups()], written


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbit", default="build/bin/orbit")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frames", type=int, default=12)
    ap.add_argument("--model", type=Path, default=BUNNY)
    args = ap.parse_args()
    if not args.model.is_file():
        print(f"surface_outputs_bench: {args.model} not found, nothing to measure")
        return 0
    print(bench_device.describe(args.orbit))
    with tempfile.TemporaryDirectory(prefix="surface_outputs_bench.") as tmp:
        tmp = Path(tmp)
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        env["XDG_RUNTIME_DIR"] = str(tmp)
        out = tmp / "frames"
        base = [args.orbit, "turntable", str(args.model), "-o", str(out), "--frames", str(args.frames), "--size",
                "1024x1024", "--timings", "-q", "--poses", "none"]
        results = {name: [] for name, _ in CONFIGS}
        for name, extra in CONFIGS:
            run(base + extra, env, out)  # warm-up: page cache, Mesa's shader cache
        for _ in range(args.repeat):
            for name, extra in CONFIGS:
                results[name].append(run(base + extra, env, out))

    print(f"{args.model.name}, {args.frames} frames at 1024x1024, 4 samples, {args.repeat} interleaved runs each")
    print(f"{'configuration':<13} {'command s':>9} {'draw':>6} {'readback':>8} {'encode':>6} {'frame':>6}"
          f" {'MB/frame':>8}  frame / colour only")
    colour = None
    for name, _ in CONFIGS:
        runs = results[name]
        med = statistics.median(r[0] for r in runs)
        draw, readback, encode, frame = (statistics.median(r[1][i] for r in runs) for i in range(4))
        megabytes = runs[0][2] / args.frames / 1e6
        colour = colour or frame
        ratio = frame / colour
        verdict = "" if name == "colour only" else ("PASS" if ratio <= 1.5 else "MISS")
        print(f"{name:<13} {med:>9.2f} {draw:>6.1f} {readback:>8.1f} {encode:>6.1f} {frame:>6.1f} {megabytes:>8.2f}"
              f"  {ratio:.2f} {verdict}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
