#!/usr/bin/env python3
"""glTF against OBJ for the same mesh (issue 16): converts the Stanford bunny's OBJ into a .glb in a
temporary folder (positions and triangles, as the OBJ has them: both loaders compute the same
area-weighted normals; a two-sided material, as the open OBJ is drawn), then times
`orbit render MODEL --size 1024x1024 -o OUT.png --timings` of each, interleaved, and prints the
medians of the whole command and of the mesh loading stage.
Targets: the glTF renders in at most 1.1x the OBJ's time, and loads at least as fast as the OBJ
parses. The .glb is never committed: it is made here, every run.
  bench/gltf_bench.py [--orbit build/bin/orbit] [--repeat 5] [--model M.obj]"""
import argparse
import json
import os
import re
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import bench_device

HERE = Path(__file__).resolve().parent
BUNNY = HERE.parent.parent / "shared" / "models" / "stanford-bunny.obj"
LOADING = re.compile(r"mesh loading \| instance and device \(([\d.]+) \| ([\d.]+)\)")


def obj_to_glb(obj, glb):
    """Positions and triangles (fans of larger faces) of an OBJ, as one indexed glTF primitive."""
    positions, indices = [], []
    with open(obj) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                positions.extend(float(x) for x in parts[1:4])
            elif parts[0] == "f":
                count = len(positions) // 3
                ids = [int(p.split("/")[0]) for p in parts[1:]]
                ids = [i - 1 if i > 0 else count + i for i in ids]
                for k in range(1, len(ids) - 1):
                    indices.extend((ids[0], ids[k], ids[k + 1]))
    pos = struct.pack(f"<{len(positions)}f", *positions)
    idx = struct.pack(f"<{len(indices)}I", *indices)
    xs, ys, zs = positions[0::3], positions[1::3], positions[2::3]
    doc = {
        "asset": {"version": "2.0", "generator": "bench/gltf_bench.py"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        # Two-sided, as the open OBJ is drawn: the same passes for both files.
        "materials": [{"doubleSided": True}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "buffers": [{"byteLength": len(pos) + len(idx)}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)},
                        {"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": len(positions) // 3, "type": "VEC3",
                       "min": [min(xs), min(ys), min(zs)], "max": [max(xs), max(ys), max(zs)]},
                      {"bufferView": 1, "componentType": 5125, "count": len(indices), "type": "SCALAR"}],
    }
    chunk = json.dumps(doc).encode()
    chunk += b" " * (-len(chunk) % 4)
    binary = pos + idx
    binary += b"\0" * (-len(binary) % 4)
    total = 12 + 8 + len(chunk) + 8 + len(binary)
    with open(glb, "wb") as f:
        f.write(b"glTF" + struct.pack("<II", 2, total) + struct.pack("<I", len(chunk)) + b"JSON" + chunk +
                struct.pack("<I", len(binary)) + b"BIN\0" + binary)
    return len(indices) // 3


def run(orbit, model, out, env):
    start = time.perf_counter()
    proc = subprocess.run([orbit, "render", str(model), "--size", "1024x1024", "-o", str(out), "--timings"],
                          env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0:
        print(f"gltf_bench: {model.name} failed:\n{proc.stderr}", file=sys.stderr)
        sys.exit(1)
    match = LOADING.search(proc.stderr)
    return seconds, float(match.group(1)) if match else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbit", default="build/bin/orbit")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--model", type=Path, default=BUNNY)
    args = ap.parse_args()
    if not args.model.is_file():
        print(f"gltf_bench: {args.model} not found, nothing to measure")
        return 0
    print(bench_device.describe(args.orbit))
    with tempfile.TemporaryDirectory(prefix="gltf_bench.") as tmp:
        tmp = Path(tmp)
        glb = tmp / (args.model.stem + ".glb")
        start = time.perf_counter()
        triangles = obj_to_glb(args.model, glb)
        print(f"{args.model.name}: {triangles} triangles; converted to {glb.name} ({glb.stat().st_size} bytes) "
              f"in {time.perf_counter() - start:.1f} s")
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        env["XDG_RUNTIME_DIR"] = str(tmp)
        models = {"obj": args.model, "glb": glb}
        results = {name: [] for name in models}
        for name, model in models.items():
            run(args.orbit, model, tmp / f"{name}.png", env)  # warm-up: page cache, shader cache
        for _ in range(args.repeat):
            for name, model in models.items():
                results[name].append(run(args.orbit, model, tmp / f"{name}.png", env))
    print(f"1024x1024, {args.repeat} interleaved runs each: median (min) whole command s, median mesh loading ms")
    med = {}
    for name, runs in results.items():
        walls, loads = [r[0] for r in runs], [r[1] for r in runs]
        med[name] = (statistics.median(walls), statistics.median(loads))
        print(f"  {name}: {med[name][0]:.3f} ({min(walls):.3f}) s, loading {med[name][1]:.1f} ms")
    render_ratio = med["glb"][0] / med["obj"][0]
    load_ratio = med["glb"][1] / med["obj"][1]
    print(f"glb / obj, whole command: {render_ratio:.2f} (target <= 1.1: {'PASS' if render_ratio <= 1.1 else 'MISS'})")
    print(f"glb / obj, mesh loading: {load_ratio:.2f} (target <= 1.0: {'PASS' if load_ratio <= 1.0 else 'MISS'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
