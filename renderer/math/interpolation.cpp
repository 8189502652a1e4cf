#include "math/interpolation.hpp"

#include <cmath>

#include "base/error.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

Quat scaled(const Quat& q, double s) { return Quat(s * q.w, s * q.x, s * q.y, s * q.z); }
Quat sum(const Quat& a, const Quat& b) { return Quat(a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z); }
Quat difference(const Quat& a, const Quat& b) { return Quat(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z); }

/// b or -b as the path asks: on a's hemisphere for the short way, opposite it for the long way.
Quat endFor(const Quat& a, const Quat& b, Path path) {
  const double d = dot(a, b);
  const bool flip = path == Path::Short ? d < 0.0 : d > 0.0;
  return flip ? scaled(b, -1.0) : b;
}

/// Constant-speed motion along the great circle from unit a to unit b, as given.
Quat arc(const Quat& a, const Quat& b, double t) {
  // The 4D angle between a and b from half-chord lengths: accurate near 0 and near π, where
  // acos(dot) loses half its digits.
  const double theta = 2.0 * std::atan2(norm(difference(b, a)), norm(sum(b, a)));
  if (theta < 1e-6) return normalize(sum(scaled(a, 1.0 - t), scaled(b, t)));
  // Orthonormal basis {a, u} of the circle's plane; u is b's component perpendicular to a,
  // b - (a·b) a, written as (b ∓ a) ± (|b ∓ a|² / 2) a so that no digits cancel when b is
  // close to a or to -a (for unit a, b: 1 ∓ a·b = |b ∓ a|² / 2).
  Quat u;
  if (dot(a, b) >= 0.0) {
    const Quat d = difference(b, a);
    u = sum(d, scaled(a, 0.5 * dot(d, d)));
  } else {
    const Quat s = sum(b, a);
    u = difference(s, scaled(a, 0.5 * dot(s, s)));
  }
  const double un = norm(u);
  if (un < 1e-300) {
    // b = -a exactly: every great circle through a reaches it; take one through a unit
    // quaternion perpendicular to a.
    u = Quat(-a.x, a.w, -a.z, a.y);
  } else {
    u = scaled(u, 1.0 / un);
  }
  return normalize(sum(scaled(a, std::cos(t * theta)), scaled(u, std::sin(t * theta))));
}

}  // namespace

Quat lerp(const Quat& a, const Quat& b, double t) { return sum(scaled(a, 1.0 - t), scaled(b, t)); }

Quat alignHemisphere(const Quat& a, const Quat& b) { return endFor(a, b, Path::Short); }

Quat nlerp(const Quat& a, const Quat& b, double t, Path path) {
  const Quat ua = normalize(a);
  return normalize(lerp(ua, endFor(ua, normalize(b), path), t));
}

Quat slerp(const Quat& a, const Quat& b, double t, Path path) {
  if (!std::isfinite(t)) throw InputError("slerp: t is not finite");
  const Quat ua = normalize(a);
  const Quat ub = endFor(ua, normalize(b), path);
  // The ends are returned as they are, not as cos/sin of the arc round them.
  if (t == 0.0) return ua;
  if (t == 1.0) return ub;
  return arc(ua, ub, t);
}

Quat squadControlPoint(const Quat& prev, const Quat& q, const Quat& next) {
  const Quat uq = normalize(q);
  const Quat inv = conjugate(uq);
  const Quat l = sum(log(multiply(inv, normalize(next))), log(multiply(inv, normalize(prev))));
  return normalize(multiply(uq, exp(scaled(l, -0.25))));
}

Quat squad(const Quat& q0, const Quat& s0, const Quat& s1, const Quat& q1, double t) {
  if (!std::isfinite(t)) throw InputError("squad: t is not finite");
  const Quat outer = arc(normalize(q0), normalize(q1), t);
  const Quat inner = arc(normalize(s0), normalize(s1), t);
  return arc(outer, inner, 2.0 * t * (1.0 - t));
}

Quat eulerLerp(const EulerAngles& a, const EulerAngles& b, double t) {
  if (!(a.seq == b.seq))
    throw InputError("eulerLerp: sequences differ (" + a.seq.name() + " and " + b.seq.name() + ")");
  EulerAngles e{a.seq, {}, false};
  for (std::size_t i = 0; i < 3; ++i) e.angles[i] = (1.0 - t) * a.angles[i] + t * b.angles[i];
  return toQuat(e);
}

}  // namespace orbit::math
