// Orthonormal frames and look-at orientations (frame.hpp). Expectations are geometric: the
// frame's columns are its axes, a camera looks along its forward with its up in the plane of
// forward and up, and docs/design.md's orbit geometry C = Ry(a) Rx(-e) holds. Tolerances are a few
// units of double rounding (2.2e-16) unless a test says why it needs more.

#include <cmath>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/frame.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

using namespace orbit::math;
using namespace orbit::testing;

// ---- Frames --------------------------------------------------------------------------------

TEST(Frame, ColumnsAreTheAxes) {
  // A cyclic permutation of the basis is right-handed: x→y, y→z, z→x.
  const Mat3 cyclic = frameFromAxes(kY, kZ, kX);
  EXPECT_LT(maxAbsDiff(cyclic * kX, kY), 1e-16);
  EXPECT_LT(maxAbsDiff(cyclic * kY, kZ), 1e-16);
  EXPECT_LT(maxAbsDiff(cyclic * kZ, kX), 1e-16);

  RandomRotations rr(2010u);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 x = rr.unitVector();
    const Vec3 y = perpendicularTo(x, rr);
    const Vec3 z = glm::cross(x, y);
    const Mat3 f = frameFromAxes(x, y, z);
    const std::array<Vec3, 3> axes{x, y, z}, basis{kX, kY, kZ};
    for (int c = 0; c < 3; ++c) {
      ASSERT_LT(maxAbsDiff(f[c], axes[c]), 2e-15);  // GLM: f[c] is column c
      ASSERT_LT(maxAbsDiff(f * basis[c], axes[c]), 2e-15);
      ASSERT_LT(maxAbsDiff(rotate(toQuat(f), basis[c]), axes[c]), 2e-15);
    }
  }
}

TEST(Frame, RefusesNonOrthonormalAndLeftHandedAxes) {
  const double t = 0.1;
  const Vec3 tiltedY(std::sin(t), std::cos(t), 0);  // unit, but 0.1 rad off perpendicular to x
  EXPECT_THROW(frameFromAxes(1.1 * kX, kY, kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kX, 1.02 * kY, kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kX, tiltedY, kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kX, kX, kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kX, kY, Vec3(0.0)), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kX, kY, Vec3(0, 0, kNaN)), orbit::InputError);
  // Orthonormal but left-handed: x × y = -z.
  EXPECT_THROW(frameFromAxes(kX, kY, -kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(kY, kX, kZ), orbit::InputError);
  EXPECT_THROW(frameFromAxes(-kX, -kY, -kZ), orbit::InputError);
}

// ---- Look-at -------------------------------------------------------------------------------

TEST(LookAt, LooksAlongForwardWithUpInThePlaneOfForwardAndUp) {
  RandomRotations rr(2011u);
  int tested = 0;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 forward = rr.unitVector() * randomScale(rr);
    const Vec3 up = rr.unitVector() * randomScale(rr);
    const Vec3 f = glm::normalize(forward), u = glm::normalize(up);
    // Well away from parallel (at least 30°); nearly parallel ups are the next tests.
    if (glm::length(glm::cross(f, u)) < 0.5) continue;
    ++tested;
    const Quat c = lookRotation(forward, up);
    ASSERT_NEAR(norm(c), 1.0, 1e-15);
    ASSERT_LT(maxAbsDiff(rotate(c, Vec3(0, 0, -1)), f), 4e-15);
    const Vec3 cameraUp = rotate(c, kY);
    ASSERT_NEAR(glm::dot(cameraUp, f), 0.0, 4e-15);
    ASSERT_NEAR(glm::dot(cameraUp, glm::cross(f, u)), 0.0, 4e-15) << "not in the plane of f, up";
    ASSERT_GT(glm::dot(cameraUp, u), 0.0);
  }
  EXPECT_GT(tested, 5000);
}

