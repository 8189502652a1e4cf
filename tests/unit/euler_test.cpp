// Euler angles in all 24 conventions: naming, composition order, ranges, round trips, and the
// gimbal-lock rule of docs/design.md.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <set>
#include <string>

#include "base/error.hpp"
#include "math/convert.hpp"
#include "math/euler.hpp"
#include "math/interpolation.hpp"
#include "rotation_testing.hpp"

namespace euler_test {

using namespace orbit::math;
using orbit::testing::maxAbsDiff;
using orbit::testing::RandomRotations;
using orbit::testing::rotationDiff;

/// The middle-angle value where a sequence locks: ±π/2 (Tait-Bryan) or 0 and π (proper).
std::array<double, 2> singularMiddles(const EulerSequence& s) {
  return s.isProperEuler() ? std::array<double, 2>{0.0, kPi} : std::array<double, 2>{-kPi / 2, kPi / 2};
}

void expectInRange(const EulerAngles& e) {
  EXPECT_GE(e.angles[0], -kPi);
  EXPECT_LE(e.angles[0], kPi);
  EXPECT_GE(e.angles[2], -kPi);
  EXPECT_LE(e.angles[2], kPi);
  if (e.seq.isProperEuler()) {
    EXPECT_GE(e.angles[1], 0.0);
    EXPECT_LE(e.angles[1], kPi);
  } else {
    EXPECT_GE(e.angles[1], -kPi / 2);
    EXPECT_LE(e.angles[1], kPi / 2);
  }
}

TEST(EulerSequence, ParsesAll24NamesAndRoundTripsThem) {
  const std::set<std::string> expected = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx",
                                          "yxy", "yzy", "zxz", "zyz", "XYZ", "XZY", "YXZ", "YZX",
                                          "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  std::set<std::string> seen;
  for (const EulerSequence& s : allEulerSequences()) {
    seen.insert(s.name());
    EXPECT_EQ(EulerSequence::parse(s.name()), s);
    EXPECT_EQ(s.intrinsic, std::isupper(static_cast<unsigned char>(s.name()[0])) != 0);
  }
  EXPECT_EQ(seen, expected);
  EXPECT_TRUE(EulerSequence::parse("zxz").isProperEuler());
  EXPECT_FALSE(EulerSequence::parse("ZXY").isProperEuler());
}

TEST(EulerSequence, RefusesWhatIsNotASequence) {
  for (const char* bad : {"", "xy", "xyzx", "xxy", "xyy", "xYz", "Xyz", "abc", "xy1", "x y", "XXZ", "xyz "}) {
    EXPECT_THROW(EulerSequence::parse(bad), orbit::InputError) << "'" << bad << "'";
  }
}

TEST(EulerAngles, ComposeInTheDesignOrder) {
  // docs/design.md: extrinsic xyz (a, b, c) = Rz(c) Ry(b) Rx(a); intrinsic XYZ (a, b, c) = Rx(a) Ry(b) Rz(c).
  RandomRotations rnd;
  for (int i = 0; i < 200; ++i) {
    const double a = rnd.uniform(-kPi, kPi), b = rnd.uniform(-kPi, kPi), c = rnd.uniform(-kPi, kPi);
    const Mat3 ext = toMat3(EulerAngles{EulerSequence::parse("xyz"), {a, b, c}});
    const Mat3 intr = toMat3(EulerAngles{EulerSequence::parse("XYZ"), {a, b, c}});
    EXPECT_LT(maxAbsDiff(ext, rotationZ(c) * rotationY(b) * rotationX(a)), 1e-15);
    EXPECT_LT(maxAbsDiff(intr, rotationX(a) * rotationY(b) * rotationZ(c)), 1e-15);
    // Extrinsic turns are about fixed axes: the first one (x) is applied to the vector first.
    const Vec3 v(0.3, -0.5, 0.8);
    const Vec3 stepwise = rotationZ(c) * (rotationY(b) * (rotationX(a) * v));
    EXPECT_LT(maxAbsDiff(ext * v, stepwise), 1e-15);
  }
}

TEST(EulerAngles, ExtrinsicSequenceEqualsReversedIntrinsic) {
  // extrinsic ijk (a, b, c) == intrinsic KJI (c, b, a), for every sequence.
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    if (s.intrinsic) continue;
    const EulerSequence reversed{{s.axes[2], s.axes[1], s.axes[0]}, true};
    for (int i = 0; i < 500; ++i) {
      const double a = rnd.uniform(-kPi, kPi), b = rnd.uniform(-kPi, kPi), c = rnd.uniform(-kPi, kPi);
      const EulerAngles e{s, {a, b, c}};
      const EulerAngles r{reversed, {c, b, a}};
      ASSERT_LT(maxAbsDiff(toMat3(e), toMat3(r)), 1e-15) << s.name();
      ASSERT_LT(rotationDiff(toQuat(e), toQuat(r)), 1e-15) << s.name();
    }
  }
}

