// The orbit controller against orbit_controller.hpp and docs/design.md ("Conventions", "Camera
// geometry"): free (arcball) drags as C' = C0·q*, turntable yaw/pitch with its pitch limit and
// no roll, zoom, pan, frame-all, and bookmarks with their pure interpolation. Expected values
// are worked out from those statements, not read back from the code under test.
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "camera/arcball.hpp"
#include "camera/camera_geometry.hpp"
#include "camera/orbit_controller.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace orbit::camera {
namespace orbit_controller_test {

using math::Quat;
using math::Vec3;
using math::Vec4;
using orbit::testing::rotationDiff;

constexpr double kTol = 1e-12;
const Viewport kViewport{800.0, 600.0};  // shorter side 600: π per 600 px in turntable mode

void expectNear(const Vec3& a, const Vec3& b, double tol = kTol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

/// The rotation by `angle` about the unit `axis`, written out: <cos θ/2, a sin θ/2>.
Quat about(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2.0);
  return Quat(std::cos(angle / 2.0), axis.x * s, axis.y * s, axis.z * s);
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Quat& q) { return math::isFinite(q); }

/// The angle between two angles, wrapped into [0, π].
double angleApart(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * math::kPi)); }

OrbitController turntable(const Bookmark& start, const OrbitSettings& settings = {}) {
  OrbitController c(kViewport, start, settings);
  c.setMode(OrbitMode::Turntable);
  return c;
}

// ---- Free mode ---------------------------------------------------------------------------

TEST(OrbitFree, DragRightOrbitsTheCameraToTheModelsLeft) {
  const Vec3 target{1.0, 2.0, 3.0};
  OrbitController c(kViewport, Bookmark{target, 4.0, Quat(1.0, 0.0, 0.0, 0.0)});
  c.grabBegin(400.0, 300.0);
  c.grabUpdate(550.0, 300.0);
  // Centre to half a radius right: the model turns 60° about view +Y (its front swings right),
  // so the camera turns -60° about +Y round the target: from +Z toward -X.
  const double a = -math::kPi / 3.0;
  EXPECT_LT(rotationDiff(c.bookmark().orientation, about({0.0, 1.0, 0.0}, a)), kTol);
  expectNear(c.pose().position, target + 4.0 * Vec3(std::sin(a), 0.0, std::cos(a)));
  EXPECT_LT(c.pose().position.x, target.x);
  // The target stays, the distance stays, and the camera still faces the target.
  EXPECT_EQ(c.bookmark().target, target);
  EXPECT_EQ(c.bookmark().distance, 4.0);
  expectNear(c.pose().forward(), glm::normalize(target - c.pose().position));
}

TEST(OrbitFree, CameraTurnsByTheConjugateOfTheDragOnTheRight) {
  // C' = C0 · q*, with q = (p0·p1, p0×p1) from docs/design.md's ball, for any start orientation.
  orbit::testing::RandomRotations rnd(23u);
  std::mt19937 rng(29u);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0);
  const auto ball = [](double px, double py) {
    const Vec3 p{(px - 400.0) / 300.0, (300.0 - py) / 300.0, 0.0};
    const double r2 = p.x * p.x + p.y * p.y;
    return r2 >= 1.0 ? p / std::sqrt(r2) : Vec3(p.x, p.y, std::sqrt(1.0 - r2));
  };
  for (int i = 0; i < 500; ++i) {
    const Bookmark start{
        {rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-5, 5)}, rnd.uniform(0.5, 20.0), rnd.quat()};
    OrbitController c(kViewport, start);
    const double x0 = x(rng), y0 = y(rng), x1 = x(rng), y1 = y(rng);
    c.grabBegin(x0, y0);
    c.grabUpdate(x1, y1);
    const Vec3 p0 = ball(x0, y0), p1 = ball(x1, y1);
    const Vec3 v = glm::cross(p0, p1);
    const Quat q(glm::dot(p0, p1), v.x, v.y, v.z);
    const Quat expected = start.orientation * glm::conjugate(q);  // glm's Hamilton product
    ASSERT_LT(rotationDiff(c.bookmark().orientation, expected), 1e-12);
    ASSERT_EQ(c.bookmark().target, start.target);
    ASSERT_NEAR(glm::length(c.pose().position - start.target), start.distance, 1e-12 * start.distance);
  }
}

