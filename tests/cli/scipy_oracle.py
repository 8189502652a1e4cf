#!/usr/bin/python3
"""Independent oracle for `orbit rotation` and `orbit slerp`: scipy.spatial.transform.

Usage: /usr/bin/python3 tests/cli/scipy_oracle.py /path/to/orbit [--every N]

Runs the orbit binary on a fixed, seeded set of rotations (every SPEC form, all 24 Euler
sequences, gimbal-lock and near-lock cases, slerp pairs) and compares every printed field with
scipy (Debian's python3-scipy 1.10.1, hence /usr/bin/python3). Only the standard library, numpy
and scipy are used.

Conventions bridged here (docs/design.md, "Conventions"):
  - orbit prints quaternions scalar first [w, x, y, z]; scipy's as_quat/from_quat are scalar
    last [x, y, z, w]. q and -q are the same rotation: quaternions are compared up to sign.
  - matrices are printed row by row, as numpy indexes them (m[row][col]).
  - Euler sequences are named as in scipy (lowercase extrinsic, uppercase intrinsic); orbit's
    angles are degrees.

Tolerances (absolute):
  quaternion components, matrix entries, rotvec components, axis*angle:  1e-12
  unit norms (quaternion, axis):                                          1e-14
  Euler angles away from gimbal lock:                                     1e-9 degrees
  rotation built from orbit's Euler angles vs the input, near/at lock:    1e-9 radians
  slerp quaternion components (up to sign):                               1e-12

"Away from lock" means the middle angle is at least 1e-3 rad from its singular value
(±90° Tait-Bryan, 0°/180° proper Euler). Closer than that, scipy 1.10's own Euler extraction
(matrix based, arccos of a matrix entry) loses digits like eps/distance, so the angles are not
compared there; the rotations are: the rotation built (by scipy) from orbit's printed angles must
be within 1e-9 rad of the input. Where the distance is below 1e-14 rad (the deliberate locks, like
euler:xyz:a,90,c, are ~1e-16 away) orbit must report gimbal_lock true; wherever it reports true,
the third angle must be exactly 0; where the distance is above 1e-5 rad it must report false.
In between, either answer is accepted: orbit's lock threshold is its own choice, but note that
snapping to the lock at distance d moves the printed rotation by up to about 2d, so the 1e-9 rad
rotation tolerance only holds for a threshold of about 5e-10 rad or less.
"""

import json
import math
import os
import subprocess
import sys
import time
import warnings
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from scipy.spatial.transform import Rotation

SEED = 20240611
TOL = {
    "quat": 1e-12,
    "quat_norm": 1e-14,
    "matrix": 1e-12,
    "rotvec": 1e-12,
    "axis_angle": 1e-12,
    "axis_norm": 1e-14,
    "euler_deg": 1e-9,
    "lock_rot_rad": 1e-9,
    "slerp": 1e-12,
    "slerp_norm": 1e-14,
}
DESCRIPTION = {
    "quat": "quat_wxyz components (up to sign)",
    "quat_norm": "| |quat_wxyz| - 1 |",
    "matrix": "matrix entries",
    "rotvec": "rotvec components",
    "axis_angle": "axis*angle vs scipy rotvec",
    "axis_norm": "| |axis| - 1 |",
    "euler_deg": "euler angles_deg, away from lock",
    "euler_deg_near": "euler angles_deg, 1e-6..1e-3 rad from lock (info only)",
    "lock_rot_rad": "rotation from orbit's angles vs input, near/at lock (rad)",
    "slerp": "slerp quat components (up to sign)",
    "slerp_norm": "| |slerp quat| - 1 |",
}
LOCK_DIST_COMPARE = 1e-3     # below: compare rotations, not angles
LOCK_DIST_MUST = 1e-14       # below: gimbal_lock must be true (deliberate locks are ~1e-16 away)
LOCK_DIST_MUST_NOT = 1e-5    # above: gimbal_lock must be false
NEAR_PI = 1e-9               # rotation angles within this of pi: rotvec compared up to sign

ORDERS = ["xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"]
SEQS = ORDERS + [s.upper() for s in ORDERS]

rng = np.random.default_rng(SEED)


def num(x):
    """A float as orbit should read it: repr round-trips a double exactly."""
    return repr(float(x))


def nums(xs):
    return ",".join(num(x) for x in xs)