// An up close to, but not within 1e-12 rad of, forward still defines a plane; the up direction
// is then ill-conditioned (rounding in u - (u·f) f is relative to its length, the sine), but
// the view direction is not: C·(0,0,-1) = forward/|forward| is the function's contract.
TEST(LookAt, LooksAlongForwardExactlyWhenUpIsNearlyParallel) {
  RandomRotations rr(2016u);
  for (const double sine : {1e-11, 1e-8, 1e-5, 1e-2}) {
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
      const Vec3 f = rr.unitVector();
      const Vec3 up = f + sine * perpendicularTo(f, rr);
      const Quat c = lookRotation(f, up);
      ASSERT_TRUE(isFinite(c));
      ASSERT_NEAR(norm(c), 1.0, 1e-15);
      ASSERT_GT(glm::dot(rotate(c, kY), up - glm::dot(up, f) * f), 0.0) << "up turned over";
      worst = std::max(worst, maxAbsDiff(rotate(c, Vec3(0, 0, -1)), f));
    }
    EXPECT_LT(worst, 4e-15) << "up " << sine << " rad from forward: the camera looks " << worst << " off its forward";
  }
}

TEST(LookAt, FromPlusZTowardsTheOriginIsTheIdentity) {
  EXPECT_LT(rotationDiff(lookAt(Vec3(0, 0, 5), Vec3(0.0), kY), Quat(1, 0, 0, 0)), 1e-16);
  EXPECT_LT(rotationDiff(lookRotation(Vec3(0, 0, -1), Vec3(0, 7, 0)), Quat(1, 0, 0, 0)), 1e-16);
}

// docs/design.md's orbit camera: at target + d (sin a cos e, sin e, cos a cos e), looking at the
// target with up +Y, the camera is turned by Ry(a) Rx(-e). The right vector is the normalized
// (forward × up), of length cos e, so rounding in forward (the difference target - eye) grows
// as 1 / cos e: up to 57 times at |e| < 89°.
TEST(LookAt, OrbitGeometryIsYawThenPitch) {
  RandomRotations rr(2012u);
  for (int i = 0; i < 10000; ++i) {
    const double a = rr.uniform(-kPi, kPi), e = rr.uniform(-radians(89), radians(89));
    const double d = rr.uniform(1.0, 10.0);
    const Vec3 target(rr.uniform(-1, 1), rr.uniform(-1, 1), rr.uniform(-1, 1));
    const Vec3 eye = target + d * Vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
    const Mat3 expected = rotationY(a) * rotationX(-e);
    ASSERT_LT(maxAbsDiff(toMat3(lookAt(eye, target, kY)), expected), 2e-15 / std::cos(e))
        << "azimuth " << a << " elevation " << e;
  }
}

// Up parallel to forward (or within 1e-12 rad of it) has no plane: the camera still looks along
// forward exactly, by the shortest turn from -Z.
TEST(LookAt, ForwardParallelToUpFallsBackGracefully) {
  RandomRotations rr(2013u);
  std::array<Vec3, 1006> forwards{kY, -kY, kZ, -kZ, kX, Vec3(0.0, 3.0, 1e-13)};
  for (std::size_t i = 6; i < forwards.size(); ++i) forwards[i] = rr.unitVector();
  for (const Vec3& forward : forwards) {
    const Vec3 f = glm::normalize(forward);
    const Vec3 nearly = f + 1e-14 * perpendicularTo(f, rr);
    for (const Vec3& up : {f, -f, 2.5 * f, nearly, kY}) {
      if (up == kY && glm::length(glm::cross(f, kY)) > 1e-12) continue;  // not degenerate
      const Quat c = lookRotation(forward, up);
      ASSERT_TRUE(isFinite(c));
      ASSERT_NEAR(norm(c), 1.0, 1e-15);
      ASSERT_LT(maxAbsDiff(rotate(c, Vec3(0, 0, -1)), f), 1e-15) << "forward " << f.x << " " << f.y << " " << f.z;
    }
  }
}

TEST(LookAt, RefusesZeroAndNonFiniteDirections) {
  EXPECT_THROW(lookRotation(Vec3(0.0), kY), orbit::InputError);
  EXPECT_THROW(lookRotation(kZ, Vec3(0.0)), orbit::InputError);
  EXPECT_THROW(lookRotation(Vec3(kNaN, 0, 1), kY), orbit::InputError);
  EXPECT_THROW(lookRotation(kZ, Vec3(0, kInf, 0)), orbit::InputError);
  EXPECT_THROW(lookAt(Vec3(1, 2, 3), Vec3(1, 2, 3), kY), orbit::InputError);
  EXPECT_THROW(lookAt(Vec3(0.0), Vec3(0.0), kY), orbit::InputError);
  EXPECT_THROW(lookAt(Vec3(0, 0, 5), Vec3(0.0), Vec3(0.0)), orbit::InputError);
}
