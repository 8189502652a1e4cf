#pragma once
// Interpolation of rotations. Convention: t = 0 gives a, t = 1 gives b; values outside [0, 1]
// extrapolate. Since q and -q are the same rotation, every interpolant but lerp() first picks
// the representative of b on a's hemisphere (the short way, dot(a, b) >= 0) unless asked for
// the long way.

#include "math/euler.hpp"
#include "math/types.hpp"

namespace orbit::math {

enum class Path {
  Short,  ///< rotate through at most 180°
  Long,   ///< the other way round the same axis (through at least 180°)
};

/// Component-wise (1 - t) a + t b, exactly as written: not normalized, no hemisphere choice.
Quat lerp(const Quat& a, const Quat& b, double t);

/// normalize(lerp) on the chosen path. Cheap, unit length, but not constant speed.
Quat nlerp(const Quat& a, const Quat& b, double t, Path path = Path::Short);

/// Spherical linear interpolation of the rotations a and b (normalized first): constant angular
/// velocity, unit length, exact at both ends. Angles below 1e-6 rad use nlerp (the difference
/// is below 1e-19); exactly antipodal quaternions on the long path turn a full circle about an
/// axis chosen perpendicular to a. Throws InputError for zero or non-finite inputs.
Quat slerp(const Quat& a, const Quat& b, double t, Path path = Path::Short);

/// Shoemake's intermediate control point for key q between prev and next:
/// q exp(-(log(q⁻¹ next) + log(q⁻¹ prev)) / 4). Makes squad C1 at q. The three keys should be
/// on one hemisphere (see alignHemisphere()).
Quat squadControlPoint(const Quat& prev, const Quat& q, const Quat& next);

/// Spherical quadrangle interpolation between keys q0 and q1 with control points s0 and s1
/// (from squadControlPoint): slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 - t)), each slerp
/// along the arc between its inputs as given (no hemisphere flip, which would break C1).
Quat squad(const Quat& q0, const Quat& s0, const Quat& s1, const Quat& q1, double t);

/// b or -b, whichever is on a's hemisphere (dot >= 0).
Quat alignHemisphere(const Quat& a, const Quat& b);

/// Naive Euler-angle interpolation: each of the three angles interpolated linearly as the
/// numbers they are, then turned into a rotation. Its path depends on the sequence and goes
/// astray near gimbal lock, which is why slerp exists. Throws InputError when the sequences
/// differ.
Quat eulerLerp(const EulerAngles& a, const EulerAngles& b, double t);

}  // namespace orbit::math
