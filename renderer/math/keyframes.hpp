#pragma once
// Keyframed channels as glTF 2.0 animates nodes (the specification's appendix "Interpolation"):
// a track of key times, strictly increasing, and per key a value (STEP, LINEAR) or an in-tangent,
// a value and an out-tangent (CUBICSPLINE, in that order, as glTF stores them). Sampling at t:
//   - before the first key and after the last, the first and last values (clamped);
//   - STEP: the value of the last key at or before t;
//   - LINEAR: with u = (t - t_k) / (t_k+1 - t_k), (1 - u)·v_k + u·v_k+1 for vectors, and for
//     rotations slerp taking the short path (v_k+1 negated when the dot product is negative);
//   - CUBICSPLINE: the cubic Hermite spline with tangents scaled by the key interval,
//     (2u³ - 3u² + 1)·v_k + (u³ - 2u² + u)·Δt·b_k + (-2u³ + 3u²)·v_k+1 + (u³ - u²)·Δt·a_k+1,
//     b_k the out-tangent of key k and a_k+1 the in-tangent of key k+1; a rotation is normalized
//     after it.
// Quaternions are (w, x, y, z) here, as everywhere in the project; glTF's [x, y, z, w] is
// converted where files are read. Everything is double precision.

#include <string>
#include <vector>

#include "math/types.hpp"

namespace orbit::math {

enum class Interpolation { Step, Linear, CubicSpline };

/// "STEP", "LINEAR" or "CUBICSPLINE" (glTF's names). Throws InputError otherwise.
Interpolation parseInterpolation(const std::string& name);

template <typename Value>
struct Track {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<double> times;  ///< strictly increasing, finite
  std::vector<Value> values;  ///< one a key, or three (in-tangent, value, out-tangent) for CUBICSPLINE
};

using Vec3Track = Track<Vec3>;  ///< translation or scale
using QuatTrack = Track<Quat>;  ///< rotation

/// Throws InputError, naming `what`, for no keys, times that are not finite or not strictly
/// increasing, the wrong number of values, or values that are not finite (and for rotations,
/// a zero quaternion among the key values).
void checkTrack(const Vec3Track& track, const std::string& what);
void checkTrack(const QuatTrack& track, const std::string& what);

/// The track's value at time t (see above). The track must have passed checkTrack().
Vec3 sample(const Vec3Track& track, double t);
/// A unit quaternion.
Quat sample(const QuatTrack& track, double t);

/// The first and last key times.
double startTime(const Vec3Track& track);
double endTime(const Vec3Track& track);
double startTime(const QuatTrack& track);
double endTime(const QuatTrack& track);

}  // namespace orbit::math
