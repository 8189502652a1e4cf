#pragma once
// The glTF 2.0 specification's appendix on interpolation, written out for the tests,
// independently of math/keyframes.hpp: STEP, LINEAR (lerp for vectors, the appendix's slerp with
// its sign rule for rotations) and CUBICSPLINE (the Hermite basis with tangents scaled by the key
// interval, rotations normalized), clamped outside the keys. Quaternions are (w, x, y, z).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "math/keyframes.hpp"

namespace orbit::testing {

using math::Interpolation;
using math::Quat;
using math::QuatTrack;
using math::Vec3;
using math::Vec3Track;

/// The appendix's slerp(a, b, t): a = arccos(|dot|), s = dot / |dot|,
/// (sin(a(1 - t)) / sin(a))·q_a + s·(sin(a t) / sin(a))·q_b; a linear blend when a is tiny.
inline Quat specSlerp(const Quat& qa, const Quat& qb, double t) {
  const double d = qa.w * qb.w + qa.x * qb.x + qa.y * qb.y + qa.z * qb.z;
  const double s = d < 0 ? -1.0 : 1.0;
  const double a = std::acos(std::min(1.0, std::abs(d)));
  double wa = 1 - t, wb = s * t;
  if (a > 1e-9) {
    wa = std::sin(a * (1 - t)) / std::sin(a);
    wb = s * std::sin(a * t) / std::sin(a);
  }
  return Quat(wa * qa.w + wb * qb.w, wa * qa.x + wb * qb.x, wa * qa.y + wb * qb.y, wa * qa.z + wb * qb.z);
}

/// The key interval holding t (t inside the keys): k and the normalized time u.
inline std::pair<std::size_t, double> interval(const std::vector<double>& times, double t) {
  std::size_t k = 0;
  while (k + 2 < times.size() && t >= times[k + 1]) ++k;
  return {k, (t - times[k]) / (times[k + 1] - times[k])};
}

template <typename V>
V specHermite(const std::vector<double>& times, const std::vector<V>& v, double t) {
  const auto [k, u] = interval(times, t);
  const double td = times[k + 1] - times[k];
  const V p0 = v[3 * k + 1], b0 = v[3 * k + 2], p1 = v[3 * k + 4], a1 = v[3 * k + 3];
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  return h00 * p0 + h10 * td * b0 + h01 * p1 + h11 * td * a1;
}

/// The value the specification gives at t for a vector track.
inline Vec3 specVector(const Vec3Track& track, double t) {
  const bool cubic = track.interpolation == Interpolation::CubicSpline;
  const auto value = [&](std::size_t k) { return track.values[cubic ? 3 * k + 1 : k]; };
  if (t <= track.times.front()) return value(0);
  if (t >= track.times.back()) return value(track.times.size() - 1);
  const auto [k, u] = interval(track.times, t);
  if (track.interpolation == Interpolation::Step) return value(k);
  if (!cubic) return (1 - u) * value(k) + u * value(k + 1);
  return specHermite(track.times, track.values, t);
}

/// And for a rotation track (unit length).
inline Quat specRotation(const QuatTrack& track, double t) {
  const bool cubic = track.interpolation == Interpolation::CubicSpline;
  const auto value = [&](std::size_t k) { return track.values[cubic ? 3 * k + 1 : k]; };
  Quat q;
  if (t <= track.times.front()) {
    q = value(0);
  } else if (t >= track.times.back()) {
    q = value(track.times.size() - 1);
  } else {
    const auto [k, u] = interval(track.times, t);
    q = track.interpolation == Interpolation::Step ? value(k)
        : cubic                                    ? specHermite(track.times, track.values, t)
                                                   : specSlerp(value(k), value(k + 1), u);
  }
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return Quat(q.w / n, q.x / n, q.y / n, q.z / n);
}

}  // namespace orbit::testing
