// Quaternion algebra: the Hamilton product and its order, inverse, rotation of vectors (both
// forms), exp/log/pow, angles between rotations and the rotation between two directions.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/quaternion.hpp"
#include "rotation_testing.hpp"

namespace quaternion_test {

using namespace orbit::math;
using orbit::testing::componentDiff;
using orbit::testing::maxAbsDiff;
using orbit::testing::RandomRotations;
using orbit::testing::rotationDiff;

TEST(Quaternion, HamiltonBasisIdentities) {
  const Quat one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1), minusOne(-1, 0, 0, 0);
  EXPECT_EQ(multiply(i, i), minusOne);
  EXPECT_EQ(multiply(j, j), minusOne);
  EXPECT_EQ(multiply(k, k), minusOne);
  EXPECT_EQ(multiply(multiply(i, j), k), minusOne);
  EXPECT_EQ(multiply(i, j), k);
  EXPECT_EQ(multiply(j, i), Quat(0, 0, 0, -1));
  EXPECT_EQ(multiply(one, k), k);
}

TEST(Quaternion, ProductMatchesGlmAndAppliesTheRightFactorFirst) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Quat a = rnd.quat(), b = rnd.quat();
    ASSERT_LT(componentDiff(multiply(a, b), a * b), 1e-15);  // GLM's operator*: an independent Hamilton product
    const Vec3 v = rnd.unitVector();
    ASSERT_LT(maxAbsDiff(rotate(multiply(a, b), v), rotate(a, rotate(b, v))), 4e-15);
  }
  // Concretely: x90 first takes y to z, which z90 leaves alone; z90 first takes y to -x, which
  // x90 leaves alone. multiply(z90, x90) is "x90, then z90".
  const Quat x90 = toQuat(AxisAngle{Vec3(1, 0, 0), kPi / 2}), z90 = toQuat(AxisAngle{Vec3(0, 0, 1), kPi / 2});
  EXPECT_LT(maxAbsDiff(rotate(multiply(z90, x90), Vec3(0, 1, 0)), Vec3(0, 0, 1)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotate(multiply(x90, z90), Vec3(0, 1, 0)), Vec3(-1, 0, 0)), 1e-15);
}

TEST(Quaternion, ConjugateInverseNorm) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat u = rnd.quat();
    const double s = rnd.uniform(0.01, 100.0);
    const Quat q = u * s;  // GLM's scalar product
    ASSERT_NEAR(norm(q), s, 1e-13 * s);
    ASSERT_LT(componentDiff(multiply(q, inverse(q)), Quat(1, 0, 0, 0)), 4e-16 * 8);
    ASSERT_LT(componentDiff(multiply(inverse(q), q), Quat(1, 0, 0, 0)), 4e-16 * 8);
    ASSERT_LT(componentDiff(inverse(u), conjugate(u)), 1e-15);
    ASSERT_NEAR(norm(normalize(q)), 1.0, 4e-16);
    ASSERT_NEAR(dot(u, u), 1.0, 1e-15);
  }
  // No overflow or underflow on the way.
  EXPECT_NEAR(norm(Quat(3e200, 4e200, 0, 0)), 5e200, 1e186);
  EXPECT_NEAR(norm(Quat(3e-200, 4e-200, 0, 0)), 5e-200, 1e-214);
  EXPECT_NEAR(normalize(Quat(0, 3e-300, 0, 4e-300)).z, 0.8, 1e-15);
  EXPECT_NEAR(inverse(Quat(2e200, 0, 0, 0)).w, 0.5e-200, 1e-215);
}

TEST(Quaternion, RefusesZeroAndNonFinite) {
  for (const Quat& bad : {Quat(0, 0, 0, 0), Quat(std::nan(""), 0, 0, 1), Quat(1, INFINITY, 0, 0)}) {
    EXPECT_THROW(normalize(bad), orbit::InputError);
    EXPECT_THROW(inverse(bad), orbit::InputError);
    EXPECT_THROW(log(bad), orbit::InputError);
  }
}

TEST(Quaternion, BothRotationFormsAgreeWithEachOtherAndWithGlm) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rnd.quat();
    const Vec3 v = rnd.unitVector() * rnd.uniform(0.1, 10.0);
    const Vec3 sandwich = rotate(q, v), fast = rotateFast(q, v);
    ASSERT_LT(maxAbsDiff(sandwich, fast), 1e-14);
    ASSERT_LT(maxAbsDiff(sandwich, q * v), 1e-14);  // GLM's quat * vec3
    ASSERT_NEAR(glm::length(sandwich), glm::length(v), 1e-14);
  }
  // 90° about z takes x to y (counter-clockwise, right-hand rule).
  EXPECT_LT(maxAbsDiff(rotate(toQuat(AxisAngle{Vec3(0, 0, 1), kPi / 2}), Vec3(1, 0, 0)), Vec3(0, 1, 0)), 4e-16);
}