TEST(EulerAngles, QuaternionAndMatrixFormsAgree) {
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    for (int i = 0; i < 500; ++i) {
      const EulerAngles e{s, {rnd.uniform(-4, 4), rnd.uniform(-4, 4), rnd.uniform(-4, 4)}};
      ASSERT_LT(maxAbsDiff(toMat3(e), toMat3(toQuat(e))), 2e-15) << s.name();
    }
  }
}

TEST(EulerAngles, RoundTripTenThousandRandomRotationsInAll24Conventions) {
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
      const Quat q = rnd.quat();
      const EulerAngles e = toEuler(q, s);
      expectInRange(e);
      worst = std::max(worst, rotationDiff(toQuat(e), q));
    }
    EXPECT_LT(worst, 1e-15 * 8) << s.name();
  }
}

TEST(EulerAngles, RecoversTheAnglesThatMadeTheRotation) {
  // Angles inside the canonical ranges, away from lock, come back as they were.
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    for (int i = 0; i < 10000; ++i) {
      const double lo = s.isProperEuler() ? 1e-3 : -kPi / 2 + 1e-3;
      const double hi = s.isProperEuler() ? kPi - 1e-3 : kPi / 2 - 1e-3;
      const EulerAngles in{s, {rnd.uniform(-kPi, kPi), rnd.uniform(lo, hi), rnd.uniform(-kPi, kPi)}};
      const EulerAngles out = toEuler(toQuat(in), s);
      ASSERT_FALSE(out.gimbalLock);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(out.angles[k], in.angles[k], 1e-11) << s.name() << " angle " << k;
    }
  }
}

TEST(EulerAngles, ExactlyAtGimbalLockKeepsTheRotationAndZeroesTheThirdAngle) {
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    for (double middle : singularMiddles(s)) {
      for (int i = 0; i < 2000; ++i) {
        const EulerAngles in{s, {rnd.uniform(-kPi, kPi), middle, rnd.uniform(-kPi, kPi)}};
        const Quat q = toQuat(in);
        const EulerAngles out = toEuler(q, s);
        ASSERT_TRUE(out.gimbalLock) << s.name();
        ASSERT_EQ(out.angles[2], 0.0) << s.name();
        expectInRange(out);
        // The angles are not unique here: compare rotations, not angles.
        ASSERT_LT(angleBetween(toQuat(out), q), 1e-14) << s.name();
      }
    }
  }
}

TEST(EulerAngles, NearGimbalLockTheRotationSurvives) {
  // Within the stated tolerance the rotation is flagged and its third angle zeroed, which moves
  // it by at most about twice the distance from lock; beyond it, however close (1e-9 rad), the
  // angles reproduce the rotation to rounding.
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    for (double middle : singularMiddles(s)) {
      for (double offset : {-1e-9, -1e-12, 1e-12, 1e-9, 0.5 * kGimbalLockTolerance, -1e-7}) {
        const double m = middle + offset;
        if (s.isProperEuler() && (m < 0.0 || m > kPi)) continue;  // outside the canonical range
        const bool locked = std::abs(offset) <= kGimbalLockTolerance;
        for (int i = 0; i < 1000; ++i) {
          const Quat q = toQuat(EulerAngles{s, {rnd.uniform(-kPi, kPi), m, rnd.uniform(-kPi, kPi)}});
          const EulerAngles out = toEuler(q, s);
          ASSERT_EQ(out.gimbalLock, locked) << s.name() << " offset " << offset;
          if (locked) {
            ASSERT_EQ(out.angles[2], 0.0);
          }
          expectInRange(out);
          const double allowed = (locked ? 2.0 * std::abs(offset) : 0.0) + 1e-14;
          ASSERT_LT(angleBetween(toQuat(out), q), allowed) << s.name() << " offset " << offset;
        }
      }
    }
  }
}

