#include "math/keyframes.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"
#include "math/interpolation.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Quat& q) { return isFinite(q); }

std::size_t valuesPerKey(Interpolation interpolation) { return interpolation == Interpolation::CubicSpline ? 3 : 1; }

template <typename Value>
void checkTimesAndValues(const Track<Value>& track, const std::string& what) {
  if (track.times.empty()) throw InputError(what + ": no keys");
  for (std::size_t k = 0; k < track.times.size(); ++k) {
    if (!std::isfinite(track.times[k])) throw InputError(what + ": key time " + std::to_string(k) + " is not finite");
    if (k > 0 && !(track.times[k] > track.times[k - 1]))
      throw InputError(what + ": key times must increase strictly (key " + std::to_string(k) + ")");
  }
  const std::size_t expected = track.times.size() * valuesPerKey(track.interpolation);
  if (track.values.size() != expected)
    throw InputError(what + ": " + std::to_string(track.values.size()) + " values for " +
                     std::to_string(track.times.size()) + " keys, expected " + std::to_string(expected));
  for (std::size_t i = 0; i < track.values.size(); ++i)
    if (!finite(track.values[i])) throw InputError(what + ": value " + std::to_string(i) + " is not finite");
}

/// The key k with times[k] <= t < times[k + 1] and u in [0, 1); t inside the track's range.
struct Segment {
  std::size_t k;
  double u, dt;
};

template <typename Value>
Segment segmentAt(const Track<Value>& track, double t) {
  const auto after = std::upper_bound(track.times.begin(), track.times.end(), t);
  const auto k = static_cast<std::size_t>(after - track.times.begin()) - 1;
  const double dt = track.times[k + 1] - track.times[k];
  return {k, (t - track.times[k]) / dt, dt};
}

/// The key's value (the middle of three for CUBICSPLINE).
template <typename Value>
const Value& keyValue(const Track<Value>& track, std::size_t k) {
  return track.values[k * valuesPerKey(track.interpolation) + (track.interpolation == Interpolation::CubicSpline)];
}

/// The cubic Hermite spline between keys k and k + 1, component by component.
template <typename Value>
Value hermite(const Track<Value>& track, const Segment& s) {
  const double u = s.u, u2 = u * u, u3 = u2 * u;
  const Value& p0 = track.values[3 * s.k + 1];
  const Value& m0 = track.values[3 * s.k + 2];  // out-tangent of key k
  const Value& p1 = track.values[3 * (s.k + 1) + 1];
  const Value& m1 = track.values[3 * (s.k + 1)];  // in-tangent of key k + 1
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * s.dt * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * s.dt * m1;
}

/// Clamped at both ends; otherwise the segment's `interpolate`.
template <typename Value, typename Interpolate>
Value sampleClamped(const Track<Value>& track, double t, Interpolate interpolate) {
  if (!(t > track.times.front())) return keyValue(track, 0);  // NaN too: the first value
  if (t >= track.times.back()) return keyValue(track, track.times.size() - 1);
  const Segment s = segmentAt(track, t);
  if (track.interpolation == Interpolation::Step) return keyValue(track, s.k);
  return interpolate(s);
}

}  // namespace

Interpolation parseInterpolation(const std::string& name) {
  if (name == "STEP") return Interpolation::Step;
  if (name == "LINEAR") return Interpolation::Linear;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  throw InputError("interpolation '" + name + "': expected STEP, LINEAR or CUBICSPLINE");
}

void checkTrack(const Vec3Track& track, const std::string& what) { checkTimesAndValues(track, what); }

void checkTrack(const QuatTrack& track, const std::string& what) {
  checkTimesAndValues(track, what);
  for (std::size_t k = 0; k < track.times.size(); ++k)
    if (norm(keyValue(track, k)) == 0.0)
      throw InputError(what + ": key " + std::to_string(k) + " is a zero quaternion");
}

Vec3 sample(const Vec3Track& track, double t) {
  return sampleClamped(track, t, [&track](const Segment& s) {
    if (track.interpolation == Interpolation::CubicSpline) return hermite(track, s);
    return (1.0 - s.u) * track.values[s.k] + s.u * track.values[s.k + 1];
  });
}

Quat sample(const QuatTrack& track, double t) {
  const Quat q = sampleClamped(track, t, [&track](const Segment& s) {
    if (track.interpolation == Interpolation::CubicSpline) return hermite(track, s);
    return slerp(track.values[s.k], track.values[s.k + 1], s.u, Path::Short);
  });
  return normalize(q);
}

double startTime(const Vec3Track& track) { return track.times.front(); }
double endTime(const Vec3Track& track) { return track.times.back(); }
double startTime(const QuatTrack& track) { return track.times.front(); }
double endTime(const QuatTrack& track) { return track.times.back(); }

}  // namespace orbit::math
