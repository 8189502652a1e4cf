#!/usr/bin/python3
"""ICP against Open3D's registration_icp (issue 17), on 100,000-point clouds.

Both clouds are sampled from the Stanford bunny's triangles (area-weighted, seeded: the bunny
densified), each point with its triangle's normal: the target as it is, the source a second,
independent sample moved by the inverse of a known transform (a 25 degree turn and a shift of a
tenth of the bunny) with Gaussian noise of 0.05% of its size. Then, interleaved, `--repeat` times:
  orbit align SOURCE TARGET --method icp|icp-plane --max-distance D --max-iterations N --json --timings
and Open3D's registration_icp with the same correspondence distance, iteration cap and threshold
numbers (1e-6), the same start (the identity), TransformationEstimation PointToPoint or
PointToPlane. Open3D compares its thresholds with absolute changes, orbit its RMSE's with a
change relative to the RMSE (about 4e-10 absolute here): orbit's test is the stricter, so
Open3D stops no later than orbit and the comparison errs in its favour. Prints, per method, the median wall time of each (orbit: the whole
process, file reading included; Open3D: registration_icp alone, the clouds already in memory),
the RMSE and fitness each reached, their iterations, and orbit's per-iteration split (posing on
the GPU, k-d tree queries, solve). Targets: the same RMSE (within 1%) in no more time.

Open3D is the peer, not a dependency: `apt-get install python3-open3d` for this benchmark only.
  bench/align_bench.py [--orbit build/bin/orbit] [--repeat 3] [--points 100000]"""
import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
SPLIT = re.compile(r"posing ([\d.]+), k-d tree queries ([\d.]+), solve ([\d.]+); (\d+) iterations")


def read_obj(path):
    v, f = [], []
    for line in open(path):
        p = line.split()
        if not p:
            continue
        if p[0] == "v":
            v.append([float(x) for x in p[1:4]])
        elif p[0] == "f":
            ids = [int(x.split("/")[0]) - 1 for x in p[1:]]
            for k in range(1, len(ids) - 1):
                f.append([ids[0], ids[k], ids[k + 1]])
    return np.array(v), np.array(f)


def sample(v, f, n, rng):
    """n points on the surface, area-weighted, with their triangles' unit normals."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    cross = np.cross(b - a, c - a)
    area = np.linalg.norm(cross, axis=1)
    tri = rng.choice(len(f), size=n, p=area / area.sum())
    r1, r2 = rng.random(n), rng.random(n)
    s = np.sqrt(r1)
    points = (1 - s)[:, None] * a[tri] + (s * (1 - r2))[:, None] * b[tri] + (s * r2)[:, None] * c[tri]
    normals = cross[tri] / area[tri][:, None]
    return points, normals


def rotation(axis, degrees):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    t = np.radians(degrees)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k


def write_xyz(path, points, normals):
    with open(path, "w") as out:
        for p, n in zip(points, normals):
            out.write(f"{p[0]:.9g} {p[1]:.9g} {p[2]:.9g} {n[0]:.9g} {n[1]:.9g} {n[2]:.9g}\n")


def run_orbit(orbit, source, target, method, distance, iterations):
    start = time.perf_counter()
    proc = subprocess.run([str(orbit), "align", str(source), str(target), "--method", method, "--max-distance",
                           str(distance), "--max-iterations", str(iterations), "--json", "--timings", "-q"],
                          capture_output=True, text=True, check=True)
    wall = time.perf_counter() - start
    result = json.loads(proc.stdout)
    split = SPLIT.search(proc.stderr)
    return wall, result, split.groups() if split else None


def run_open3d(o3d, source, target, method, distance, iterations):
    estimation = (o3d.pipelines.registration.TransformationEstimationPointToPoint() if method == "icp"
                  else o3d.pipelines.registration.TransformationEstimationPointToPlane())
    criteria = o3d.pipelines.registration.ICPConvergenceCriteria(relative_fitness=1e-6, relative_rmse=1e-6,
                                                                   max_iteration=iterations)
    start = time.perf_counter()
    r = o3d.pipelines.registration.registration_icp(source, target, distance, np.eye(4), estimation, criteria)
    return time.perf_counter() - start, r


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--orbit", default=str(HERE.parent / "build" / "bin" / "orbit"))
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--points", type=int, default=100_000)
    parser.add_argument("--iterations", type=int, default=50)
    args = parser.parse_args()
    try:
        import open3d as o3d
    except ImportError:
        sys.exit("align_bench: needs Open3D, the peer: apt-get install python3-open3d")
    print(bench_device.describe(args.orbit))
    v, f = read_obj(BUNNY)
    size = float(np.linalg.norm(v.max(axis=0) - v.min(axis=0)))
    rng = np.random.default_rng(7)
    target, target_n = sample(v, f, args.points, rng)
    source, source_n = sample(v, f, args.points, rng)
    r = rotation([1, 2, 2], 25.0)
    t = np.array([0.02, 0.0, -0.01])
    source = (source + rng.normal(scale=5e-4 * size, size=source.shape) - t) @ r  # r^T (p - t), row-wise
    source_n = source_n @ r
    distance = 0.1 * size
    print(f"bunny densified: {args.points} points each, size {size:.4f}; max distance {distance:.4f}, "
          f"at most {args.iterations} iterations, {args.repeat} interleaved runs")
    with tempfile.TemporaryDirectory() as tmp:
        src, tgt = Path(tmp) / "source.xyz", Path(tmp) / "target.xyz"
        write_xyz(src, source, source_n)
        write_xyz(tgt, target, target_n)
        pcd_s, pcd_t = o3d.geometry.PointCloud(), o3d.geometry.PointCloud()
        pcd_s.points = o3d.utility.Vector3dVector(source)
        pcd_t.points = o3d.utility.Vector3dVector(target)
        pcd_t.normals = o3d.utility.Vector3dVector(target_n)
        for method in ("icp", "icp-plane"):
            ours, theirs = [], []
            for _ in range(args.repeat):
                ours.append(run_orbit(args.orbit, src, tgt, method, distance, args.iterations))
                theirs.append(run_open3d(o3d, pcd_s, pcd_t, method, distance, args.iterations))
            wall_o = statistics.median(w for w, _, _ in ours)
            wall_3 = statistics.median(w for w, _ in theirs)
            _, res, split = ours[-1]
            r3 = theirs[-1][1]
            rmse_ratio = res["rmse"] / r3.inlier_rmse
            print(f"{method}: orbit {wall_o:.3f} s (rmse {res['rmse']:.6g}, fitness {res['fitness']:.4f}, "
                  f"{res['iterations']} iterations, {res['stopped']}); "
                  f"open3d {wall_3:.3f} s (rmse {r3.inlier_rmse:.6g}, fitness {r3.fitness:.4f})")
            if split:
                print(f"  orbit per iteration, medians (ms): posing {split[0]}, k-d tree queries {split[1]}, "
                      f"solve {split[2]}")
            print(f"  orbit / open3d: time {wall_o / wall_3:.2f} (target <= 1: "
                  f"{'PASS' if wall_o <= wall_3 else 'MISS'}), rmse {rmse_ratio:.4f} (target within 1%: "
                  f"{'PASS' if abs(rmse_ratio - 1) <= 0.01 else 'MISS'})")


if __name__ == "__main__":
    main()