TEST(EulerAngles, JustOutsideTheToleranceTheAnglesAreExact) {
  RandomRotations rnd;
  for (const EulerSequence& s : allEulerSequences()) {
    const double middle = s.isProperEuler() ? 3 * kGimbalLockTolerance : kPi / 2 - 3 * kGimbalLockTolerance;
    for (int i = 0; i < 1000; ++i) {
      const Quat q = toQuat(EulerAngles{s, {rnd.uniform(-3, 3), middle, rnd.uniform(-3, 3)}});
      const EulerAngles out = toEuler(q, s);
      ASSERT_FALSE(out.gimbalLock) << s.name();
      ASSERT_LT(angleBetween(toQuat(out), q), 1e-14) << s.name();
      ASSERT_NEAR(out.angles[1], middle, 1e-14);
    }
  }
}

TEST(EulerAngles, KnownValues) {
  // A quarter turn about world z is (0, 0, 90°) in xyz and (90°, 0, 0) in ZYX; about y it
  // locks xyz, and zyz reads it as (0, 90°, 0).
  const Quat z90 = toQuat(AxisAngle{Vec3(0, 0, 1), kPi / 2});
  const EulerAngles a = toEuler(z90, EulerSequence::parse("xyz"));
  EXPECT_NEAR(a.angles[0], 0.0, 1e-15);
  EXPECT_NEAR(a.angles[1], 0.0, 1e-15);
  EXPECT_NEAR(a.angles[2], kPi / 2, 1e-15);
  const EulerAngles b = toEuler(z90, EulerSequence::parse("ZYX"));
  EXPECT_NEAR(b.angles[0], kPi / 2, 1e-15);
  EXPECT_NEAR(b.angles[2], 0.0, 1e-15);

  const Quat y90 = toQuat(AxisAngle{Vec3(0, 1, 0), kPi / 2});
  EXPECT_TRUE(toEuler(y90, EulerSequence::parse("xyz")).gimbalLock);
  const EulerAngles c = toEuler(y90, EulerSequence::parse("zyz"));
  EXPECT_FALSE(c.gimbalLock);
  EXPECT_NEAR(c.angles[1], kPi / 2, 1e-15);
  EXPECT_NEAR(c.angles[0] + c.angles[2], 0.0, 1e-15);
  // The identity locks every proper sequence (middle angle 0).
  EXPECT_TRUE(toEuler(Quat(1, 0, 0, 0), EulerSequence::parse("ZXZ")).gimbalLock);
}

TEST(EulerAngles, NonFiniteAnglesAreRefused) {
  EXPECT_THROW(toQuat(EulerAngles{EulerSequence::parse("xyz"), {0.0, std::nan(""), 0.0}}), orbit::InputError);
}

TEST(EulerAngles, InterpolatingAnglesFollowsADifferentPathPerSequence) {
  // The course notes' point, and why slerp exists: lerping Euler angles between the same two
  // orientations gives different mid-points in different sequences, and none is slerp's.
  const Quat a = toQuat(AxisAngle{Vec3(1, 0, 0), 0.3});
  const Quat b = toQuat(AxisAngle{Vec3(0.2, 0.9, 0.4), 2.0});
  const EulerSequence xyz = EulerSequence::parse("xyz"), zxz = EulerSequence::parse("ZXZ");
  const Quat viaXyz = eulerLerp(toEuler(a, xyz), toEuler(b, xyz), 0.5);
  const Quat viaZxz = eulerLerp(toEuler(a, zxz), toEuler(b, zxz), 0.5);
  const Quat viaSlerp = slerp(a, b, 0.5);
  EXPECT_GT(angleBetween(viaXyz, viaZxz), 1e-2);
  EXPECT_GT(angleBetween(viaXyz, viaSlerp), 1e-2);
  // ...but the ends are the same for all of them.
  EXPECT_LT(angleBetween(eulerLerp(toEuler(a, xyz), toEuler(b, xyz), 1.0), b), 1e-14);
  EXPECT_THROW(eulerLerp(toEuler(a, xyz), toEuler(b, zxz), 0.5), orbit::InputError);
}

}  // namespace euler_test
