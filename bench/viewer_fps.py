#!/usr/bin/env python3
"""Frames per second of `orbit view` at 1280x720 under Xvfb on lavapipe: the default scene and the
Stanford bunny (../shared/models, when present), at the scene's 4 samples and at 1. Each run
replays a script that drags the camera round for FRAMES frames (one step a frame: the camera moves
in every frame, as the issue measures it) and quits, with --timings, which prints the frames drawn,
the frames/s of the whole loop and the per-frame medians of its two halves: posing and drawing
offscreen, then the blit, readout and present. The median of REPEAT runs is reported against the
targets: issue 13 asks 60 frames/s for the default scene and 30 for the bunny while the camera moves
(issue 6 asked 40 for the bunny).
  bench/viewer_fps.py [--orbit build/bin/orbit] [--repeat 3] [--frames 120]"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
RESULT = re.compile(r"(\d+) frames in ([\d.]+) s \(([\d.]+) frames/s\)")
STAGES = re.compile(r"pose and draw ([\d.]+), blit, readout and present ([\d.]+)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbit", default="build/bin/orbit")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--frames", type=int, default=120)
    args = ap.parse_args()
    if not shutil.which("Xvfb"):
        print("viewer_fps: Xvfb is not installed (scripts/setup.sh installs it), nothing to measure")
        return 0
    print(bench_device.describe(args.orbit))
    scenes = [("default scene", [], 60)]
    if BUNNY.is_file():
        scenes.append(("stanford-bunny.obj", [str(BUNNY)], 30))
    sys.path.insert(0, str(HERE))
    import render_vs_f3d  # noqa: E402  (its Xvfb start-up)
    xvfb, display = render_vs_f3d.start_xvfb(1920, 1080)
    try:
        with tempfile.TemporaryDirectory(prefix="viewer_fps.") as tmp:
            script = Path(tmp) / "drag.txt"
            script.write_text(f"drag 320 360 960 360 steps {args.frames}\nquit\n")
            env = dict(os.environ, DISPLAY=display, XDG_RUNTIME_DIR=tmp)
            print(f"orbit view at 1280x720 under Xvfb, {args.frames} frames a run, median of {args.repeat}")
            print(f"{'scene':<20} {'samples':>7} {'frames/s':>9} {'ms/frame':>9} {'draw':>6} {'present':>8}  target")
            for name, scene_args, target in scenes:
                for samples in ("4", "1"):
                    cmd = [args.orbit, "view", *scene_args, "--size", "1280x720", "--samples", samples,
                           "--script", str(script), "--timings"]
                    runs = []  # (frames/s, draw ms, present ms)
                    for _ in range(args.repeat + 1):  # the first run warms the shader cache
                        proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
                        match, stages = RESULT.search(proc.stderr), STAGES.search(proc.stderr)
                        if proc.returncode != 0 or not match or not stages:
                            sys.exit(f"viewer_fps: {' '.join(cmd)} failed:\n{proc.stderr}")
                        runs.append((float(match.group(3)), float(stages.group(1)), float(stages.group(2))))
                    fps, draw, present = sorted(runs[1:])[len(runs[1:]) // 2]  # the median run
                    verdict = "PASS" if fps >= target else "MISS"
                    print(f"{name:<20} {samples:>7} {fps:>9.1f} {1000 / fps:>9.1f} {draw:>6.1f} {present:>8.1f}"
                          f"  >= {target} {verdict}")
    finally:
        xvfb.terminate()
        xvfb.wait()
    return 0


if __name__ == "__main__":
    sys.exit(main())