def is_proper(seq):
    return seq[0].lower() == seq[2].lower()


def wxyz(rot):
    x, y, z, w = rot.as_quat()
    return np.array([w, x, y, z])


def quat_diff(a, b):
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    return min(np.max(np.abs(a - b)), np.max(np.abs(a + b)))


def lock_distance(m, seq):
    """Radians between the middle Euler angle of rotation matrix m (in seq) and its singular
    value, computed from the matrix directly (accurate near the lock, unlike arcsin/arccos).

    In the extrinsic order, R = Rq(g) Rj(b) Rp(a) with p applied first. R e_p = Rq Rj e_p:
    for Tait-Bryan (p != q) its e_q component is ±sin b and the rest has length cos b; for proper
    Euler (p == q) its e_p component is cos b and the rest has length sin b."""
    s = seq.lower()
    extrinsic = seq.islower()
    p = "xyz".index(s[0] if extrinsic else s[2])
    q = "xyz".index(s[2] if extrinsic else s[0])
    col = m[:, p]
    if p != q:
        others = math.hypot(*[col[k] for k in range(3) if k != q])
        return math.atan2(others, abs(col[q]))
    others = math.hypot(*[col[k] for k in range(3) if k != p])
    b = math.atan2(others, col[p])
    return min(b, math.pi - b)


# --------------------------------------------------------------------------------------------
# Case generation. A case is a dict: cat, args (orbit's argv after the binary), ref (scipy
# Rotation the output must equal), seq (for --to euler), and for slerp the ends and t.

cases = []
seq_cycle = [0]


def next_seq():
    s = SEQS[seq_cycle[0] % 24]
    seq_cycle[0] += 1
    return s


def add_rotation(cat, spec, ref, seq=None):
    seq = seq or next_seq()
    cases.append({"cat": cat, "kind": "rotation", "args": ["rotation", spec, "--to", "euler:" + seq],
                  "ref": ref, "seq": seq})


def random_rotation():
    q = rng.normal(size=4)
    return Rotation.from_quat(q / np.linalg.norm(q))


# quat:w,x,y,z — random directions, random scales (1e-50..1e50), either sign; special cases.
quat_inputs = []
for _ in range(150):
    q = rng.normal(size=4) * 10.0 ** rng.uniform(-50, 50)
    quat_inputs.append(q)
quat_inputs += [np.array(v, float) for v in (
    [1, 0, 0, 0], [-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, -2], [0, 1, 1, 0],
    [1e-12, 1, 0, 0], [-1e-12, 0, 1, 1], [1, 1e-12, 0, 0], [0.5, 0.5, 0.5, 0.5],
    [0.5, -0.5, 0.5, -0.5], [1, 0, 0, 1e-300], [3, 4, 0, 0])]
for q in quat_inputs:
    add_rotation("rotation:quat", "quat:" + nums(q), Rotation.from_quat([q[1], q[2], q[3], q[0]]))

# matrix: exact rotations (as scipy prints them), a few special ones, and perturbed ones that
# orbit must project onto the nearest rotation (reference: polar factor U V^T from numpy's SVD).
for _ in range(70):
    m = random_rotation().as_matrix()
    add_rotation("rotation:matrix", "matrix:" + nums(m.ravel()), Rotation.from_matrix(m))
specials = [np.eye(3), np.diag([1.0, -1, -1]), np.diag([-1.0, 1, -1]), np.diag([-1.0, -1, 1]),
            np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]]), np.array([[0.0, 1, 0], [1, 0, 0], [0, 0, -1]]),
            np.array([[0.0, 0, 1], [1, 0, 0], [0, 1, 0]]), np.array([[0.0, 0, -1], [0, -1, 0], [-1, 0, 0]])]
for m in specials:
    add_rotation("rotation:matrix", "matrix:" + nums(m.ravel()), Rotation.from_matrix(m))
for k in range(40):
    m = random_rotation().as_matrix() + rng.normal(size=(3, 3)) * 10.0 ** rng.uniform(-12, -3.5)
    u, _, vt = np.linalg.svd(m)
    polar = u @ vt
    assert np.linalg.det(polar) > 0
    add_rotation("rotation:matrix-projected", "matrix:" + nums(m.ravel()), Rotation.from_matrix(polar))

