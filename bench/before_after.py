#!/usr/bin/python3
"""Two builds of orbit side by side, interleaved: a refactor must leave the time of the work alone.

Each round runs, for BEFORE then AFTER (the order swapped every other round, so that neither is
always first after a pause):
  render     orbit render BUNNY --size 1024x1024 -o OUT.png                 (the whole process)
  turntable  orbit turntable BUNNY --frames 12 --size 1024x1024 -o DIR -q   (the whole process)
  icp        orbit align SOURCE TARGET --method icp, then icp-plane (align_bench.py's 100,000-point
             clouds, its maximum distance and 50 iterations at most)
and prints, per case, each build's median and minimum over the rounds and AFTER/BEFORE of the
medians. The outputs of the two builds are compared too: the PNGs byte for byte, the ICP JSON
whole. Mesa's shader cache is on for both (its first run is a warm-up round, not counted).
  bench/before_after.py BEFORE_ORBIT AFTER_ORBIT [--rounds 5]"""
import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import align_bench
import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"


def timed(cmd):
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True)
    if proc.returncode != 0:
        sys.exit(f"before_after: {' '.join(map(str, cmd))} failed: {proc.stderr.decode(errors='replace')}")
    return time.perf_counter() - start, proc.stdout


def clouds(folder):
    """align_bench.py's pair, made the same way: the bunny sampled twice (seed 7), the source
    turned 25 degrees about (1, 2, 2), shifted and noised. Returns the two files and the maximum
    distance align_bench uses (a tenth of the bunny's size)."""
    v, f = align_bench.read_obj(BUNNY)
    size = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    rng = np.random.default_rng(7)
    target, target_n = align_bench.sample(v, f, 100_000, rng)
    source, source_n = align_bench.sample(v, f, 100_000, rng)
    r = align_bench.rotation([1, 2, 2], 25.0)
    t = np.array([0.02, 0.0, -0.01])
    source = (source + rng.normal(scale=5e-4 * size, size=source.shape) - t) @ r
    source_n = source_n @ r
    paths = folder / "source.xyz", folder / "target.xyz"
    align_bench.write_xyz(paths[0], source, source_n)
    align_bench.write_xyz(paths[1], target, target_n)
    return paths[0], paths[1], 0.1 * size


def cases(orbit, folder, name, src, tgt, distance):
    out = folder / name
    out.mkdir(exist_ok=True)
    return {
        "render": [orbit, "render", BUNNY, "--size", "1024x1024", "-o", out / "bunny.png"],
        "turntable": [orbit, "turntable", BUNNY, "--frames", "12", "--size", "1024x1024", "-o", out / "turn", "-q"],
        "icp": [orbit, "align", src, tgt, "--method", "icp", "--max-distance", str(distance), "--max-iterations", "50",
                "--json"],
        "icp-plane": [orbit, "align", src, tgt, "--method", "icp-plane", "--max-distance", str(distance),
                      "--max-iterations", "50", "--json"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()
    if not BUNNY.exists():
        sys.exit(f"before_after: {BUNNY} is missing (../shared/models)")
    print(bench_device.describe(args.after))
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        src, tgt, distance = clouds(folder)
        runs = {"before": cases(args.before, folder, "before", src, tgt, distance),
                "after": cases(args.after, folder, "after", src, tgt, distance)}
        times = {(b, c): [] for b in runs for c in runs[b]}
        icp_json = {}
        for r in range(args.rounds + 1):
            order = ["before", "after"] if r % 2 == 0 else ["after", "before"]
            for case in runs["before"]:
                for build in order:
                    seconds, stdout = timed(runs[build][case])
                    if r > 0:
                        times[(build, case)].append(seconds)
                    if case.startswith("icp"):
                        icp_json[(build, case)] = stdout
        same_png = (folder / "before" / "bunny.png").read_bytes() == (folder / "after" / "bunny.png").read_bytes()
        same_turn = all((folder / "before" / "turn" / p.name).read_bytes() == p.read_bytes()
                        for p in sorted((folder / "after" / "turn").glob("*.png")))
    print(f"{'case':10} {'before median':>14} {'min':>7} {'after median':>13} {'min':>7}  after/before")
    for case in runs["before"]:
        b, a = times[("before", case)], times[("after", case)]
        print(f"{case:10} {statistics.median(b):13.3f}s {min(b):6.3f}s {statistics.median(a):12.3f}s {min(a):6.3f}s"
              f"  {statistics.median(a) / statistics.median(b):.3f}")
    print(f"same bunny PNG: {same_png}; same turntable PNGs: {same_turn}; "
          f"same ICP JSON: {all(icp_json[('before', c)] == icp_json[('after', c)] for c in ('icp', 'icp-plane'))}")


if __name__ == "__main__":
    main()
