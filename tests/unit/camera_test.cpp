// Camera geometry against docs/design.md's statements, each checked from its own formula rather than
// from the code under test: the orbit position formula, Blender's front view for +Z up, the
// image sides of world +X and +Y, Vulkan's depth range, and fitting.
#include <cmath>

#include <gtest/gtest.h>

#include "camera/camera_geometry.hpp"
#include "math/types.hpp"

namespace orbit::camera {
namespace camera_test {

using math::Vec3;
using math::Vec4;

constexpr double kTol = 1e-12;

void expectNear(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

// Clip -> normalized device coordinates: x right, y down, depth 0..1.
Vec3 project(const Pose& pose, const Vec3& world, double aspect = 1.0) {
  const math::Mat4 m = perspective(math::radians(45.0), aspect, 0.1, 100.0) * viewMatrix(pose);
  const Vec4 clip = m * Vec4(world, 1.0);
  return Vec3(clip) / clip.w;
}

TEST(CameraGeometry, OrbitPositionMatchesTheDesignFormula) {
  const Vec3 target{0.5, -1.0, 2.0};
  for (double a : {0.0, 30.0, 90.0, 180.0, 270.0, -45.0})
    for (double e : {0.0, 45.0, -45.0, 89.9, -89.9}) {
      const double ar = math::radians(a), er = math::radians(e);
      const Pose pose = orbitPose(target, 3.0, orbitOrientation(ar, er));
      const Vec3 expected = target + 3.0 * Vec3(std::sin(ar) * std::cos(er), std::sin(er), std::cos(ar) * std::cos(er));
      expectNear(pose.position, expected);
      // It faces the target, and its up vector leans toward world +Y (never flips at the poles).
      expectNear(pose.forward(), glm::normalize(target - pose.position));
      EXPECT_GT(pose.up().y, 0.0) << "azimuth " << a << " elevation " << e;
      EXPECT_NEAR(pose.right().y, 0.0, kTol);  // a turntable camera keeps the horizon level
    }
}

TEST(CameraGeometry, ZUpAzimuthZeroIsBlendersFrontView) {
  const Pose pose = orbitPose({0, 0, 0}, 5.0, orbitOrientation(0.0, 0.0, {0, 0, 1}));
  expectNear(pose.position, {0, -5, 0});
  expectNear(pose.forward(), {0, 1, 0});
  expectNear(pose.up(), {0, 0, 1});
  expectNear(pose.right(), {1, 0, 0});
}

TEST(CameraGeometry, UpFrameTakesYOntoUp) {
  for (const Vec3 up : {Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(0, -1, 0), glm::normalize(Vec3(1, 2, -3))}) {
    expectNear(upFrame(up) * Vec3(0, 1, 0), up);
    EXPECT_NEAR(glm::length(upFrame(up)), 1.0, kTol);
  }
}

TEST(CameraGeometry, ImageSidesFromAFrontCamera) {
  // docs/design.md: from +Z looking at the origin with +Y up, world +X lands in the right half of
  // the image and +Y in the top half; Vulkan's NDC has y growing downward.
  const Pose pose = orbitPose({0, 0, 0}, 5.0, orbitOrientation(0.0, 0.0));
  const Vec3 x = project(pose, {1, 0, 0});
  const Vec3 y = project(pose, {0, 1, 0});
  EXPECT_GT(x.x, 0.0);
  EXPECT_NEAR(x.y, 0.0, kTol);
  EXPECT_LT(y.y, 0.0);
  EXPECT_NEAR(y.x, 0.0, kTol);
  // Azimuth 90 puts the camera on +X: world -Z is then on the right, +Z on the left.
  const Pose side = orbitPose({0, 0, 0}, 5.0, orbitOrientation(math::radians(90.0), 0.0));
  EXPECT_GT(project(side, {0, 0, -1}).x, 0.0);
  EXPECT_LT(project(side, {0, 0, 1}).x, 0.0);
}

TEST(CameraGeometry, PerspectiveMapsNearAndFarToVulkanDepth) {
  const double fov = math::radians(60.0), near = 0.5, far = 20.0;
  const math::Mat4 p = perspective(fov, 2.0, near, far);
  const auto ndc = [&](const Vec3& v) {
    const Vec4 c = p * Vec4(v, 1.0);
    return Vec3(c) / c.w;
  };
  EXPECT_NEAR(ndc({0, 0, -near}).z, 0.0, kTol);
  EXPECT_NEAR(ndc({0, 0, -far}).z, 1.0, kTol);
  // The top edge of the vertical field of view is at y = -1, the right edge at x = +1.
  const double h = std::tan(fov / 2.0);
  EXPECT_NEAR(ndc({0, h * 3.0, -3.0}).y, -1.0, kTol);
  EXPECT_NEAR(ndc({2.0 * h * 3.0, 0, -3.0}).x, 1.0, kTol);
}

TEST(CameraGeometry, FitDistanceKeepsTheSphereInsideBothFields) {
  for (double aspect : {0.5, 1.0, 2.0}) {
    const double fov = math::radians(45.0), r = 2.0;
    const double d = fitDistance(r, fov, aspect, 1.0);
    // The sphere's tangent cone from distance d has half-angle asin(r/d): equal to the narrower
    // half field of view.
    const double halfX = std::atan(std::tan(fov / 2) * aspect);
    EXPECT_NEAR(std::asin(r / d), std::min(fov / 2, halfX), 1e-12) << aspect;
  }
}

TEST(CameraGeometry, DepthRangeHoldsTheSphere) {
  const Pose pose = orbitPose({1, 2, 3}, 10.0, orbitOrientation(0.3, 0.2));
  const DepthRange r = depthRange(pose, {1, 2, 3}, 2.0);
  EXPECT_LE(r.near, 8.0);
  EXPECT_GE(r.far, 12.0);
  EXPECT_GT(r.near, 0.0);
  // Eye inside the sphere: near stays positive.
  const DepthRange inside = depthRange(pose, pose.position, 5.0);
  EXPECT_GT(inside.near, 0.0);
  EXPECT_GE(inside.far, 5.0);
}

}  // namespace camera_test
}  // namespace orbit::camera