# axis-angle:x,y,z,DEG — non-unit axes, angles far outside [0, 180], special angles.
def axis_angle_ref(axis, deg):
    axis = np.asarray(axis, float)
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * math.radians(deg))


for k in range(110):
    axis = rng.normal(size=3) * 10.0 ** rng.uniform(-5, 5)
    deg = rng.uniform(-720, 720)
    add_rotation("rotation:axis-angle", "axis-angle:" + nums(list(axis) + [deg]), axis_angle_ref(axis, deg))
for axis, deg in [((0, 0, 1), 90), ((0, 0, 5), 0), ((1, 2, 3), 180), ((1, 2, 3), -180), ((3, -1, 2), 360),
                  ((0, 1, 0), 540), ((1, 1, 1), 1e-10), ((1, 0, 0), -90), ((2, -3, 0.5), 179.9999999),
                  ((-1, 0, 0), 180), ((0, 0, 1e-3), 45)]:
    add_rotation("rotation:axis-angle", "axis-angle:" + nums(list(axis) + [deg]), axis_angle_ref(axis, deg))

# rotvec:x,y,z (radians) — norms from tiny to beyond 2*pi; exactly pi; zero.
for k in range(110):
    v = rng.normal(size=3)
    v = v / np.linalg.norm(v) * rng.choice([rng.uniform(0, math.pi), rng.uniform(math.pi, 10),
                                            10.0 ** rng.uniform(-12, -2)])
    add_rotation("rotation:rotvec", "rotvec:" + nums(v), Rotation.from_rotvec(v))
for v in [(0, 0, 0), (math.pi, 0, 0), (0, -math.pi, 0), (1e-300, 0, 0), (2 * math.pi, 0, 0),
          (0, 0, math.pi - 1e-9), (1, 2, 2)]:
    add_rotation("rotation:rotvec", "rotvec:" + nums(v), Rotation.from_rotvec(np.array(v, float)))

# euler:SEQ:A,B,C (degrees) — every sequence, angles in and beyond the canonical ranges. The
# conversion target cycles through all 24 sequences; every 3rd case converts back to its own.
for seq in SEQS:
    for k in range(8):
        ang = rng.uniform(-360, 360, size=3) if k % 2 else np.array(
            [rng.uniform(-180, 180), rng.uniform(0, 180) if is_proper(seq) else rng.uniform(-90, 90),
             rng.uniform(-180, 180)])
        add_rotation("rotation:euler", "euler:%s:%s" % (seq, nums(ang)),
                     Rotation.from_euler(seq, ang, degrees=True), seq if k % 3 == 0 else None)


def swap_case(seq):
    """xyz (a,b,c) extrinsic is ZYX (c,b,a) intrinsic: the same lock, seen from the other side."""
    return seq[::-1].upper() if seq.islower() else seq[::-1].lower()


# Deliberate gimbal lock: middle angle exactly at its singular value(s), given to orbit both as
# an euler: SPEC in the same sequence and as the quaternion scipy builds; converted to the same
# sequence and to its reversed, other-case twin (also locked).
for seq in SEQS:
    mids = [0.0, 180.0] if is_proper(seq) else [90.0, -90.0]
    for mid in mids:
        for k in range(4):
            a, c = rng.uniform(-180, 180, size=2)
            if k == 3:
                c = 0.0
            ang = [a, mid, c]
            ref = Rotation.from_euler(seq, ang, degrees=True)
            add_rotation("euler:lock", "euler:%s:%s" % (seq, nums(ang)), ref, seq)
            if k < 2:
                add_rotation("euler:lock", "quat:" + nums(wxyz(ref)), ref, seq)
            if k == 0:
                add_rotation("euler:lock", "euler:%s:%s" % (seq, nums(ang)), ref, swap_case(seq))
# The textbook examples, literally.
for spec, seq in [("euler:xyz:30,90,40", "xyz"), ("euler:ZXZ:30,0,40", "ZXZ"), ("euler:ZXZ:30,180,40", "ZXZ"),
                  ("euler:XYZ:10,90,30", "XYZ"), ("euler:zyx:-170,-90,120", "zyx")]:
    s, body = spec.split(":")[1], spec.split(":")[2]
    add_rotation("euler:lock", spec, Rotation.from_euler(s, [float(t) for t in body.split(",")], degrees=True), seq)

