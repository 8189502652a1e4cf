#include "camera/flythrough_path.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"
#include "math/interpolation.hpp"
#include "math/quaternion.hpp"

namespace orbit::camera {
namespace {

math::Vec3 vectorPart(const math::Quat& q) { return {q.x, q.y, q.z}; }
math::Quat pure(const math::Vec3& v) { return {0.0, v.x, v.y, v.z}; }

/// log(a⁻¹ b) of unit quaternions, as a vector: the half-angle rotation vector from a to b
/// along the arc between them as stored.
math::Vec3 logBetween(const math::Quat& a, const math::Quat& b) {
  return vectorPart(math::log(math::multiply(math::conjugate(a), b)));
}

/// Centripetal knot spacing |b - a|^(1/2); 0 for coincident points.
double knotSpacing(const math::Vec3& a, const math::Vec3& b) { return std::sqrt(glm::length(b - a)); }

}  // namespace

OrientationMethod OrientationMethod::parse(const std::string& text) {
  OrientationMethod m;
  if (text == "slerp") return m;
  if (text == "squad") {
    m.kind = OrientationInterp::Squad;
    return m;
  }
  if (text.rfind("euler:", 0) == 0) {
    m.kind = OrientationInterp::EulerLerp;
    m.sequence = math::EulerSequence::parse(std::string_view(text).substr(6));
    return m;
  }
  throw InputError("orientation interpolation '" + text + "': expected slerp, squad or euler:SEQ");
}

PositionInterp parsePositionInterp(const std::string& text) {
  if (text == "linear") return PositionInterp::Linear;
  if (text == "catmull-rom") return PositionInterp::CatmullRom;
  throw InputError("position interpolation '" + text + "': expected linear or catmull-rom");
}

FlythroughPath::FlythroughPath(std::vector<Keyframe> keys, OrientationMethod orientation, PositionInterp position)
    : keys_(std::move(keys)), orientation_(orientation), position_(position) {
  if (keys_.size() < 2) throw InputError("a fly-through needs at least 2 keys, got " + std::to_string(keys_.size()));
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    Keyframe& k = keys_[i];
    if (!std::isfinite(k.time)) throw InputError("fly-through key " + std::to_string(i) + ": time is not finite");
    if (i > 0 && !(k.time > keys_[i - 1].time))
      throw InputError("fly-through key " + std::to_string(i) + ": time must be greater than the previous key's");
    if (!std::isfinite(k.position.x) || !std::isfinite(k.position.y) || !std::isfinite(k.position.z))
      throw InputError("fly-through key " + std::to_string(i) + ": position is not finite");
    if (!math::isFinite(k.orientation) || math::norm(k.orientation) == 0.0)
      throw InputError("fly-through key " + std::to_string(i) + ": orientation is not a rotation (zero or not finite)");
    k.orientation = math::normalize(k.orientation);
    if (i > 0) {
      k.orientation = math::alignHemisphere(keys_[i - 1].orientation, k.orientation);
      if (k.longWay) k.orientation = -k.orientation;
    }
  }
  if (orientation_.kind != OrientationInterp::Squad) return;
  const std::size_t n = keys_.size();
  squadIn_.resize(n);
  squadOut_.resize(n);
  squadOut_.front() = keys_.front().orientation;
  squadIn_.back() = keys_.back().orientation;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const math::Quat& q = keys_[i].orientation;
    const math::Vec3 toNext = logBetween(q, keys_[i + 1].orientation);
    const math::Vec3 toPrev = logBetween(q, keys_[i - 1].orientation);
    const double hOut = keys_[i + 1].time - keys_[i].time;
    const double hIn = keys_[i].time - keys_[i - 1].time;
    // Body angular velocity at the key (half-angle units per second): the whole turn from the
    // previous key to the next over the whole time, as Catmull-Rom's tangent is; with uneven
    // spacing this overshoots far less than the mean of the two one-sided velocities would.
    // Squad leaves q along toNext + 2 log(q⁻¹ s) per unit u; choosing s so that this is w·h on
    // each side makes the velocity per second the same on both.
    const math::Vec3 w = (toNext - toPrev) / (hIn + hOut);
    squadOut_[i] = math::multiply(q, math::exp(pure((w * hOut - toNext) * 0.5)));
    squadIn_[i] = math::multiply(q, math::exp(pure((-w * hIn - toPrev) * 0.5)));
  }
}

std::size_t FlythroughPath::segmentAt(double t) const {
  // The last key that starts at or before t, but never the final key itself.
  const auto it =
      std::upper_bound(keys_.begin(), keys_.end(), t, [](double value, const Keyframe& k) { return value < k.time; });
  const std::size_t after = static_cast<std::size_t>(it - keys_.begin());
  return std::clamp<std::size_t>(after, 1, keys_.size() - 1) - 1;
}

math::Vec3 FlythroughPath::positionIn(std::size_t i, double u) const {
  const math::Vec3& p1 = keys_[i].position;
  const math::Vec3& p2 = keys_[i + 1].position;
  if (position_ == PositionInterp::Linear) return p1 + (p2 - p1) * u;
  // Phantom neighbours at the ends mirror the inner key: p0 = 2 p1 - p2.
  const math::Vec3 p0 = i > 0 ? keys_[i - 1].position : 2.0 * p1 - p2;
  const math::Vec3 p3 = i + 2 < keys_.size() ? keys_[i + 2].position : 2.0 * p2 - p1;
  const double d12 = knotSpacing(p1, p2);
  if (d12 == 0.0) return p1;  // the segment stands still
  // A coincident neighbour has no direction to give: space it like the segment itself.
  double d01 = knotSpacing(p0, p1), d23 = knotSpacing(p2, p3);
  if (d01 == 0.0) d01 = d12;
  if (d23 == 0.0) d23 = d12;
  // Barry and Goldman's pyramid with knots t0 = 0, t1, t2, t3.
  const double t0 = 0.0, t1 = d01, t2 = t1 + d12, t3 = t2 + d23;
  const double t = t1 + u * d12;
  const math::Vec3 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
  const math::Vec3 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
  const math::Vec3 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
  const math::Vec3 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
  const math::Vec3 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
  return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

math::Quat FlythroughPath::orientationIn(std::size_t i, double u) const {
  const math::Quat& a = keys_[i].orientation;
  const math::Quat& b = keys_[i + 1].orientation;
  switch (orientation_.kind) {
    case OrientationInterp::Slerp:
      // b was stored on the hemisphere that makes this arc the wanted one.
      return math::slerp(a, b, u, math::dot(a, b) >= 0.0 ? math::Path::Short : math::Path::Long);
    case OrientationInterp::Squad:
      // Squad's inner arc between the control points cannot follow a turn of more than 180°:
      // a segment that ends at a long_way key is slerped the long way instead.
      if (keys_[i + 1].longWay) return math::slerp(a, b, u, math::Path::Long);
      return math::normalize(math::squad(a, squadOut_[i], squadIn_[i + 1], b, u));
    case OrientationInterp::EulerLerp:
      return math::eulerLerp(math::toEuler(a, orientation_.sequence), math::toEuler(b, orientation_.sequence), u);
  }
  return a;
}

Pose FlythroughPath::at(double t) const {
  t = std::clamp(t, startTime(), endTime());
  const std::size_t i = segmentAt(t);
  for (std::size_t k : {i, i + 1})
    if (t == keys_[k].time) return Pose{keys_[k].orientation, keys_[k].position};
  const double u = (t - keys_[i].time) / (keys_[i + 1].time - keys_[i].time);
  return Pose{orientationIn(i, u), positionIn(i, u)};
}

}  // namespace orbit::camera
