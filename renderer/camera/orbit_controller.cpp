#include "camera/orbit_controller.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/interpolation.hpp"
#include "math/quaternion.hpp"

namespace orbit::camera {

Pose pose(const Bookmark& bookmark) { return orbitPose(bookmark.target, bookmark.distance, bookmark.orientation); }

Bookmark interpolate(const Bookmark& a, const Bookmark& b, double t) {
  if (t == 0.0) return a;  // the ends exactly, not to rounding
  if (t == 1.0) return b;
  Bookmark out;
  out.target = a.target + (b.target - a.target) * t;
  out.distance = std::exp(std::log(a.distance) + (std::log(b.distance) - std::log(a.distance)) * t);
  out.orientation = math::slerp(a.orientation, b.orientation, t);
  return out;
}

TurntableAngles turntableAngles(const math::Quat& orientation, const math::Vec3& up) {
  const math::Quat local = math::multiply(math::conjugate(upFrame(up)), math::normalize(orientation));
  const math::Vec3 back = math::rotate(local, {0.0, 0.0, 1.0});
  TurntableAngles a;
  const double horizontal = std::hypot(back.x, back.z);
  // Not asin(back.y): next to a pole, back.y = 1 - (rounding) and asin turns that 1e-16 into
  // 1e-8 rad of pitch; atan2 keeps full precision there.
  a.pitch = std::atan2(back.y, horizontal);
  if (horizontal > 1e-9) {
    a.yaw = std::atan2(back.x, back.z);
  } else {
    // Looking straight down or up: Ry(yaw)·Rx(∓90°) takes the camera's up (0,1,0) to
    // ±(-sin yaw, 0, -cos yaw).
    const math::Vec3 camUp = math::rotate(local, {0.0, 1.0, 0.0});
    const double s = back.y > 0.0 ? 1.0 : -1.0;
    a.yaw = std::atan2(-camUp.x * s, -camUp.z * s);
  }
  return a;
}

OrbitController::OrbitController(const Viewport& viewport, const Bookmark& start, const OrbitSettings& settings)
    : viewport_(viewport), settings_(settings), view_(start), arcball_(viewport) {
  view_.orientation = math::normalize(view_.orientation);
  syncTurntableAngles();
}

void OrbitController::setViewport(const Viewport& viewport) {
  viewport_ = viewport;
  arcball_.setViewport(viewport);
}

void OrbitController::syncTurntableAngles() {
  const TurntableAngles a = turntableAngles(view_.orientation, settings_.up);
  yaw_ = a.yaw;
  pitch_ = a.pitch;
}

void OrbitController::applyTurntable() {
  pitch_ = std::clamp(pitch_, -settings_.maxPitch, settings_.maxPitch);
  view_.orientation = orbitOrientation(yaw_, pitch_, settings_.up);
}

void OrbitController::setMode(OrbitMode mode) {
  grabEnd();
  mode_ = mode;
  syncTurntableAngles();
  if (mode_ == OrbitMode::Turntable) applyTurntable();
}

std::vector<math::Vec3> OrbitController::constraintAxesInView(const math::Quat& c) const {
  if (constraint_ == ConstraintAxes::None) return {};
  std::vector<math::Vec3> axes{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}};
  if (constraint_ == ConstraintAxes::Camera) return axes;
  // A world-space axis a is C⁻¹·a in view space; an object's axes are its orientation's columns.
  const math::Quat toView = math::conjugate(c);
  for (math::Vec3& a : axes) {
    const math::Vec3 world = constraint_ == ConstraintAxes::Object ? math::rotate(object_, a) : a;
    a = glm::normalize(math::rotate(toView, world));
  }
  return axes;
}

void OrbitController::grabBegin(double x, double y) {
  grab_ = Grab{x, y, view_.orientation, yaw_, pitch_};
  if (mode_ == OrbitMode::Free) {
    arcball_.setConstraintAxes(constraintAxesInView(view_.orientation));
    arcball_.begin(x, y);
  }
}

void OrbitController::grabUpdate(double x, double y) {
  if (!grab_) return;
  if (mode_ == OrbitMode::Free) {
    // The model turns by q in view space, so the camera turns by q* about the target.
    view_.orientation = math::normalize(math::multiply(grab_->orientation, math::conjugate(arcball_.update(x, y))));
    syncTurntableAngles();
    return;
  }
  const double radiansPerPixel = std::numbers::pi / std::min(viewport_.width, viewport_.height);
  yaw_ = grab_->yaw - (x - grab_->x) * radiansPerPixel;
  pitch_ = grab_->pitch + (y - grab_->y) * radiansPerPixel;
  applyTurntable();
}

void OrbitController::grabEnd() {
  grab_.reset();
  arcball_.end();
}

void OrbitController::pan(double dx, double dy) {
  const Pose p = pose();
  const double worldPerPixel = 2.0 * view_.distance * std::tan(settings_.fovY / 2.0) / viewport_.height;
  view_.target += (-p.right() * dx + p.up() * dy) * worldPerPixel;
}

void OrbitController::scroll(double amount) {
  const double d = view_.distance * std::exp(-settings_.zoomRate * amount);
  view_.distance =
      std::clamp(std::isfinite(d) ? d : settings_.maxDistance, settings_.minDistance, settings_.maxDistance);
}

void OrbitController::frameAll(const math::Vec3& center, double radius) {
  view_.target = center;
  view_.distance = fitDistance(radius > 0.0 ? radius : 1.0, settings_.fovY, viewport_.width / viewport_.height);
}

void OrbitController::jumpTo(const Bookmark& view) {
  grabEnd();
  view_ = view;
  view_.orientation = math::normalize(view_.orientation);
  syncTurntableAngles();
  if (mode_ == OrbitMode::Turntable) applyTurntable();
}

}  // namespace orbit::camera