# Near lock: the middle angle a small distance d (radians) from a singular value, on both sides
# where the range allows, in every sequence.
NEAR = [1e-12, 1e-9, 5e-8, 1e-7, 2e-7, 1e-6, 1e-5, 1e-4, 1.5e-3, 1e-2]
for seq in SEQS:
    for i, d in enumerate(NEAR):
        dd = math.degrees(d)
        if is_proper(seq):
            mid = dd if i % 2 else 180.0 - dd
        else:
            mid = 90.0 - dd if i % 2 else -90.0 + dd
        a, c = rng.uniform(-180, 180, size=2)
        ang = [a, mid, c]
        add_rotation("euler:near-lock", "euler:%s:%s" % (seq, nums(ang)),
                     Rotation.from_euler(seq, ang, degrees=True), seq)

# slerp: random pairs (random scale and sign, so the short way sometimes needs a flip), the
# listed t values plus a random one; the long way for a subset; tiny relative angles.
def slerp_ref(a, b, t, long_way):
    rel = a.inv() * b
    rv = rel.as_rotvec()           # angle <= pi: the short way
    if long_way:
        ang = np.linalg.norm(rv)
        rv = rv / ang * (ang - 2 * math.pi)
    return a * Rotation.from_rotvec(rv * t)


def add_slerp(cat, qa, qb, t, long_way):
    a = Rotation.from_quat([qa[1], qa[2], qa[3], qa[0]])
    b = Rotation.from_quat([qb[1], qb[2], qb[3], qb[0]])
    args = ["slerp", "quat:" + nums(qa), "quat:" + nums(qb), "--t", num(t)] + (["--long"] if long_way else [])
    cases.append({"cat": cat, "kind": "slerp", "args": args, "ref": slerp_ref(a, b, t, long_way)})


T_VALUES = [0.0, 1.0, 0.5, -0.5, 1.5]
for k in range(70):
    qa = rng.normal(size=4) * 10.0 ** rng.uniform(-3, 3)
    qb = rng.normal(size=4) * 10.0 ** rng.uniform(-3, 3)
    rel_angle = (Rotation.from_quat(qa[[1, 2, 3, 0]]).inv() * Rotation.from_quat(qb[[1, 2, 3, 0]])).magnitude()
    if rel_angle > math.pi - 1e-3 or rel_angle < 1e-3:
        continue  # short/long ambiguous or long way ill-conditioned: not an oracle question
    ts = T_VALUES + [rng.uniform(-1, 2)]
    for t in ts:
        add_slerp("slerp:short", qa, qb, t, False)
    for t in ([0.5, rng.uniform(-1, 2)] + ([0.0, 1.0, -0.5, 1.5] if k < 15 else [])):
        add_slerp("slerp:long", qa, qb, t, True)
for k in range(15):
    qa = wxyz(random_rotation()) * rng.choice([-1.0, 1.0])
    small = Rotation.from_rotvec(rng.normal(size=3) * 10.0 ** rng.uniform(-10, -5))
    b = Rotation.from_quat(qa[[1, 2, 3, 0]]) * small
    qb = wxyz(b) * rng.choice([-1.0, 1.0])
    for t in [0.0, 0.25, 1.0, 1.5]:
        add_slerp("slerp:tiny-angle", qa, qb, t, False)
# Slerp between the same rotation given with opposite signs: the short way is standing still.
for k in range(3):
    qa = wxyz(random_rotation())
    for t in [0.3, 2.0]:
        add_slerp("slerp:short", qa, -qa, t, False)


# --------------------------------------------------------------------------------------------
# Running orbit.

