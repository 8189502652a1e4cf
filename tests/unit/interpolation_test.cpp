// Interpolation: lerp, nlerp, slerp (short and long way, tiny and antipodal angles) and squad
// (through its keys, C1 there).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/interpolation.hpp"
#include "math/quaternion.hpp"
#include "rotation_testing.hpp"

namespace interpolation_test {

using namespace orbit::math;
using orbit::testing::componentDiff;
using orbit::testing::RandomRotations;
using orbit::testing::rotationDiff;

Quat negated(const Quat& q) { return Quat(-q.w, -q.x, -q.y, -q.z); }

TEST(Slerp, UnitLengthExactEndsAndAngleLinearInT) {
  RandomRotations rnd;
  for (int i = 0; i < 2000; ++i) {
    const Quat a = rnd.quat(), b = rnd.quat();
    const double total = angleBetween(a, b);
    EXPECT_EQ(slerp(a, b, 0.0), normalize(a));  // exactly, not cos/sin round the arc
    EXPECT_EQ(slerp(a, b, 1.0), alignHemisphere(a, normalize(b)));
    for (double t : {0.1, 0.25, 0.5, 0.9, -0.3, 1.4}) {
      const Quat q = slerp(a, b, t);
      ASSERT_NEAR(norm(q), 1.0, 4e-16);
      const double turned = std::abs(t) * total;  // angleBetween folds angles beyond π back
      ASSERT_NEAR(angleBetween(a, q), std::min(turned, 2 * kPi - turned), 1e-13) << "t " << t;
      if (t >= 0 && t <= 1) {
        ASSERT_NEAR(angleBetween(q, b), (1 - t) * total, 1e-13);
      }
    }
  }
}

TEST(Slerp, MatchesGlmOnTheShortWay) {
  // glm::slerp (gtc/quaternion) is an independent implementation that also takes the short way.
  RandomRotations rnd;
  for (int i = 0; i < 2000; ++i) {
    const Quat a = rnd.quat(), b = rnd.quat();
    const double t = rnd.uniform(0.0, 1.0);
    ASSERT_LT(rotationDiff(slerp(a, b, t), glm::slerp(a, b, t)), 1e-13);
  }
}

TEST(Slerp, ShortWayLongWayAndTheSignOfTheInput) {
  RandomRotations rnd;
  for (int i = 0; i < 2000; ++i) {
    const Quat a = rnd.quat(), b = rnd.quat();
    const double total = angleBetween(a, b);  // the rotation angle of the short way, <= π
    // q and -q name the same rotation: the short path does not depend on the sign.
    ASSERT_LT(componentDiff(slerp(a, b, 0.3), slerp(a, negated(b), 0.3)), 1e-15);
    // Long way: the other way round the same axis, 2π - total in all.
    const Quat half = slerp(a, b, 0.5, Path::Long);
    ASSERT_NEAR(norm(half), 1.0, 4e-16);
    const Quat rel = multiply(conjugate(a), half);
    const double angleToHalf = 2.0 * std::atan2(std::hypot(rel.x, std::hypot(rel.y, rel.z)), rel.w);
    ASSERT_NEAR(angleToHalf, (2 * kPi - total) / 2, 1e-12);
    ASSERT_LT(angleBetween(slerp(a, b, 1.0, Path::Long), b), 1e-15);
    ASSERT_LT(componentDiff(slerp(a, b, 0.7, Path::Long), slerp(a, negated(b), 0.7, Path::Long)), 1e-15);
  }
  // A concrete short and long way: from identity to 90° about z, a quarter of the way.
  const Quat z90 = toQuat(AxisAngle{Vec3(0, 0, 1), kPi / 2});
  EXPECT_NEAR(toAxisAngle(slerp(Quat(1, 0, 0, 0), z90, 0.25)).angle, kPi / 8, 1e-15);
  const AxisAngle longWay = toAxisAngle(slerp(Quat(1, 0, 0, 0), z90, 0.25, Path::Long));
  EXPECT_NEAR(longWay.angle, 3 * kPi / 2 * 0.25, 1e-15);  // a quarter of 270° about -z
  EXPECT_NEAR(longWay.axis.z, -1.0, 1e-15);
}

TEST(Slerp, IdenticalAndNearlyIdenticalInputs) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat a = rnd.quat();
    for (double t : {0.0, 0.3, 0.5, 1.0, 2.0}) ASSERT_LT(componentDiff(slerp(a, a, t), a), 4e-16);
    // 1e-8 rad apart: no division by a vanishing sine, still on the arc and unit length.
    const Vec3 axis = rnd.unitVector();
    const Quat b = multiply(toQuat(AxisAngle{axis, 1e-8}), a);
    for (double t : {0.25, 0.5, 0.75}) {
      const Quat q = slerp(a, b, t);
      ASSERT_TRUE(isFinite(q));
      ASSERT_NEAR(norm(q), 1.0, 4e-16);
      ASSERT_LT(rotationDiff(q, multiply(toQuat(AxisAngle{axis, t * 1e-8}), a)), 1e-15);
    }
  }
}

