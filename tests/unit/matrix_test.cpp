// Rotation matrices: quaternion <-> matrix both ways at every angle, projection of noisy
// matrices onto the nearest rotation, refusal of what is not a rotation.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>

#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "rotation_testing.hpp"

namespace matrix_test {

using namespace orbit::math;
using orbit::testing::maxAbsDiff;
using orbit::testing::RandomRotations;
using orbit::testing::rotationDiff;

TEST(Matrix, ElementaryRotationsTurnCounterClockwise) {
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_LT(maxAbsDiff(rotationZ(kPi / 2) * x, y), 1e-16);
  EXPECT_LT(maxAbsDiff(rotationX(kPi / 2) * y, z), 1e-16);
  EXPECT_LT(maxAbsDiff(rotationY(kPi / 2) * z, x), 1e-16);
}

TEST(Matrix, QuaternionMatrixIsARotationThatRotatesLikeTheQuaternion) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rnd.quat();
    const Mat3 m = toMat3(q);
    // Tolerances here and below are a few units of double rounding (2.2e-16).
    ASSERT_LT(orthonormalityError(m), 4e-15);
    ASSERT_NEAR(glm::determinant(m), 1.0, 4e-15);
    const Vec3 v = rnd.unitVector();
    ASSERT_LT(maxAbsDiff(m * v, rotate(q, v)), 4e-15);
    // Any non-zero scale of q is the same rotation.
    ASSERT_LT(maxAbsDiff(toMat3(Quat(-3 * q.w, -3 * q.x, -3 * q.y, -3 * q.z)), m), 4e-15);
  }
}

TEST(Matrix, RoundTripsWithTheQuaternion) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rnd.quat();
    const Quat back = toQuat(toMat3(q));
    ASSERT_GE(back.w, 0.0);
    ASSERT_LT(rotationDiff(back, q), 4e-16) << i;
  }
}

TEST(Matrix, FullPrecisionNearZeroAndNear180Degrees) {
  // The matrix is built by Rodrigues' formula, independently of the quaternion code.
  RandomRotations rnd;
  const double angles[] = {0.0, 1e-12, 1e-8, 1e-4, 0.5, kPi - 1e-4, kPi - 1e-8, kPi - 1e-12, kPi};
  double worst = 0.0;
  for (double angle : angles) {
    for (int i = 0; i < 2000; ++i) {
      const Vec3 axis = rnd.unitVector();
      const Quat expected = toQuat(AxisAngle{axis, angle});
      const Quat q = toQuat(toMat3(AxisAngle{axis, angle}));
      worst = std::max(worst, rotationDiff(q, expected));
      ASSERT_LT(rotationDiff(q, expected), 1e-15) << "angle " << angle;
      if (angle > 1e-8) {
        // The axis itself comes back, sign included, which a trace-only formula cannot do at 180°.
        const AxisAngle aa = toAxisAngle(q);
        const double s = glm::dot(aa.axis, axis) < 0 ? -1.0 : 1.0;  // at exactly 180° -a is the same
        ASSERT_LT(maxAbsDiff(s * aa.axis, axis), angle >= kPi - 1e-12 ? 1e-15 : 1e-8 / angle + 1e-15);
        ASSERT_NEAR(aa.angle, angle, 1e-15);
      }
    }
  }
  std::printf("largest quaternion error near 0 and 180 degrees: %.3g\n", worst);
}

TEST(Matrix, ProjectsANoisyMatrixOntoItsPolarFactor) {
  // M = R S with S symmetric positive definite has polar factor R, the nearest rotation to M:
  // an answer known by construction.
  RandomRotations rnd;
  for (double size : {1e-12, 1e-8, 1e-5, 1e-3}) {
    for (int i = 0; i < 2000; ++i) {
      const Mat3 r = toMat3(rnd.quat());
      Mat3 s(1.0);
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) s[a][b] = s[b][a] = (a == b ? 1.0 : 0.0) + rnd.uniform(-size, size);
      const Mat3 noisy = r * s;
      const Mat3 p = nearestRotation(noisy);
      ASSERT_LT(maxAbsDiff(p, r), 1e-14) << size;
      ASSERT_LT(orthonormalityError(p), 1e-15);
      ASSERT_LT(rotationDiff(toQuat(noisy), toQuat(r)), 1e-14);
    }
  }
}

