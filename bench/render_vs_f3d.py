#!/usr/bin/env python3
"""Whole-process wall time of `orbit render MODEL --size WxH -o OUT.png` against F3D rendering the
same OBJ to a PNG of the same size, measured interleaved in one run on one machine. Prints, per
model, the median and minimum of each and the ratio of the medians, orbit/f3d, against the
targets (PASS/MISS; the exit status does not depend on them): for the Stanford bunny at most 0.3
at default settings and 0.2 with `--samples 1` (issue 13; orbit runs both ways, interleaved with
F3D), for a 1M-triangle mesh at most 0.3. Ends with one `orbit render --timings` run per model.

Default models: ../shared/models/stanford-bunny.obj (next to the repository, when present) and a
1M-triangle torus knot that bench/make_dense_mesh.py writes into a temporary folder.

F3D 1.3.1 (Debian's) needs an X server even for --output (without one it crashes), so this script
starts its own Xvfb once and keeps it for the run: paying xvfb-run's server start on every call
would add 0.2 s or more to each F3D time. orbit runs with DISPLAY unset. Without f3d or Xvfb (and no
DISPLAY) it prints why and exits 0; a missing or failing orbit exits non-zero.
  apt-get install -y --no-install-recommends f3d xvfb xauth
  bench/render_vs_f3d.py [--orbit build/bin/orbit] [--repeat 5] [--size 1024x1024]
                         [--models A.obj ...]
VK_DRIVER_FILES, when set, is passed on to orbit (e.g. to pin Mesa's lavapipe)."""
import argparse
import os
import shlex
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


def fail(message, code=1):
    print(f"render_vs_f3d: {message}", file=sys.stderr)
    sys.exit(code)


def target_for(model, triangles, one_sample):
    if "bunny" in model.name:
        return 0.2 if one_sample else 0.3
    return 0.3 if triangles >= 500_000 and not one_sample else None


def count_faces(model):
    with open(model, "rb") as f:
        data = f.read()
    return data.count(b"\nf ") + data.startswith(b"f ")


def start_xvfb(width, height):
    """Starts Xvfb on a free display number; returns (process, ':N')."""
    read_end, write_end = os.pipe()
    screen = f"{max(width, 1280)}x{max(height, 1024)}x24"
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_end), "-screen", "0", screen,
                             "-nolisten", "tcp"], pass_fds=(write_end,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_end)
    with os.fdopen(read_end) as f:
        number = f.readline().strip()
    if not number:
        proc.kill()
        fail("Xvfb did not start", 0)
    return proc, ":" + number


def run(cmd, env, out, what):
    """Runs cmd once; returns its wall time in seconds. Exits if it fails or writes no PNG."""
    out.unlink(missing_ok=True)
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != 0 or not out.is_file() or out.stat().st_size == 0:
        why = f"exit status {proc.returncode}" if proc.returncode else f"no image at {out}"
        fail(f"{what} failed ({why}): {shlex.join(cmd)}\n{proc.stdout}{proc.stderr}".rstrip())
    return seconds


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--orbit", default="build/bin/orbit", help="orbit binary (build/bin/orbit)")
    ap.add_argument("--f3d", default="f3d", help="f3d binary (f3d on PATH)")
    ap.add_argument("--repeat", type=int, default=5, help="timed runs of each, per model (5)")
    ap.add_argument("--size", default="1024x1024", help="image size WxH (1024x1024)")
    ap.add_argument("--models", nargs="+", type=Path, help="OBJ files (bunny + generated 1M)")
    args = ap.parse_args()
    try:
        width, height = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        fail(f"--size wants WxH, got {args.size!r}", 2)
    if args.repeat < 1:
        fail("--repeat must be at least 1", 2)

    f3d = shutil.which(args.f3d)
    if not f3d:
        print("render_vs_f3d: f3d not found, skipping the comparison "
              "(apt-get install -y --no-install-recommends f3d xvfb xauth)")
        return 0
    orbit = Path(args.orbit)
    if not (orbit.is_file() and os.access(orbit, os.X_OK)):
        fail(f"orbit binary not found or not executable: {orbit} (build it, or pass --orbit)", 2)

    xvfb, display = None, os.environ.get("DISPLAY")
    if shutil.which("Xvfb"):
        xvfb, display = start_xvfb(width, height)
    elif not display:
        print("render_vs_f3d: f3d 1.3 needs an X server: install xvfb or set DISPLAY; skipping")
        return 0
    try:
        with tempfile.TemporaryDirectory(prefix="render_vs_f3d.") as tmp:
            return compare(args, Path(f3d), orbit, display, Path(tmp), width, height)
    finally:
        if xvfb:
            xvfb.terminate()
            xvfb.wait()