TEST(Slerp, AntipodalInputs) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat a = rnd.quat();
    // a and -a are one rotation: the short way stays put...
    for (double t : {0.0, 0.5, 1.0}) ASSERT_LT(rotationDiff(slerp(a, negated(a), t), a), 4e-16);
    // ...and the long way turns once round (through 180° half-way), still unit length.
    const Quat half = slerp(a, negated(a), 0.5, Path::Long);
    ASSERT_NEAR(norm(half), 1.0, 4e-16);
    ASSERT_NEAR(angleBetween(a, half), kPi, 1e-14);
    ASSERT_NEAR(angleBetween(a, slerp(a, negated(a), 0.25, Path::Long)), kPi / 2, 1e-14);
    // Nearly antipodal in 4D is a nearly equal rotation: a small, accurate step.
    const Vec3 axis = rnd.unitVector();
    const Quat near = negated(multiply(toQuat(AxisAngle{axis, 1e-7}), a));
    ASSERT_LT(rotationDiff(slerp(a, near, 0.5), multiply(toQuat(AxisAngle{axis, 0.5e-7}), a)), 1e-15);
    const Quat nearLong = slerp(a, near, 0.5, Path::Long);
    ASSERT_NEAR(norm(nearLong), 1.0, 4e-16);
    // The long way between nearly antipodal quaternions is ill-conditioned: its plane comes
    // from a + b, 5e-8 long here, so the inputs' own rounding (1e-16) tilts it by ~2e-9.
    ASSERT_NEAR(angleBetween(a, nearLong), kPi - 0.5e-7, 2e-8);
  }
}

TEST(Slerp, RefusesZeroAndNonFinite) {
  EXPECT_THROW(slerp(Quat(0, 0, 0, 0), Quat(1, 0, 0, 0), 0.5), orbit::InputError);
  EXPECT_THROW(slerp(Quat(1, 0, 0, 0), Quat(1, 0, 0, 0), NAN), orbit::InputError);
}

TEST(Nlerp, UnitLengthSamePathAsSlerpButNotConstantSpeed) {
  RandomRotations rnd;
  for (int i = 0; i < 1000; ++i) {
    const Quat a = rnd.quat(), b = rnd.quat();
    ASSERT_NEAR(norm(nlerp(a, b, 0.3)), 1.0, 4e-16);
    // Same great arc: identical at the midpoint, where both are symmetric.
    ASSERT_LT(componentDiff(nlerp(a, b, 0.5), slerp(a, b, 0.5)), 1e-15);
    ASSERT_LT(componentDiff(nlerp(a, b, 0.5, Path::Long), slerp(a, b, 0.5, Path::Long)), 1e-14);
  }
  // Speed differs off the midpoint for a large angle.
  const Quat a(1, 0, 0, 0), b = toQuat(AxisAngle{Vec3(0, 1, 0), 2.5});
  EXPECT_GT(std::abs(angleBetween(a, nlerp(a, b, 0.25)) - 0.25 * 2.5), 1e-2);
  // lerp is exactly the component-wise formula, with no hemisphere choice.
  const Quat l = lerp(a, negated(a), 0.5);
  EXPECT_EQ(l, Quat(0, 0, 0, 0));
}