TEST(OrbitFree, EachDragStartsFromTheOrientationAtItsPress) {
  OrbitController c(kViewport, Bookmark{{0.0, 0.0, 0.0}, 2.0, Quat(1.0, 0.0, 0.0, 0.0)});
  // Two drags of 60° about view +Y each: 120° in all, the second composed on the first.
  for (int i = 0; i < 2; ++i) {
    c.grabBegin(400.0, 300.0);
    c.grabUpdate(550.0, 300.0);
    c.grabEnd();
  }
  EXPECT_LT(rotationDiff(c.bookmark().orientation, about({0.0, 1.0, 0.0}, -2.0 * math::kPi / 3.0)), kTol);
  // Moving without a press does nothing.
  c.grabUpdate(100.0, 100.0);
  EXPECT_LT(rotationDiff(c.bookmark().orientation, about({0.0, 1.0, 0.0}, -2.0 * math::kPi / 3.0)), kTol);
}

TEST(OrbitFree, WorldConstraintTurnsTheCameraAboutAWorldAxis) {
  const Bookmark start{{0.0, 0.0, 0.0}, 5.0, orbitOrientation(0.4, 0.3)};
  OrbitController c(kViewport, start);
  c.setConstraint(ConstraintAxes::World);
  // From the centre: world Y seen from this camera is (nearly) perpendicular to the view axis
  // (|view z · Y| = sin 0.3 ≈ 0.30, against 0.37 for X and 0.88 for Z), so Y is the axis.
  c.grabBegin(400.0, 300.0);
  c.grabUpdate(520.0, 300.0);
  const Vec3 before = pose(start).position, after = c.pose().position;
  EXPECT_GT(glm::length(after - before), 0.5);  // it did turn
  EXPECT_NEAR(after.y, before.y, kTol);         // about world Y: the height stays
  EXPECT_NEAR(std::hypot(after.x, after.z), std::hypot(before.x, before.z), kTol);
  // Any drag is a turn about one of the world axes: C'·C0⁻¹ has its vector part on an axis.
  std::mt19937 rng(31u);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0);
  for (int i = 0; i < 500; ++i) {
    c.grabBegin(x(rng), y(rng));
    const Quat c0 = c.bookmark().orientation;
    c.grabUpdate(x(rng), y(rng));
    const Quat rel = math::multiply(c.bookmark().orientation, math::conjugate(c0));
    const double ax = std::abs(rel.x), ay = std::abs(rel.y), az = std::abs(rel.z);
    // Two of the three components vanish.
    ASSERT_LT(std::min({ax + ay, ay + az, ax + az}), 1e-12) << rel.x << " " << rel.y << " " << rel.z;
    c.grabEnd();
  }
}

TEST(OrbitFree, CameraConstraintTurnsAboutTheCamerasOwnAxes) {
  OrbitController c(kViewport, Bookmark{{1.0, 0.0, 0.0}, 3.0, orbitOrientation(-0.7, 0.5)});
  c.setConstraint(ConstraintAxes::Camera);
  std::mt19937 rng(37u);
  std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0);
  for (int i = 0; i < 500; ++i) {
    c.grabBegin(x(rng), y(rng));
    const Quat c0 = c.bookmark().orientation;
    c.grabUpdate(x(rng), y(rng));
    // In camera axes (C0⁻¹·C') the turn is about x, y or z.
    const Quat rel = math::multiply(math::conjugate(c0), c.bookmark().orientation);
    const double ax = std::abs(rel.x), ay = std::abs(rel.y), az = std::abs(rel.z);
    ASSERT_LT(std::min({ax + ay, ay + az, ax + az}), 1e-12);
    c.grabEnd();
  }
}

