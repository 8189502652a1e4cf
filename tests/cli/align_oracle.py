#!/usr/bin/python3
"""Independent oracle for `orbit align --method horn`: scipy.spatial.transform.Rotation.align_vectors.

Usage: /usr/bin/python3 tests/cli/align_oracle.py /path/to/orbit

For seeded random point sets (noiseless and noisy, with and without scale, coplanar, and a
mirrored target), writes SOURCE and TARGET as text point files, runs
`orbit align SOURCE TARGET --method horn [--scale] --json`, and checks:
  - the rotation equals scipy's align_vectors(target - its centroid, source - its centroid):
    the least-squares rotation of the centred points (Kabsch, solved by SVD, independently of
    Horn's eigenvector), compared up to sign, to 1e-12 for noiseless points and 1e-10 for noisy
    ones (both solve the same problem; noise only makes it less well conditioned);
  - for noiseless points, the rotation, translation and scale are the ones the points were moved
    by, to 1e-12;
  - for the mirrored target, whose best orthogonal fit is a reflection, the rotation is still
    scipy's best proper rotation (the first check);
  - the scale with --scale is Umeyama's, sum(b . R a) / sum(|a|^2) over the centred points.
Only the standard library, numpy and scipy are used (Debian's python3-scipy).
"""
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation


def write_points(path, points):
    path.write_text("".join(f"{x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in points))


def run(orbit, source, target, scale):
    args = [orbit, "align", str(source), str(target), "--method", "horn", "--json"] + (["--scale"] if scale else [])
    out = subprocess.run(args, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"orbit align failed ({out.returncode}): {out.stderr.strip()}")
    return json.loads(out.stdout)


def main():
    orbit = sys.argv[1]
    rng = np.random.default_rng(17)
    failures = []
    checked = 0
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for case in range(24):
            n = 4 + case
            a = rng.normal(size=(n, 3))
            if case % 6 == 5:
                a[:, 2] = 0.0  # coplanar
            truth = Rotation.random(random_state=int(rng.integers(1 << 30)))
            t = rng.normal(size=3) * 5
            s = float(np.exp(rng.normal())) if case % 2 else 1.0
            noisy = case % 4 == 3
            b = s * truth.apply(a) + t
            if noisy:
                b += rng.normal(scale=0.01, size=b.shape)
            mirrored = case == 22
            if mirrored:
                b = a * np.array([-1.0, 1.0, 1.0])
            write_points(tmp / "a.xyz", a)
            write_points(tmp / "b.xyz", b)
            got = run(orbit, tmp / "a.xyz", tmp / "b.xyz", scale=bool(case % 2) and not mirrored)
            q = np.array(got["rotation"]["quat_wxyz"])
            ours = Rotation.from_quat([q[1], q[2], q[3], q[0]])
            ac, bc = a - a.mean(axis=0), b - b.mean(axis=0)
            theirs, _ = Rotation.align_vectors(bc, ac)
            tolerance = 1e-10 if noisy or mirrored else 1e-12
            diff = (ours * theirs.inv()).magnitude()
            if diff > tolerance:
                failures.append(f"case {case}: rotation differs from scipy's by {diff:.3g} rad")
            if not noisy and not mirrored:
                if (ours * truth.inv()).magnitude() > 1e-12:
                    failures.append(f"case {case}: not the rotation the points were moved by")
                if np.abs(np.array(got["translation"]) - t).max() > 1e-11 * max(1.0, np.abs(t).max()):
                    failures.append(f"case {case}: translation {got['translation']} vs {t}")
                if abs(got["scale"] - s) > 1e-12 * s:
                    failures.append(f"case {case}: scale {got['scale']} vs {s}")
            if case % 2 and not mirrored:
                umeyama = np.sum(bc * theirs.apply(ac)) / np.sum(ac * ac)
                if abs(got["scale"] - umeyama) > 1e-10 * umeyama:
                    failures.append(f"case {case}: scale {got['scale']} vs Umeyama's {umeyama}")
            checked += 1
    for f in failures:
        print(f)
    print(f"{checked} cases, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