TEST(Quaternion, ExpAndLogAreInverses) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Quat u = rnd.quat();
    const double s = rnd.uniform(0.1, 10.0);
    const Quat q = u * s;
    ASSERT_LT(componentDiff(exp(log(q)), q), 1e-14 * s);
    // The log of a unit quaternion is the pure quaternion (0, axis · angle / 2).
    const AxisAngle aa = toAxisAngle(u);
    const Quat l = log(u.w < 0 ? Quat(-u.w, -u.x, -u.y, -u.z) : u);
    ASSERT_NEAR(l.w, 0.0, 1e-15);
    ASSERT_LT(maxAbsDiff(Vec3(l.x, l.y, l.z), aa.axis * (aa.angle / 2)), 1e-14);
  }
  EXPECT_EQ(exp(Quat(0, 0, 0, 0)), Quat(1, 0, 0, 0));
  EXPECT_NEAR(exp(Quat(0, 0, kPi / 2, 0)).y, 1.0, 1e-16);
  // Tiny angles keep their digits (the series branch).
  const Quat tiny = exp(Quat(0, 1e-9, 0, 0));
  EXPECT_DOUBLE_EQ(tiny.x, 1e-9);
  EXPECT_DOUBLE_EQ(log(tiny).x, 1e-9);
  // The negative reals: log(-1) is π about some axis, and exp brings it back.
  EXPECT_LT(componentDiff(exp(log(Quat(-2, 0, 0, 0))), Quat(-2, 0, 0, 0)), 1e-15);
}

TEST(Quaternion, PowScalesTheAngle) {
  RandomRotations rnd;
  for (int i = 0; i < 5000; ++i) {
    Quat q = rnd.quat();
    if (q.w < 0) q = Quat(-q.w, -q.x, -q.y, -q.z);
    const double t = rnd.uniform(-2.0, 2.0);
    const Quat p = pow(q, t);
    ASSERT_NEAR(norm(p), 1.0, 1e-15);
    const AxisAngle aa = toAxisAngle(q);
    ASSERT_LT(rotationDiff(p, toQuat(AxisAngle{aa.axis, t * aa.angle})), 1e-14);
    ASSERT_LT(rotationDiff(multiply(pow(q, 0.5), pow(q, 0.5)), q), 1e-15);
  }
}

TEST(Quaternion, AngleBetweenRotations) {
  RandomRotations rnd;
  for (int i = 0; i < 5000; ++i) {
    const Quat a = rnd.quat();
    const Vec3 axis = rnd.unitVector();
    const double angle = rnd.uniform(0.0, kPi);
    const Quat b = multiply(toQuat(AxisAngle{axis, angle}), a);
    ASSERT_NEAR(angleBetween(a, b), angle, 1e-14);
    ASSERT_NEAR(angleBetween(b, a), angle, 1e-14);
    ASSERT_EQ(angleBetween(a, Quat(-a.w, -a.x, -a.y, -a.z)), 0.0);  // q and -q: the same rotation
  }
  // Small angles keep full relative precision, where acos(|dot|) would return 0.
  EXPECT_NEAR(angleBetween(Quat(1, 0, 0, 0), toQuat(AxisAngle{Vec3(0, 1, 0), 1e-10})), 1e-10, 1e-25);
  EXPECT_NEAR(angleBetween(toQuat(AxisAngle{Vec3(0, 0, 1), kPi - 1e-10}), Quat(0, 0, 0, 1)), 1e-10,
              1e-15);  // cos(π/2 - 5e-11) itself is rounded to 1e-16
}

TEST(Quaternion, RotationBetweenDirections) {
  RandomRotations rnd;
  for (int i = 0; i < 10000; ++i) {
    const Vec3 u = rnd.unitVector(), v = rnd.unitVector();
    const Quat q = rotationBetween(3.0 * u, 0.5 * v);
    ASSERT_LT(maxAbsDiff(rotate(q, u), v), 1e-14);
    // Shortest: the angle of q is the angle between the directions, about u × v.
    ASSERT_NEAR(toAxisAngle(q).angle, std::acos(std::clamp(glm::dot(u, v), -1.0, 1.0)), 1e-7);
  }
  // Nearly opposite and exactly opposite directions.
  for (int i = 0; i < 1000; ++i) {
    const Vec3 u = rnd.unitVector();
    const Vec3 nearlyOpposite = rotate(toQuat(AxisAngle{anyPerpendicular(u), kPi - 1e-9}), u);
    ASSERT_LT(maxAbsDiff(rotate(rotationBetween(u, nearlyOpposite), u), nearlyOpposite), 1e-14);
    const Quat half = rotationBetween(u, -u);
    ASSERT_LT(maxAbsDiff(rotate(half, u), -u), 1e-14);
    ASSERT_NEAR(toAxisAngle(half).angle, kPi, 1e-15);
  }
  EXPECT_EQ(rotationBetween(Vec3(0, 0, 2), Vec3(0, 0, 1)), Quat(1, 0, 0, 0));
  EXPECT_THROW(rotationBetween(Vec3(0), Vec3(1, 0, 0)), orbit::InputError);
  EXPECT_THROW(rotationBetween(Vec3(1, 0, 0), Vec3(NAN, 0, 0)), orbit::InputError);
}

TEST(Quaternion, CanonicalFormIsUniquePerRotation) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat q = rnd.quat();
    const Quat c = canonical(q), d = canonical(Quat(-q.w, -q.x, -q.y, -q.z));
    ASSERT_GE(c.w, 0.0);
    ASSERT_EQ(c, d);
  }
  EXPECT_EQ(canonical(Quat(0, -1, 0, 0)), Quat(0, 1, 0, 0));
  EXPECT_EQ(canonical(Quat(0, 0, -0.6, 0.8)), Quat(0, 0, 0.6, -0.8));
  EXPECT_FALSE(std::signbit(canonical(Quat(-1, 0, 0, 0)).x));  // no "-0" to print
}

}  // namespace quaternion_test