// ---- Turntable ---------------------------------------------------------------------------

TEST(Turntable, DragDirectionsAndScale) {
  OrbitController c = turntable(Bookmark{{0.0, 0.0, 0.0}, 5.0, orbitOrientation(0.0, 0.0)});
  // Right by 100 px = π/6: the model turns right, so yaw falls and the camera moves to -X.
  c.grabBegin(400.0, 300.0);
  c.grabUpdate(500.0, 300.0);
  EXPECT_NEAR(c.yaw(), -math::kPi / 6.0, kTol);
  expectNear(c.pose().position, 5.0 * Vec3(std::sin(-math::kPi / 6.0), 0.0, std::cos(-math::kPi / 6.0)));
  // Down by 100 px = π/6: the model's top tips toward the viewer: the camera rises.
  c.grabUpdate(400.0, 400.0);
  EXPECT_NEAR(c.yaw(), 0.0, kTol);
  EXPECT_NEAR(c.pitch(), math::kPi / 6.0, kTol);
  expectNear(c.pose().position, 5.0 * Vec3(0.0, std::sin(math::kPi / 6.0), std::cos(math::kPi / 6.0)));
  // A whole shorter side to the right is half a turn: the camera ends up behind.
  c.grabUpdate(400.0 + 600.0, 300.0);
  expectNear(c.pose().position, {0.0, 0.0, -5.0});
}

TEST(Turntable, PitchIsClampedUnderHugeVerticalDrags) {
  for (double maxPitch : {OrbitSettings{}.maxPitch, 1.0}) {
    OrbitSettings settings;
    settings.maxPitch = maxPitch;
    OrbitController c = turntable(Bookmark{{0.0, 1.0, 0.0}, 2.0, orbitOrientation(0.2, 0.1)}, settings);
    c.grabBegin(400.0, 300.0);
    for (double dy : {1e6, 1e12, -1e6, -1e12, 3e3}) {
      c.grabUpdate(400.0, 300.0 + dy);
      const double limit = dy > 0 ? maxPitch : -maxPitch;
      EXPECT_DOUBLE_EQ(c.pitch(), limit) << dy;
      // The camera's elevation over the target is the limit, not more.
      const Vec3 back = (c.pose().position - Vec3(0.0, 1.0, 0.0)) / 2.0;
      EXPECT_NEAR(back.y, std::sin(limit), kTol) << dy;
    }
  }
  // The default limit is 89°, short of the pole.
  EXPECT_NEAR(OrbitSettings{}.maxPitch, math::radians(89.0), 1e-15);
}

/// A turntable camera has no roll: its right vector is horizontal (perpendicular to up).
void expectNoRoll(const OrbitController& c, const Vec3& up) {
  const Pose p = c.pose();
  ASSERT_TRUE(finite(p.position) && finite(p.orientation) && std::isfinite(c.yaw()) && std::isfinite(c.pitch()));
  ASSERT_LT(std::abs(glm::dot(p.right(), up)), 1e-12);
  ASSERT_GT(glm::dot(p.up(), up), 0.0);  // never upside down
  ASSERT_LE(std::abs(c.pitch()), OrbitSettings{}.maxPitch);
}

