#include "camera/arcball.hpp"

#include <algorithm>
#include <cmath>

namespace orbit::camera {

math::Vec3 ballPoint(const Viewport& viewport, double x, double y) {
  const double radius = std::min(viewport.width, viewport.height) / 2.0;
  const double bx = (x - viewport.width / 2.0) / radius;
  const double by = (viewport.height / 2.0 - y) / radius;                // screen y grows down, ball y up
  if (!std::isfinite(bx) || !std::isfinite(by)) return {0.0, 0.0, 1.0};  // no position: the centre
  const double r = std::hypot(bx, by);                                   // no overflow for far-away points
  if (r >= 1.0) return {bx / r, by / r, 0.0};
  return {bx, by, std::sqrt((1.0 - r) * (1.0 + r))};
}

math::Quat arcRotation(const math::Vec3& from, const math::Vec3& to) {
  const math::Vec3 axis = glm::cross(from, to);
  return {glm::dot(from, to), axis.x, axis.y, axis.z};
}

math::Vec3 constrainToAxis(const math::Vec3& p, const math::Vec3& axis) {
  math::Vec3 onPlane = p - axis * glm::dot(axis, p);
  const double length = glm::length(onPlane);
  if (length > 1e-12) {
    if (onPlane.z < 0.0) onPlane = -onPlane;
    return onPlane / length;
  }
  // p is on the axis: any point of the circle is as near as any other.
  if (std::abs(axis.z) >= 1.0 - 1e-12) return {1.0, 0.0, 0.0};
  return glm::normalize(math::Vec3(-axis.y, axis.x, 0.0));
}

std::size_t nearestAxis(const math::Vec3& p, const std::vector<math::Vec3>& axes) {
  std::size_t best = 0;
  double bestDot = -2.0;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    const double d = glm::dot(p, constrainToAxis(p, axes[i]));
    if (d > bestDot) {
      bestDot = d;
      best = i;
    }
  }
  return best;
}

math::Vec3 Arcball::constrained(const math::Vec3& p) const { return active_ ? constrainToAxis(p, axes_[*active_]) : p; }

void Arcball::begin(double x, double y) {
  const math::Vec3 p = ballPoint(viewport_, x, y);
  active_.reset();
  if (!axes_.empty()) active_ = nearestAxis(p, axes_);
  start_ = constrained(p);
}

math::Quat Arcball::update(double x, double y) const {
  if (!start_) return {1.0, 0.0, 0.0, 0.0};
  const math::Quat q = arcRotation(*start_, constrained(ballPoint(viewport_, x, y)));
  return q / std::sqrt(glm::dot(q, q));  // unit already, up to rounding
}

}  // namespace orbit::camera