def run_orbit(binary, args):
    p = subprocess.run([binary] + args, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout, p.stderr


# --------------------------------------------------------------------------------------------
# Checking.

maxdiff = {k: (0.0, None) for k in DESCRIPTION}
euler_class_counts = {"away": 0, "near": 0, "lock": 0}
lock_flag_span = {"max_true": 0.0, "min_false": math.inf, "max_deliberate": 0.0}


def record(quantity, value, case, fails, what=""):
    value = float(value)
    if value > maxdiff[quantity][0] or math.isnan(value):
        maxdiff[quantity] = (value, case)
    tol = TOL.get(quantity)
    if tol is not None and not value <= tol:
        fails.append("%s%s: difference %.3g > tolerance %.3g" % (DESCRIPTION[quantity], what, value, tol))


def rotvec_diff(o, s):
    o = np.asarray(o, float)
    s = np.asarray(s, float)
    d = np.max(np.abs(o - s))
    if np.linalg.norm(s) > math.pi - NEAR_PI:  # at pi, v and -v are the same rotation
        d = min(d, np.max(np.abs(o + s)))
    return d


def check_euler(case, out, fails):
    seq = case["seq"]
    e = out.get("euler")
    if not isinstance(e, dict):
        fails.append("no 'euler' object in the output")
        return
    if e.get("seq") != seq:
        fails.append("euler seq %r, expected %r" % (e.get("seq"), seq))
    ang = np.array(e["angles_deg"], float)
    lock = e["gimbal_lock"]
    if not isinstance(lock, bool):
        fails.append("gimbal_lock is not a boolean: %r" % (lock,))
    # Ranges (exact, closed).
    lo, hi = (0.0, 180.0) if is_proper(seq) else (-90.0, 90.0)
    if not (-180.0 <= ang[0] <= 180.0 and -180.0 <= ang[2] <= 180.0):
        fails.append("first/third angle out of [-180, 180]: %r" % (list(ang),))
    if not (lo <= ang[1] <= hi):
        fails.append("middle angle out of [%g, %g]: %r" % (lo, hi, list(ang)))

    ref = case["ref"]
    dist = lock_distance(ref.as_matrix(), seq)
    case["lock_dist"] = dist
    if lock is True:
        lock_flag_span["max_true"] = max(lock_flag_span["max_true"], dist)
    elif lock is False:
        lock_flag_span["min_false"] = min(lock_flag_span["min_false"], dist)
    if case["cat"] == "euler:lock":
        lock_flag_span["max_deliberate"] = max(lock_flag_span["max_deliberate"], dist)
    if dist < LOCK_DIST_MUST and lock is not True:
        fails.append("gimbal_lock false %.3g rad from the lock" % dist)
    if dist > LOCK_DIST_MUST_NOT and lock is not False:
        fails.append("gimbal_lock true %.3g rad from the lock" % dist)
    if lock is True and ang[2] != 0.0:
        fails.append("gimbal_lock true but third angle %r is not 0" % ang[2])

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scipy warns at gimbal lock
        sref = ref.as_euler(seq, degrees=True)
    if dist >= LOCK_DIST_COMPARE:
        euler_class_counts["away"] += 1
        d = 0.0
        for k in range(3):
            dk = abs(ang[k] - sref[k])
            if k != 1 and abs(ang[k]) > 180.0 - 1e-6 and abs(sref[k]) > 180.0 - 1e-6:
                dk = min(dk, abs(360.0 - dk))  # both at ±180: the same angle
            d = max(d, dk)
        record("euler_deg", d, case, fails, " (scipy: %r)" % (list(sref),))
    else:
        euler_class_counts["lock" if dist < LOCK_DIST_MUST else "near"] += 1
        if dist >= 1e-6:
            record("euler_deg_near", np.max(np.abs(ang - sref)), case, fails)
        back = Rotation.from_euler(seq, ang, degrees=True)
        record("lock_rot_rad", (back.inv() * ref).magnitude(), case, fails,
               " (lock distance %.3g rad, gimbal_lock %r)" % (dist, lock))


def check_rotation(case, out, fails):
    ref = case["ref"]
    q = np.array(out["quat_wxyz"], float)
    if not q[0] >= 0.0:
        fails.append("quat_wxyz has w < 0: %r" % (list(q),))
    record("quat", quat_diff(q, wxyz(ref)), case, fails)
    record("quat_norm", abs(np.linalg.norm(q) - 1.0), case, fails)
    m = np.array(out["matrix"], float)
    if m.shape != (3, 3):
        fails.append("matrix is not 3x3")
    else:
        record("matrix", np.max(np.abs(m - ref.as_matrix())), case, fails)
    srv = ref.as_rotvec()
    record("rotvec", rotvec_diff(out["rotvec"], srv), case, fails)
    aa = out["axis_angle"]
    axis = np.array(aa["axis"], float)
    deg = float(aa["angle_deg"])
    if not 0.0 <= deg <= 180.0:
        fails.append("axis_angle angle_deg %r out of [0, 180]" % deg)
    record("axis_angle", rotvec_diff(axis * math.radians(deg), srv), case, fails)
    if deg > 1e-9:
        record("axis_norm", abs(np.linalg.norm(axis) - 1.0), case, fails)
    check_euler(case, out, fails)


def check_slerp(case, out, fails):
    q = np.array(out["quat_wxyz"], float)
    record("slerp", quat_diff(q, wxyz(case["ref"])), case, fails)
    record("slerp_norm", abs(np.linalg.norm(q) - 1.0), case, fails)


def check(case, result):
    rc, stdout, stderr = result
    fails = []
    if rc != 0:
        fails.append("exit status %d, stderr: %s" % (rc, stderr.strip()))
    else:
        try:
            out = json.loads(stdout)
            if case["kind"] == "rotation":
                check_rotation(case, out, fails)
            else:
                check_slerp(case, out, fails)
        except (ValueError, KeyError, TypeError, IndexError) as ex:
            fails.append("unreadable output (%s: %s): %r" % (type(ex).__name__, ex, stdout[:300]))
    return fails


def command_line(binary, case):
    def quote(a):
        return a if all(ch.isalnum() or ch in ":.,-_+/=" for ch in a) else "'" + a + "'"
    return " ".join([binary] + [quote(a) for a in case["args"]])


def main():
    global cases
    args = sys.argv[1:]
    every = 1
    if len(args) == 3 and args[1] == "--every" and args[2].isdigit() and int(args[2]) > 0:
        every = int(args[2])
        args = args[:1]
    if len(args) != 1:
        print("usage: %s /path/to/orbit [--every N]" % sys.argv[0], file=sys.stderr)
        return 2
    binary = args[0]
    # --every N runs every Nth case only: the sanitizer build, where each process is ~20x
    # slower to start, checks memory and UB on a deterministic subset of the same cases.
    cases = cases[::every]
    if not os.access(binary, os.X_OK):
        print("scipy_oracle: %s is not an executable" % binary, file=sys.stderr)
        return 2
    start = time.monotonic()
    workers = max(2, 2 * (os.cpu_count() or 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        results = list(pool.map(lambda c: run_orbit(binary, c["args"]), cases))
    run_s = time.monotonic() - start

    failed = []
    per_cat = {}
    for case, result in zip(cases, results):
        fails = check(case, result)
        stat = per_cat.setdefault(case["cat"], [0, 0])
        stat[0 if not fails else 1] += 1
        if fails:
            failed.append((case, fails))

    for case, fails in failed[:20]:
        print("FAIL [%s] %s" % (case["cat"], command_line(binary, case)))
        if "lock_dist" in case:
            print("     lock distance %.3g rad in %s" % (case["lock_dist"], case["seq"]))
        for f in fails:
            print("     " + f)
    if len(failed) > 20:
        print("... and %d more failing cases" % (len(failed) - 20))

    print("scipy_oracle: scipy %s, numpy %s, seed %d, %d orbit runs in %.1f s (%d workers)"
          % (__import__("scipy").__version__, np.__version__, SEED, len(cases), run_s, workers))
    print("cases per category (passed/total):")
    for cat in sorted(per_cat):
        ok, bad = per_cat[cat]
        print("  %-26s %5d/%d" % (cat, ok, ok + bad))
    print("euler conversions: %d away from lock (angles compared), %d near lock (1e-14..1e-3 rad, "
          "rotations compared), %d at lock (< 1e-14 rad)" % (euler_class_counts["away"],
                                                            euler_class_counts["near"],
                                                            euler_class_counts["lock"]))
    print("gimbal_lock reported true up to %.3g rad from the lock, false from %.3g rad; deliberate "
          "lock cases are at most %.3g rad away" % (lock_flag_span["max_true"], lock_flag_span["min_false"],
                                                 lock_flag_span["max_deliberate"]))
    print("largest absolute differences:")
    for q, desc in DESCRIPTION.items():
        v, case = maxdiff[q]
        tol = TOL.get(q)
        print("  %-62s %.3g  (tolerance %s)%s" % (desc, v, "%.0e" % tol if tol is not None else "none",
                                                  "" if case is None else "  at: " + " ".join(case["args"])))
    passed = len(cases) - len(failed)
    print("scipy_oracle: %d passed, %d failed" % (passed, len(failed)))
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main())
