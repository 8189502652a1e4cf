#pragma once
// Camera geometry of docs/design.md ("Scenes", "Camera geometry"; binding):
//   - a camera orientation is its camera-to-world rotation C: the camera looks along C·(0,0,-1)
//     with C·(0,1,0) up; an orbit camera sits at target + C·(0, 0, distance);
//   - azimuth a and elevation e (radians here) mean C = U · Ry(a) · Rx(-e), where U is the
//     shortest rotation taking +Y onto the scene's up axis (identity for +Y up): the camera at
//     target + distance·U·(sin a cos e, sin e, cos a cos e);
//   - the projection is a pinhole with square pixels, principal point at the image centre and a
//     vertical field of view; it maps to Vulkan's clip space (x right, y down, depth 0..1) in
//     the matrix itself, so row 0 of the image is the top of the view.
// Matrices are GLM's, column vectors, double precision.

#include "math/types.hpp"

namespace orbit::camera {

/// The shortest rotation taking +Y onto `up` (unit length); for up = -Y, the half turn about +X.
math::Quat upFrame(const math::Vec3& up);

/// C = upFrame(up) · Ry(azimuth) · Rx(-elevation).
math::Quat orbitOrientation(double azimuth, double elevation, const math::Vec3& up = {0.0, 1.0, 0.0});

/// Where a camera is and which way it faces: camera-to-world rotation and eye position.
struct Pose {
  math::Quat orientation{1.0, 0.0, 0.0, 0.0};  ///< C, unit
  math::Vec3 position{0.0, 0.0, 0.0};

  math::Vec3 forward() const;  ///< C·(0, 0, -1)
  math::Vec3 up() const;       ///< C·(0, 1, 0)
  math::Vec3 right() const;    ///< C·(1, 0, 0)
};

/// The camera at target + C·(0, 0, distance), facing the target.
Pose orbitPose(const math::Vec3& target, double distance, const math::Quat& orientation);

/// The distance at which a sphere of `radius` fills the narrower of the two fields of view
/// (vertical `fovY`, horizontal from `aspect` = width / height), with `margin` (>= 1) to spare.
double fitDistance(double radius, double fovY, double aspect, double margin = 1.1);

/// The world-to-camera matrix of `pose` (inverse of [C | position]).
math::Mat4 viewMatrix(const Pose& pose);

/// Pinhole projection into Vulkan clip space: camera-space (x, y, -z) at depth `near` maps to
/// depth 0 and at `far` to 1; +Y in view space goes to the top of the image (clip y = -1).
math::Mat4 perspective(double fovY, double aspect, double near, double far);

/// Near and far planes that hold a sphere (centre, radius) seen from `pose`, with near kept at
/// least a small fraction of far so that depth precision stays usable when the eye is inside.
struct DepthRange {
  double near;
  double far;
};
DepthRange depthRange(const Pose& pose, const math::Vec3& center, double radius);

}  // namespace orbit::camera
