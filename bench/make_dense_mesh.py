#!/usr/bin/env python3
"""Writes the dense test mesh for bench/render_vs_f3d.py: a closed tube around a (2,3) torus knot
(a trefoil), 1,000,000 triangles and 500,000 vertices by default, with exact per-vertex normals
(`v`, `vn`, `f a//a b//b c//c`, counter-clockwise seen from outside). The knot lies in the XY
plane, about 3 units across and 1.3 thick, so a default +Y-up camera looking down -Z sees it whole.
The output is deterministic: the same arguments give the same bytes. It is ~77 MB: write it to a
temporary or build folder, never into the repository.

Usage: bench/make_dense_mesh.py OUT.obj [--triangles N]"""
import argparse
import math
import sys
import time

P, Q = 2, 3           # the knot winds P times around the Z axis and Q times through the hole
R, r = 1.0, 0.45      # torus radii: the centre line sits on this torus
TUBE = 0.2            # tube radius: under the centre line's least radius of curvature and
                      # half the closest approach of two strands, so the tube never cuts itself


def centre(phi):
    """Point, first and second derivative of the knot's centre line at phi in [0, 2*pi)."""
    cq, sq, cp, sp = math.cos(Q * phi), math.sin(Q * phi), math.cos(P * phi), math.sin(P * phi)
    rho, drho, ddrho = R + r * cq, -r * Q * sq, -r * Q * Q * cq
    c = (rho * cp, rho * sp, r * sq)
    d1 = (drho * cp - P * rho * sp, drho * sp + P * rho * cp, r * Q * cq)
    d2 = (ddrho * cp - 2 * P * drho * sp - P * P * rho * cp,
          ddrho * sp + 2 * P * drho * cp - P * P * rho * sp, -r * Q * Q * sq)
    return c, d1, d2


def normalize(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out", help="OBJ file to write")
    ap.add_argument("--triangles", type=int, default=1_000_000,
                    help="about how many triangles (default 1000000)")
    args = ap.parse_args()

    start = time.perf_counter()
    around = max(8, round(math.sqrt(args.triangles / 16)))    # segments around the tube
    along = max(3 * around, round(args.triangles / (2 * around)))  # segments along the knot
    ring = [(math.cos(2 * math.pi * j / around), math.sin(2 * math.pi * j / around))
            for j in range(around)]
    vs, vns = [], []
    for i in range(along):
        c, d1, d2 = centre(2 * math.pi * i / along)
        t = normalize(d1)                                      # Frenet frame: the knot's
        k = sum(a * b for a, b in zip(d2, t))                  # curvature never vanishes,
        n = normalize(tuple(a - k * b for a, b in zip(d2, t)))  # so it is smooth and closed
        b = (t[1] * n[2] - t[2] * n[1], t[2] * n[0] - t[0] * n[2], t[0] * n[1] - t[1] * n[0])
        for cj, sj in ring:
            nx, ny, nz = cj * n[0] + sj * b[0], cj * n[1] + sj * b[1], cj * n[2] + sj * b[2]
            vs.append(f"v {c[0] + TUBE * nx:.6f} {c[1] + TUBE * ny:.6f} {c[2] + TUBE * nz:.6f}\n")
            vns.append(f"vn {nx:.6f} {ny:.6f} {nz:.6f}\n")
    with open(args.out, "w", encoding="ascii", newline="\n") as f:
        f.write(f"# (2,3) torus knot tube, {along}x{around} quads, {2 * along * around} "
                f"triangles, made by bench/make_dense_mesh.py\n")
        f.writelines(vs)
        f.writelines(vns)
        del vs, vns
        for i in range(along):
            row, nxt = i * around + 1, (i + 1) % along * around + 1   # OBJ indices start at 1
            faces = []
            for j in range(around):
                j1 = (j + 1) % around
                a, b, c, d = row + j, row + j1, nxt + j1, nxt + j
                faces.append(f"f {a}//{a} {b}//{b} {c}//{c}\nf {a}//{a} {c}//{c} {d}//{d}\n")
            f.writelines(faces)
    print(f"wrote {args.out}: {along * around} vertices, {2 * along * around} triangles "
          f"in {time.perf_counter() - start:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