TEST(Turntable, NeverRollsOrFlipsEvenAtThePoles) {
  for (const Vec3 up : {Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 1.0), glm::normalize(Vec3(1.0, -2.0, 0.5))}) {
    OrbitSettings settings;
    settings.up = up;
    OrbitController c = turntable(Bookmark{{0.0, 0.0, 0.0}, 3.0, orbitOrientation(0.3, 0.2, up)}, settings);
    std::mt19937 rng(41u);
    std::uniform_real_distribution<double> x(0.0, 800.0), y(0.0, 600.0), huge(-1e5, 1e5);
    for (int i = 0; i < 3000; ++i) {
      const double x0 = x(rng), y0 = y(rng);
      c.grabBegin(x0, y0);
      // Ordinary drags, and every third one far past a pole, then along it.
      c.grabUpdate(x(rng), i % 3 == 0 ? y0 + huge(rng) : y(rng));
      expectNoRoll(c, up);
      c.grabUpdate(x(rng), y0 + (i % 2 == 0 ? 1e5 : -1e5));
      expectNoRoll(c, up);
      c.grabEnd();
    }
    // Jumping to views straight down or up, or to rolled ones, drops the roll too.
    orbit::testing::RandomRotations rnd(43u);
    for (double pitch : {math::kPi / 2.0, -math::kPi / 2.0, math::kPi / 2.0 - 1e-9, -math::kPi / 2.0 + 1e-12}) {
      c.jumpTo(Bookmark{{0.0, 0.0, 0.0}, 3.0, orbitOrientation(0.8, pitch, up)});
      expectNoRoll(c, up);
      c.grabBegin(400.0, 300.0);
      c.grabUpdate(470.0, 250.0);
      expectNoRoll(c, up);
      c.grabEnd();
    }
    for (int i = 0; i < 200; ++i) {
      c.jumpTo(Bookmark{{0.0, 0.0, 0.0}, 3.0, rnd.quat()});
      expectNoRoll(c, up);
    }
  }
}

TEST(Turntable, SwitchingToTurntableKeepsTheViewDirectionAndDropsRoll) {
  const Quat rolled = orbitOrientation(0.5, 0.4) * about({0.0, 0.0, 1.0}, 0.6);  // roll about the view axis
  OrbitController c(kViewport, Bookmark{{0.0, 0.0, 0.0}, 2.0, rolled});
  const Vec3 forward = c.pose().forward();
  ASSERT_GT(std::abs(glm::dot(c.pose().right(), Vec3(0.0, 1.0, 0.0))), 0.1);  // rolled to begin with
  c.setMode(OrbitMode::Turntable);
  expectNear(c.pose().forward(), forward);
  expectNoRoll(c, {0.0, 1.0, 0.0});
  EXPECT_NEAR(c.yaw(), 0.5, kTol);
  EXPECT_NEAR(c.pitch(), 0.4, kTol);
}

TEST(Turntable, AFullTurnReturnsToTheStart) {
  for (const Vec3 up : {Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 1.0)}) {
    for (double yaw : {0.0, 0.3, -2.0, 3.0})
      for (double pitch : {0.0, 0.5, -1.2}) {
        EXPECT_LT(rotationDiff(orbitOrientation(yaw + 2.0 * math::kPi, pitch, up), orbitOrientation(yaw, pitch, up)),
                  kTol);
      }
    // By dragging: 2 · 600 px (the shorter side) is 2π.
    OrbitSettings settings;
    settings.up = up;
    const Bookmark start{{0.2, 0.3, 0.4}, 3.0, orbitOrientation(0.3, 0.2, up)};
    OrbitController c = turntable(start, settings);
    const Bookmark before = c.bookmark();
    c.grabBegin(100.0, 300.0);
    c.grabUpdate(700.0, 300.0);  // half way round: on the other side of the target
    expectNear(c.pose().position - start.target,
               -(pose(before).position - start.target) + 2.0 * glm::dot(pose(before).position - start.target, up) * up);
    c.grabUpdate(100.0 + 2.0 * 600.0, 300.0);
    EXPECT_LT(rotationDiff(c.bookmark().orientation, before.orientation), kTol);
    expectNear(c.pose().position, pose(before).position);
  }
}