TEST(Matrix, NearestRotationBeatsEveryNearbyRotation) {
  RandomRotations rnd;
  for (int i = 0; i < 200; ++i) {
    Mat3 m = toMat3(rnd.quat());
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] += rnd.uniform(-2e-3, 2e-3);  // not of the form R S
    const Mat3 p = nearestRotation(m);
    const auto dist = [&](const Mat3& x) {
      double sum = 0;
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) sum += (x[c][r] - m[c][r]) * (x[c][r] - m[c][r]);
      return sum;
    };
    for (int k = 0; k < 20; ++k) {
      const Mat3 nudged = toMat3(toQuat(AxisAngle{rnd.unitVector(), 1e-4})) * p;
      ASSERT_LT(dist(p), dist(nudged));
    }
  }
}

TEST(Matrix, RefusesReflectionsDegenerateAndFarFromOrthonormalMatrices) {
  RandomRotations rnd;
  const Mat3 r = toMat3(rnd.quat());
  Mat3 flipped = r;
  flipped[1] = -flipped[1];
  Mat3 zeroColumn = r;
  zeroColumn[2] = Vec3(0.0);
  Mat3 nan = r;
  nan[0][0] = std::nan("");
  Mat3 inf = r;
  inf[2][1] = INFINITY;
  for (const Mat3& bad : {-r, flipped, zeroColumn, Mat3(0.0), nan, inf, 1.1 * r, 0.5 * r,
                          mat3FromRows({{{1, 0.05, 0}, {0, 1, 0}, {0, 0, 1}}})}) {
    EXPECT_THROW(toQuat(bad), orbit::InputError);
    EXPECT_THROW(checkedRotation(bad), orbit::InputError);
  }
  EXPECT_THROW(nearestRotation(-r), orbit::InputError);
  EXPECT_THROW(nearestRotation(zeroColumn), orbit::InputError);
  // The tolerance is the stated one: a 0.4 % scale (|MᵀM - I| = 0.008) passes, 0.6 % does not.
  EXPECT_NO_THROW(toQuat(1.004 * r));
  EXPECT_THROW(toQuat(1.006 * r), orbit::InputError);
  // Digits as a person types them are fine: 45° about z to three places.
  EXPECT_LT(rotationDiff(toQuat(mat3FromRows({{{0.707, -0.707, 0}, {0.707, 0.707, 0}, {0, 0, 1}}})),
                         toQuat(AxisAngle{Vec3(0, 0, 1), kPi / 4})),
            1e-12);
}

TEST(Matrix, ReflectionMessageSaysSo) {
  try {
    toQuat(mat3FromRows({{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}));
    FAIL() << "a reflection was accepted";
  } catch (const orbit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos) << e.what();
  }
}

TEST(Matrix, HomogeneousFourByFour) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat q = rnd.quat();
    Mat4 m = toMat4(q);
    ASSERT_LT(maxAbsDiff(Mat3(m), toMat3(q)), 0.0 + 1e-300);
    ASSERT_EQ(m[3], Vec4(0, 0, 0, 1));
    ASSERT_EQ(glm::row(m, 3), Vec4(0, 0, 0, 1));
    m[3] = Vec4(5, -2, 7, 1);  // a translation does not change the rotation
    ASSERT_LT(rotationDiff(toQuat(m), q), 4e-16);
  }
  Mat4 projective(1.0);
  projective[2][3] = -1.0;
  EXPECT_THROW(toQuat(projective), orbit::InputError);
}

}  // namespace matrix_test
