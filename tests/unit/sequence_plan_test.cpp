// What the sequence commands plan before any GPU work: a turntable is the scene's camera turned
// 360°/N per frame about the up axis through the target; a fly-through samples the scene's keys
// at t0 + k/fps; --frames-range slices, frame names, pose-format names and the progress line.
#include <cmath>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "math/quaternion.hpp"
#include "render/frame_files.hpp"
#include "render/output_folder.hpp"
#include "render/pose_files.hpp"
#include "render/sequence_plan.hpp"
#include "scene/default_scene.hpp"

namespace orbit::render {
namespace sequence_plan_test {

using math::Vec3;

SceneExtent unitExtent(const Vec3& center) {
  SceneExtent e;
  e.center = center;
  e.radius = 1.0;
  e.box.add(glm::vec3(center - 1.0));
  e.box.add(glm::vec3(center + 1.0));
  return e;
}

TEST(TurntablePlan, TurnsAboutTheUpAxisThroughTheTargetByEqualSteps) {
  for (const Vec3 up : {Vec3(0, 1, 0), Vec3(0, 0, 1)}) {
    scene::Scene s = scene::defaultScene();
    s.camera.up = up;
    s.camera.elevationDeg = 25.0;
    const Vec3 target(0.5, -1.0, 2.0);
    const SequencePlan plan = turntablePlan(s, unitExtent(target), 8);
    ASSERT_EQ(plan.frames.size(), 8u);
    const double aspect = double(s.render.width) / s.render.height;
    const CameraView first = resolveCamera(s.camera, unitExtent(target), aspect);
    EXPECT_NEAR(glm::length(plan.frames[0].pose.position - first.pose.position), 0.0, 1e-12);
    for (std::size_t k = 0; k < 8; ++k) {
      const camera::Pose& p = plan.frames[k].pose;
      EXPECT_EQ(plan.frames[k].time, 0.0);
      // Same distance, same height along up, always facing the target, never rolled.
      const Vec3 offset = p.position - target;
      EXPECT_NEAR(glm::length(offset), glm::length(first.pose.position - target), 1e-9);
      EXPECT_NEAR(glm::dot(offset, up), glm::dot(first.pose.position - target, up), 1e-9);
      EXPECT_NEAR(glm::length(glm::normalize(-offset) - p.forward()), 0.0, 1e-12);
      EXPECT_NEAR(glm::dot(p.right(), up), 0.0, 1e-12);
      // 45° between neighbours, the last one 45° short of the first.
      const camera::Pose& next = plan.frames[(k + 1) % 8].pose;
      EXPECT_NEAR(math::angleBetween(p.orientation, next.orientation), std::numbers::pi / 4, 1e-12);
    }
  }
}

TEST(TurntablePlan, PositiveStepsMoveTheCameraCounterClockwiseSeenFromAbove) {
  scene::Scene s = scene::defaultScene();
  s.camera.azimuthDeg = 0.0;
  s.camera.elevationDeg = 0.0;
  const SequencePlan plan = turntablePlan(s, unitExtent(Vec3(0.0)), 4);
  // Azimuth 0 is on +Z; a quarter turn about +Y takes +Z to +X (docs/design.md: positive azimuth
  // moves toward +X).
  EXPECT_GT(plan.frames[0].pose.position.z, 0.0);
  EXPECT_GT(plan.frames[1].pose.position.x, 0.0);
  EXPECT_NEAR(plan.frames[1].pose.position.z, 0.0, 1e-9);
  EXPECT_THROW(turntablePlan(s, unitExtent(Vec3(0.0)), 0), InputError);
}

TEST(FlythroughPlan, SamplesTheKeysAtTheFrameRateFromFirstToLast) {
  const scene::Scene s = scene::defaultScene();  // keys at t = 0, 2, 4, 6, each looking at the origin
  ASSERT_TRUE(s.flythrough.has_value());
  const SequencePlan plan = flythroughPlan(s, 2.0, std::nullopt);
  ASSERT_EQ(plan.frames.size(), 13u);  // t = 0, 0.5, ..., 6
  for (std::size_t k = 0; k < plan.frames.size(); ++k) EXPECT_DOUBLE_EQ(plan.frames[k].time, 0.5 * double(k));
  EXPECT_NEAR(plan.fovY, s.camera.fovDeg * std::numbers::pi / 180.0, 1e-15);
  // Frames at key times are the keys: at the key's position, looking at the origin.
  for (const std::size_t k : {0u, 4u, 8u, 12u}) {
    const scene::FlythroughKey& key = s.flythrough->keys[k / 4];
    const camera::Pose& p = plan.frames[k].pose;
    EXPECT_EQ(p.position, key.position);
    EXPECT_NEAR(glm::length(p.forward() - glm::normalize(-key.position)), 0.0, 1e-12);
  }
}

TEST(FlythroughPlan, InterpOptionReplacesTheScenesBetweenKeysOnly) {
  const scene::Scene s = scene::defaultScene();
  const SequencePlan slerp = flythroughPlan(s, 4.0, camera::OrientationMethod::parse("slerp"));
  const SequencePlan squad = flythroughPlan(s, 4.0, camera::OrientationMethod::parse("squad"));
  const SequencePlan euler = flythroughPlan(s, 4.0, camera::OrientationMethod::parse("euler:zyx"));
  ASSERT_EQ(slerp.frames.size(), squad.frames.size());
  double apart = 0.0;
  for (std::size_t k = 0; k < slerp.frames.size(); ++k) {
    const double a = math::angleBetween(slerp.frames[k].pose.orientation, squad.frames[k].pose.orientation);
    const double b = math::angleBetween(slerp.frames[k].pose.orientation, euler.frames[k].pose.orientation);
    if (k % 8 == 0) {  // key frames
      EXPECT_LT(a, 1e-12);
      EXPECT_LT(b, 1e-12);
    }
    apart = std::max(apart, a);
  }
  EXPECT_GT(apart, 1e-3) << "squad and slerp should differ between the keys";
  EXPECT_THROW(flythroughPlan(s, 4.0, camera::OrientationMethod::parse("lerp")), InputError);
}

TEST(FlythroughPlan, BadInput) {
  scene::Scene s = scene::defaultScene();
  EXPECT_THROW(flythroughPlan(s, 0.0, std::nullopt), InputError);
  EXPECT_THROW(flythroughPlan(s, -1.0, std::nullopt), InputError);
  EXPECT_THROW(flythroughPlan(s, 1e300, std::nullopt), InputError);  // no frame count overflows
  EXPECT_THROW(flythroughPlan(s, 1e6, std::nullopt), InputError);    // 6 s at 1e6 frames/s
  EXPECT_EQ(flythroughPlan(s, 1e5, std::nullopt).frames.size(), 600001u);
  s.flythrough->keys[1].orientation = scene::LookAtPoint{s.flythrough->keys[1].position};
  EXPECT_THROW(flythroughPlan(s, 1.0, std::nullopt), InputError);
  s.flythrough.reset();
  EXPECT_THROW(flythroughPlan(s, 1.0, std::nullopt), InputError);
}

TEST(FrameNames, FourDigitsAndMoreWhenNeeded) {
  EXPECT_EQ(frameFileName(0), "frame_0000.png");
  EXPECT_EQ(frameFileName(42), "frame_0042.png");
  EXPECT_EQ(frameFileName(12345), "frame_12345.png");
}

TEST(OutputFolder, AFileBelongsToItsFrameByNameWhateverItsKind) {
  EXPECT_EQ(frameOfFile("frame_0007.png"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_0007.depth.exr"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_0007.depth.png"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_0007.normal.exr"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_0007.normal.png"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_0007.mask.png"), std::optional<std::size_t>(7));
  EXPECT_EQ(frameOfFile("frame_12345.png"), std::optional<std::size_t>(12345));
  // Not a frame's file: another suffix, a name frameFileName() never gives, no digits, too many.
  for (const char* other : {"frame_0007.txt", "frame_0007.png.tmp", "frame_7.png", "frame_.png", "frames.json",
                            "frame_0000000001.png", "objects.json", "frame_0007.objects.json"})
    EXPECT_EQ(frameOfFile(other), std::nullopt) << other;
}

TEST(FrameFiles, OneTableNamesEveryFileBesideTheColourFrame) {
  EXPECT_EQ(framePath("out/frame_0003.png", FrameFile::DepthPng), "out/frame_0003.depth.png");
  EXPECT_EQ(siblingPath("out/frame_0003.png", ".objects.json"), "out/frame_0003.objects.json");
  // The longest suffix that fits decides a file's kind: a mask PNG is 16-bit grey, not colour.
  EXPECT_EQ(frameFileOf("frame_0003.mask.png")->encoding, FrameEncoding::Gray16Png);
  EXPECT_EQ(frameFileOf("frame_0003.depth.png")->encoding, FrameEncoding::Gray16Png);
  EXPECT_EQ(frameFileOf("frame_0003.normal.png")->encoding, FrameEncoding::Rgba8Png);
  EXPECT_EQ(frameFileOf("frame_0003.png")->encoding, FrameEncoding::Rgba8Png);
  EXPECT_EQ(frameFileOf("frame_0003.depth.exr")->encoding, FrameEncoding::FloatExr);
  EXPECT_EQ(frameFileOf("frame_0003.txt"), std::nullopt);
}

}  // namespace sequence_plan_test
}  // namespace orbit::render