/// Keys that turn steadily but unevenly, on one hemisphere, with their squad control points.
struct SquadKeys {
  std::vector<Quat> q, s;
};
SquadKeys makeKeys(RandomRotations& rnd, int n) {
  SquadKeys k;
  Quat cur = rnd.quat();
  for (int i = 0; i < n; ++i) {
    k.q.push_back(cur);
    cur = alignHemisphere(cur, multiply(toQuat(AxisAngle{rnd.unitVector(), rnd.uniform(0.2, 1.2)}), cur));
  }
  for (int i = 0; i < n; ++i) {
    const Quat& prev = k.q[std::max(i - 1, 0)];
    const Quat& next = k.q[std::min(i + 1, n - 1)];
    k.s.push_back(squadControlPoint(prev, k.q[i], next));
  }
  return k;
}

Quat segment(const SquadKeys& k, int i, double t) { return squad(k.q[i], k.s[i], k.s[i + 1], k.q[i + 1], t); }

TEST(Squad, PassesThroughItsKeys) {
  RandomRotations rnd;
  for (int trial = 0; trial < 200; ++trial) {
    const SquadKeys k = makeKeys(rnd, 5);
    for (int i = 0; i + 1 < 5; ++i) {
      ASSERT_LT(rotationDiff(segment(k, i, 0.0), k.q[i]), 1e-15);
      ASSERT_LT(rotationDiff(segment(k, i, 1.0), k.q[i + 1]), 1e-15);
      ASSERT_NEAR(norm(segment(k, i, 0.37)), 1.0, 4e-16);
    }
  }
}

/// One-sided finite-difference angular velocity (a 3-vector in world axes) of f at t.
template <class F>
Vec3 angularVelocity(F f, double t, double h) {
  const Quat d = multiply(f(t + h), conjugate(f(t)));
  const Quat l = log(alignHemisphere(Quat(1, 0, 0, 0), d));
  return Vec3(l.x, l.y, l.z) * (2.0 / h);
}

TEST(Squad, IsC1AtTheKeysWherePiecewiseSlerpIsNot) {
  RandomRotations rnd;
  const double h = 1e-6;
  double worstSquad = 0.0, smallestSlerpJump = 1e9;
  for (int trial = 0; trial < 200; ++trial) {
    const SquadKeys k = makeKeys(rnd, 4);
    // At key 1 and 2: velocity leaving the key on the left segment vs entering on the right.
    for (int i = 1; i <= 2; ++i) {
      const Vec3 left = angularVelocity([&](double t) { return segment(k, i - 1, t); }, 1.0 - h, h);
      const Vec3 right = angularVelocity([&](double t) { return segment(k, i, t); }, 0.0, h);
      worstSquad = std::max(worstSquad, orbit::testing::maxAbsDiff(left, right));
      const Vec3 sl = angularVelocity([&](double t) { return slerp(k.q[i - 1], k.q[i], t); }, 1.0 - h, h);
      const Vec3 sr = angularVelocity([&](double t) { return slerp(k.q[i], k.q[i + 1], t); }, 0.0, h);
      smallestSlerpJump = std::min(smallestSlerpJump, orbit::testing::maxAbsDiff(sl, sr));
    }
  }
  std::printf("squad velocity jump at keys: %.3g (piecewise slerp: at least %.3g)\n", worstSquad, smallestSlerpJump);
  EXPECT_LT(worstSquad, 1e-4);         // finite-difference error is O(h) times the acceleration
  EXPECT_GT(smallestSlerpJump, 1e-3);  // the same check does see a kink where there is one
}

}  // namespace interpolation_test