TEST(Turntable, AnglesRoundTripOrbitOrientation) {
  std::vector<double> pitches{-math::kPi / 2.0,         -1.5,           -1.0, -0.3, 0.0, 0.2, 0.9, 1.5,
                              OrbitSettings{}.maxPitch, math::kPi / 2.0};
  for (const Vec3 up : {Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, 1.0), glm::normalize(Vec3(-1.0, 0.5, 2.0))})
    for (double yaw = -3.1; yaw < 3.14; yaw += 0.1)
      for (double pitch : pitches) {
        const Quat c = orbitOrientation(yaw, pitch, up);
        const TurntableAngles a = turntableAngles(c, up);
        // Away from the poles both angles come back; at a pole yaw comes from the up vector,
        // and the orientation comes back either way.
        ASSERT_NEAR(a.pitch, pitch, 1e-12) << "yaw " << yaw << " pitch " << pitch;
        ASSERT_LT(angleApart(a.yaw, yaw), 1e-12) << "yaw " << yaw << " pitch " << pitch;
        ASSERT_LT(rotationDiff(orbitOrientation(a.yaw, a.pitch, up), c), 1e-12) << "yaw " << yaw << " pitch " << pitch;
      }
}

TEST(Turntable, AnglesIgnoreRoll) {
  for (double roll : {0.3, -1.0, 2.5}) {
    const Quat c = orbitOrientation(1.1, -0.4) * about({0.0, 0.0, 1.0}, roll);
    const TurntableAngles a = turntableAngles(c, {0.0, 1.0, 0.0});
    EXPECT_NEAR(a.yaw, 1.1, kTol);
    EXPECT_NEAR(a.pitch, -0.4, kTol);
  }
}

// ---- Zoom, pan, frame-all ----------------------------------------------------------------

TEST(OrbitZoom, EachNotchScalesTheDistance) {
  OrbitController c(kViewport, Bookmark{{0.0, 0.0, 0.0}, 10.0, orbitOrientation(0.3, 0.2)});
  c.scroll(1.0);
  EXPECT_NEAR(c.bookmark().distance, 10.0 * std::exp(-0.1), 1e-14);
  c.scroll(-1.0);
  EXPECT_NEAR(c.bookmark().distance, 10.0, 1e-14);
  c.scroll(-3.0);
  EXPECT_NEAR(c.bookmark().distance, 10.0 * std::exp(0.3), 1e-13);
  // The rate is a setting.
  OrbitSettings fast;
  fast.zoomRate = 0.5;
  OrbitController f(kViewport, Bookmark{{0.0, 0.0, 0.0}, 10.0, Quat(1.0, 0.0, 0.0, 0.0)}, fast);
  f.scroll(2.0);
  EXPECT_NEAR(f.bookmark().distance, 10.0 * std::exp(-1.0), 1e-14);
}

TEST(OrbitZoom, NeverReachesOrPassesTheTarget) {
  const Vec3 target{1.0, -2.0, 0.5};
  OrbitController c(kViewport, Bookmark{target, 10.0, orbitOrientation(0.3, 0.2)});
  const Vec3 forward = c.pose().forward();
  for (double amount : {1e6, 1e300, -1e6, -1e300, 50.0, 1e3}) {
    c.scroll(amount);
    const double d = c.bookmark().distance;
    ASSERT_GT(d, 0.0) << amount;
    ASSERT_TRUE(std::isfinite(d)) << amount;
    ASSERT_TRUE(finite(c.pose().position));
    expectNear(c.pose().forward(), forward);  // zoom does not turn the camera
  }
  for (int i = 0; i < 1000; ++i) {
    c.scroll(30.0);
    ASSERT_GT(c.bookmark().distance, 0.0);
  }
  // A runaway zoom stops at the settings' limits, so a few notches bring the view back.
  c.scroll(1e6);
  EXPECT_EQ(c.bookmark().distance, OrbitSettings{}.minDistance);
  c.scroll(-200.0);
  EXPECT_NEAR(c.bookmark().distance, OrbitSettings{}.minDistance * std::exp(20.0), 1e-12);
  c.scroll(-1e300);
  EXPECT_EQ(c.bookmark().distance, OrbitSettings{}.maxDistance);
  c.scroll(std::nan(""));
  EXPECT_GT(c.bookmark().distance, 0.0);
  EXPECT_TRUE(std::isfinite(c.bookmark().distance));
  EXPECT_EQ(c.bookmark().target, target);
}

