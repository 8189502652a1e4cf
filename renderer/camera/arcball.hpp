#pragma once
// Shoemake's arcball (Graphics Gems IV, 1994; "ARCBALL", Graphics Interface 1992), as docs/design.md
// states it (binding):
//   - a screen point (pixels, x right, y down, origin at the top-left corner) maps onto a ball
//     of radius min(width, height) / 2 centred in the viewport; ball coordinates are x right,
//     y up, z toward the viewer (view space); a point outside the ball goes to its rim (z = 0);
//   - a drag from ball point p0 to p1 is the quaternion q = (p0·p1, p0×p1): a rotation about
//     p0×p1 by twice the arc between them, so that a drag from the centre to the rim is a half
//     turn. It is computed from the drag's start point, never accumulated step by step, so it
//     depends only on the two endpoints;
//   - with constraint axes (view-space unit vectors), both points are projected onto the great
//     circle perpendicular to one axis, which makes q a rotation about that axis only; the axis
//     is the one whose circle passes nearest the point where the drag began (as in the paper).
// q turns the model in view space; orbit_controller.hpp turns it into a camera motion.

#include <optional>
#include <vector>

#include "math/types.hpp"

namespace orbit::camera {

/// A viewport's size in pixels (both > 0).
struct Viewport {
  double width = 1.0;
  double height = 1.0;
};

/// The point on the unit ball under pixel (x, y) of `viewport`: (x, y) relative to the centre,
/// divided by the radius min(width, height) / 2, y flipped to point up, z = sqrt(1 - x² - y²);
/// outside the ball the point is pulled to the rim (z = 0). Always unit length; a non-finite
/// position maps to the centre (0, 0, 1).
math::Vec3 ballPoint(const Viewport& viewport, double x, double y);

/// The drag rotation (p0·p1, p0×p1) between two unit ball points: about p0×p1 by twice the
/// angle between them. Unit length when p0 and p1 are.
math::Quat arcRotation(const math::Vec3& from, const math::Vec3& to);

/// The ball point p projected onto the great circle perpendicular to the unit `axis`, on the
/// half of the ball facing the viewer (z >= 0). When p lies on the axis itself any point of the
/// circle would do: a fixed one is returned.
math::Vec3 constrainToAxis(const math::Vec3& p, const math::Vec3& axis);

/// Index of the axis whose constraint circle passes nearest the ball point p (the largest
/// p · constrainToAxis(p, axis)). `axes` must not be empty.
std::size_t nearestAxis(const math::Vec3& p, const std::vector<math::Vec3>& axes);

/// One drag at a time: begin() at the press, update() at every motion, end() at the release.
class Arcball {
 public:
  explicit Arcball(const Viewport& viewport) : viewport_(viewport) {}

  void setViewport(const Viewport& viewport) { viewport_ = viewport; }
  const Viewport& viewport() const { return viewport_; }

  /// View-space unit axes that constrain the next drag; empty for a free drag. Takes effect at
  /// the next begin().
  void setConstraintAxes(std::vector<math::Vec3> axes) { axes_ = std::move(axes); }

  /// Starts a drag at pixel (x, y), choosing the constraint axis, if any.
  void begin(double x, double y);
  /// The rotation of the whole drag so far, from its start to pixel (x, y); unit length.
  /// Identity when no drag is in progress.
  math::Quat update(double x, double y) const;
  /// Ends the drag.
  void end() { start_.reset(); }

  bool dragging() const { return start_.has_value(); }
  /// The constraint axis the current drag uses, if any.
  std::optional<std::size_t> activeAxis() const { return active_; }

 private:
  math::Vec3 constrained(const math::Vec3& p) const;

  Viewport viewport_;
  std::vector<math::Vec3> axes_;
  std::optional<math::Vec3> start_;  ///< ball point of the press (constrained when an axis is active)
  std::optional<std::size_t> active_;
};

}  // namespace orbit::camera
