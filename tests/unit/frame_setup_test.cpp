// From scene data to a frame, without a GPU: spin composes after the orientation, posing is
// scale-rotate-translate, the scene's extent holds every posed vertex, and "auto" framing puts
// the camera where docs/design.md's geometry and the fit rule say.
#include <cmath>

#include <gtest/gtest.h>

#include "render/frame_setup.hpp"
#include "render/scene_loading.hpp"
#include "scene/builtin_meshes.hpp"

namespace orbit::render {
namespace frame_setup_test {

using math::Vec3;

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

scene::MeshInstance spinningInstance() {
  scene::MeshInstance i;
  i.source = "builtin:sphere";
  const double h = std::sqrt(0.5);
  i.orientation = math::Quat(h, h, 0.0, 0.0);   // 90 degrees about +X
  i.spin = scene::Spin{{0.0, 1.0, 0.0}, 90.0};  // 90 degrees per second about +Y
  i.scale = 2.0;
  i.position = {1.0, 2.0, 3.0};
  return i;
}

TEST(FrameSetup, SpinTurnsAfterTheOrientation) {
  const scene::MeshInstance i = spinningInstance();
  // t = 0: only the orientation. Rx(90) takes +Y to +Z.
  const math::RigidTransform t0 = instanceTransform(i, 0.0);
  expectNear(t0.rotation * Vec3(0, 1, 0), {0, 0, 1}, 1e-12);
  // t = 1: Ry(90) · Rx(90) takes +Y to +Z, then +Z to +X. (Orientation after the spin would
  // leave +Y at +Z: Ry(90) fixes +Y.)
  const math::RigidTransform t1 = instanceTransform(i, 1.0);
  expectNear(t1.rotation * Vec3(0, 1, 0), {1, 0, 0}, 1e-12);
  // t = 4: a whole turn of the spin.
  expectNear(instanceTransform(i, 4.0).rotation * Vec3(0, 1, 0), {0, 0, 1}, 1e-12);
  EXPECT_EQ(t1.scale, 2.0);
  expectNear(t1.translation, {1, 2, 3}, 0.0);
}

TEST(FrameSetup, ExtentHoldsEveryPosedVertex) {
  scene::Scene s;
  s.meshes = {spinningInstance()};
  LoadedMeshes loaded;
  loaded.meshes.emplace("builtin:sphere", scene::makeSphere());
  const std::vector<gpu::GeometryObject> objects = geometryObjects(s, loaded);
  const SceneExtent e = sceneExtent(objects, ScenePosing(s, loaded).transforms(0.7));
  // A unit sphere scaled by 2 around (1, 2, 3), whatever its rotation: vertices lie on it.
  expectNear(e.center, {1, 2, 3}, 1e-3);
  EXPECT_NEAR(e.radius, 2.0, 1e-3);
  expectNear(Vec3(e.box.min), {-1, 0, 1}, 1e-3);
  expectNear(Vec3(e.box.max), {3, 4, 5}, 1e-3);
}

TEST(FrameSetup, AutoCameraLooksAtTheCentreFromTheFitDistance) {
  SceneExtent e;
  e.center = {1, 2, 3};
  e.radius = 2.0;
  scene::CameraSettings c;
  c.azimuthDeg = 90.0;
  c.elevationDeg = 0.0;
  c.fovDeg = 40.0;
  const CameraView v = resolveCamera(c, e, 2.0);  // wide image: the vertical field is narrower
  const double d = 1.1 * 2.0 / std::sin(math::radians(20.0));
  expectNear(v.pose.position, Vec3(1, 2, 3) + Vec3(d, 0, 0), 1e-9);  // azimuth 90: on +X
  expectNear(v.pose.forward(), {-1, 0, 0}, 1e-12);
  EXPECT_LE(v.depth.near, d - 2.0);
  EXPECT_GE(v.depth.far, d + 2.0);
  // An explicit target off the centre grows the fitted sphere to hold the scene from there.
  c.target = Vec3(1, 2, 4);
  const CameraView off = resolveCamera(c, e, 2.0);
  EXPECT_NEAR(glm::length(off.pose.position - Vec3(1, 2, 4)), 1.1 * 3.0 / std::sin(math::radians(20.0)), 1e-9);
}

}  // namespace frame_setup_test
}  // namespace orbit::render