/// Pixel (x right, y down, origin top-left) of a world point, through camera_geometry's view and
/// Vulkan projection: NDC y is already down.
Vec3 toPixel(const Pose& pose, const Vec3& world, double fovY) {
  const Vec4 clip =
      perspective(fovY, kViewport.width / kViewport.height, 0.01, 1000.0) * viewMatrix(pose) * Vec4(world, 1.0);
  const Vec3 ndc = Vec3(clip) / clip.w;
  return {(ndc.x + 1.0) / 2.0 * kViewport.width, (ndc.y + 1.0) / 2.0 * kViewport.height, ndc.z};
}

TEST(OrbitPan, TheSceneFollowsTheCursor) {
  for (double fov : {OrbitSettings{}.fovY, math::radians(20.0), math::radians(90.0)}) {
    OrbitSettings settings;
    settings.fovY = fov;
    const Vec3 target{0.5, 1.0, -2.0};
    OrbitController c(kViewport, Bookmark{target, 7.0, orbitOrientation(-0.6, 0.35)}, settings);
    const Quat before = c.bookmark().orientation;
    const Vec3 centre = toPixel(c.pose(), target, fov);
    ASSERT_NEAR(centre.x, 400.0, 1e-9);
    ASSERT_NEAR(centre.y, 300.0, 1e-9);
    for (const auto& [dx, dy] : std::vector<std::pair<double, double>>{{30.0, 0.0}, {0.0, 45.0}, {-120.0, 80.0}}) {
      const Vec3 moved = c.bookmark().target;
      const Vec3 old = toPixel(c.pose(), moved, fov);
      c.pan(dx, dy);
      const Vec3 now = toPixel(c.pose(), moved, fov);
      EXPECT_NEAR(now.x, old.x + dx, 1e-9) << dx << ", " << dy;
      EXPECT_NEAR(now.y, old.y + dy, 1e-9) << dx << ", " << dy;
    }
    // Pan moves, it does not turn or zoom.
    EXPECT_EQ(c.bookmark().orientation, before);
    EXPECT_EQ(c.bookmark().distance, 7.0);
  }
}

TEST(OrbitFrameAll, LooksAtTheCentreFromTheFittingDistance) {
  for (const Viewport vp : {Viewport{800.0, 600.0}, Viewport{600.0, 800.0}}) {
    const Quat orientation = orbitOrientation(0.3, 0.2);
    OrbitController c(vp, Bookmark{{9.0, 9.0, 9.0}, 1.0, orientation});
    c.frameAll({1.0, 2.0, 3.0}, 2.5);
    EXPECT_EQ(c.bookmark().target, Vec3(1.0, 2.0, 3.0));
    // The sphere's tangent cone fills the narrower half field of view, with the default 10%
    // margin: sin(half angle) = 1.1 r / d.
    const double halfY = OrbitSettings{}.fovY / 2.0;
    const double halfX = std::atan(std::tan(halfY) * vp.width / vp.height);
    EXPECT_NEAR(c.bookmark().distance, 1.1 * 2.5 / std::sin(std::min(halfX, halfY)), 1e-12);
    EXPECT_NEAR(c.bookmark().distance, fitDistance(2.5, OrbitSettings{}.fovY, vp.width / vp.height), 1e-12);
    EXPECT_EQ(c.bookmark().orientation, orientation);
  }
}

// ---- Bookmarks ---------------------------------------------------------------------------

TEST(Bookmark, PoseSitsOnTheOrbit) {
  const Bookmark b{{1.0, 2.0, 3.0}, 4.0, about({0.0, 1.0, 0.0}, math::kPi / 2.0)};
  const Pose p = pose(b);
  // C·(0,0,4) for 90° about +Y is (4, 0, 0).
  expectNear(p.position, {5.0, 2.0, 3.0});
  expectNear(p.forward(), {-1.0, 0.0, 0.0});
}