def make_dense_mesh(path):
    start = time.perf_counter()
    subprocess.run([sys.executable, str(HERE / "make_dense_mesh.py"), str(path)], check=True,
                   stderr=subprocess.DEVNULL)
    print(f"generated {path.name} ({path.stat().st_size / 1e6:.1f} MB) "
          f"in {time.perf_counter() - start:.1f} s")
    return path


def compare(args, f3d, orbit, display, tmp, width, height):
    runtime = tmp / "xdg"
    runtime.mkdir(mode=0o700)
    base = dict(os.environ, XDG_RUNTIME_DIR=str(runtime))
    f3d_env = dict(base, DISPLAY=display)
    orbit_env = {k: v for k, v in base.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}

    models = list(args.models or [])
    if not args.models:
        if BUNNY.is_file():
            models.append(BUNNY)
        else:
            print(f"render_vs_f3d: {BUNNY} not found, skipping the bunny")
        models.append(make_dense_mesh(tmp / "torus_knot_1m.obj"))
    for model in models:
        if not model.is_file():
            fail(f"model not found: {model}", 2)

    version = subprocess.run([f3d, "--version"], capture_output=True, text=True).stdout
    print(f"{version.splitlines()[0] if version else 'f3d'} on X display {display}; "
          f"orbit {orbit}; {width}x{height}; {args.repeat} interleaved runs each; "
          f"VK_DRIVER_FILES={os.environ.get('VK_DRIVER_FILES', '(unset)')}")
    print(bench_device.describe(orbit))
    out_f3d, out_orbit = tmp / "f3d.png", tmp / "orbit.png"
    rows = []
    for model in models:
        f3d_cmd = [str(f3d), "--dry-run", "--quiet", f"--output={out_f3d}",
                   f"--resolution={width},{height}", str(model)]
        orbit_cmd = [str(orbit), "render", str(model), "--size", f"{width}x{height}",
                     "-o", str(out_orbit)]
        print(f"  {shlex.join(f3d_cmd)}\n  {shlex.join(orbit_cmd)}")
        jobs = {"f3d": (f3d_cmd, f3d_env, out_f3d), "orbit": (orbit_cmd, orbit_env, out_orbit),
                "orbit1": (orbit_cmd + ["--samples", "1"], orbit_env, out_orbit)}
        times = {name: [] for name in jobs}
        for name in jobs:                    # untimed warm-up: page cache, shader caches
            run(*jobs[name], name)
        for i in range(args.repeat):         # interleaved, and who goes first alternates
            for name in (("f3d", "orbit", "orbit1") if i % 2 == 0 else ("orbit1", "orbit", "f3d")):
                times[name].append(run(*jobs[name], name))
        triangles = count_faces(model)
        rows.append((model, triangles, times, orbit_cmd))

    print(f"\n{'model':<24} {'faces':>9}  {'orbit':>10}  {'f3d median (min)':>18}  {'orbit median (min)':>18}"
          f"  {'orbit/f3d':>9}  target")
    for model, triangles, times, _ in rows:
        med = {k: statistics.median(v) for k, v in times.items()}
        for name, label in (("orbit", "default"), ("orbit1", "--samples 1")):
            ratio = med[name] / med["f3d"]
            target = target_for(model, triangles, name == "orbit1")
            verdict = f"<= {target:.1f} {'PASS' if ratio <= target else 'MISS'}" if target else "-"
            cells = [f"{med[k]:.3f} s ({min(times[k]):.3f} s)" for k in ("f3d", name)]
            print(f"{model.name:<24} {triangles:>9,}  {label:>10}  {cells[0]:>18}  {cells[1]:>18}"
                  f"  {ratio:>9.3f}  {verdict}")

    for model, _, _, orbit_cmd in rows:
        cmd = orbit_cmd + ["--timings"]
        print(f"\n$ {shlex.join(cmd)}")
        out_orbit.unlink(missing_ok=True)
        proc = subprocess.run(cmd, env=orbit_env, capture_output=True, text=True)
        print((proc.stdout + proc.stderr).rstrip())
        if proc.returncode != 0:
            fail(f"orbit render --timings failed (exit status {proc.returncode})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