const Bookmark kA{{0.0, 1.0, 2.0}, 2.0, orbitOrientation(0.2, 0.1)};
const Bookmark kB{{4.0, -3.0, 1.0}, 50.0, orbitOrientation(2.0, -0.7) * about({0.0, 0.0, 1.0}, 0.4)};

TEST(Bookmark, InterpolateStartsAtAAndEndsAtB) {
  const Bookmark a0 = interpolate(kA, kB, 0.0);
  expectNear(a0.target, kA.target, 0.0);
  EXPECT_NEAR(a0.distance, kA.distance, 1e-15 * kA.distance);  // exp(log(d)): an ulp or two
  EXPECT_LT(rotationDiff(a0.orientation, kA.orientation), 1e-15);
  const Bookmark b1 = interpolate(kA, kB, 1.0);
  expectNear(b1.target, kB.target, 1e-15 * glm::length(kB.target));
  EXPECT_NEAR(b1.distance, kB.distance, 1e-15 * kB.distance);
  EXPECT_LT(rotationDiff(b1.orientation, kB.orientation), 1e-15);
}

TEST(Bookmark, InterpolateMidpoint) {
  const Bookmark m = interpolate(kA, kB, 0.5);
  expectNear(m.target, (kA.target + kB.target) / 2.0);
  // Geometric mean: log-distance half way, so zooming runs at a constant rate.
  EXPECT_NEAR(m.distance, std::sqrt(kA.distance * kB.distance), 1e-12);
  // Slerp's midpoint is the normalized sum of the two ends on one hemisphere.
  const Quat b = math::dot(kA.orientation, kB.orientation) < 0.0 ? -kB.orientation : kB.orientation;
  const Quat mid = glm::normalize(kA.orientation + b);
  EXPECT_LT(rotationDiff(m.orientation, mid), 1e-12);
  // The short way even when b is stored on the other hemisphere.
  const Bookmark flipped{kB.target, kB.distance, -kB.orientation};
  EXPECT_LT(rotationDiff(interpolate(kA, flipped, 0.5).orientation, mid), 1e-12);
  // Constant zoom rate: distance at t is a·(b/a)^t.
  for (double t : {0.1, 0.25, 0.8})
    EXPECT_NEAR(interpolate(kA, kB, t).distance, kA.distance * std::pow(kB.distance / kA.distance, t), 1e-12);
}

TEST(Bookmark, InterpolateIsPure) {
  const Bookmark a = kA, b = kB;
  for (double t : {0.0, 0.3, 0.5, 0.99, 1.0}) {
    const Bookmark first = interpolate(a, b, t);
    const Bookmark second = interpolate(a, b, t);
    EXPECT_EQ(first.target, second.target);
    EXPECT_EQ(first.distance, second.distance);
    EXPECT_EQ(first.orientation, second.orientation);
  }
  // Its inputs are untouched.
  EXPECT_EQ(a.target, kA.target);
  EXPECT_EQ(a.distance, kA.distance);
  EXPECT_EQ(a.orientation, kA.orientation);
  EXPECT_EQ(b.orientation, kB.orientation);
}

TEST(Bookmark, JumpToEndsTheDragAndTakesTheView) {
  OrbitController c(kViewport, kA);
  c.grabBegin(400.0, 300.0);
  c.jumpTo(kB);
  EXPECT_FALSE(c.grabbing());
  EXPECT_EQ(c.bookmark().target, kB.target);
  EXPECT_EQ(c.bookmark().distance, kB.distance);
  EXPECT_LT(rotationDiff(c.bookmark().orientation, kB.orientation), 1e-15);
  c.grabUpdate(700.0, 300.0);  // no drag in progress: nothing moves
  EXPECT_LT(rotationDiff(c.bookmark().orientation, kB.orientation), 1e-15);
}

}  // namespace orbit_controller_test
}  // namespace orbit::camera
