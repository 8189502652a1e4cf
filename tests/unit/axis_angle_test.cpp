// Axis/angle and rotation vectors (axis_angle.hpp) and the conversions between every pair of
// representations (convert.hpp). Expectations are
// known values, identities and geometric properties (a rotation fixes its axis and turns a
// perpendicular vector by its angle; a camera looks along its forward), not numbers printed by
// the code under test. Tolerances are a few units of double rounding (2.2e-16) unless a test
// says why it needs more.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <variant>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/convert.hpp"
#include "math/euler.hpp"
#include "math/frame.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

using namespace orbit::math;
using namespace orbit::testing;

namespace axis_angle_test {

/// Checks that r rotates the unit axis a onto itself and turns the unit vector p ⊥ a by
/// `angle` counter-clockwise about a: p·Rp = cos angle and p × Rp = sin angle · a.
::testing::AssertionResult turnsAbout(const Vec3& a, double angle, const Vec3& ra, const Vec3& p, const Vec3& rp,
                                      double tol) {
  const double fixedErr = maxAbsDiff(ra, a);
  const double cosErr = std::abs(glm::dot(p, rp) - std::cos(angle));
  const double sinErr = maxAbsDiff(glm::cross(p, rp), std::sin(angle) * a);
  const double lengthErr = std::abs(glm::length(rp) - 1.0);
  if (fixedErr < tol && cosErr < tol && sinErr < tol && lengthErr < tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "angle " << angle << ": axis moved by " << fixedErr << ", cos off by "
                                       << cosErr << ", sin·axis off by " << sinErr << ", |Rp| - 1 = " << lengthErr;
}

// ---- toQuat(AxisAngle) -----------------------------------------------------------------------

TEST(AxisAngle, KnownQuaternions) {
  const double h = std::sqrt(0.5);
  EXPECT_LT(componentDiff(toQuat(AxisAngle{kZ, kPi / 2}), Quat(h, 0, 0, h)), 2e-16);
  EXPECT_LT(componentDiff(toQuat(AxisAngle{kX, kPi}), Quat(0, 1, 0, 0)), 2e-16);
  EXPECT_LT(componentDiff(toQuat(AxisAngle{-kY, kPi / 3}), Quat(std::sqrt(0.75), 0, -0.5, 0)), 2e-16);
  // A quarter turn about +z takes +x to +y (counter-clockwise seen from the tip of z).
  EXPECT_LT(maxAbsDiff(rotate(toQuat(AxisAngle{kZ, kPi / 2}), kX), kY), 4e-16);
}

TEST(AxisAngle, NonUnitAxisGivesTheSameRotationAsTheUnitAxis) {
  RandomRotations rr(2001u);
  for (int i = 0; i < 10000; ++i) {
    const auto [a, angle] = rr.axisAngle();
    const Quat unit = toQuat(AxisAngle{a, angle});
    // Scaling the axis keeps its direction, so even the sign of the quaternion must not change.
    for (const double k : {randomScale(rr), 1e-300, 1e300}) {
      ASSERT_LT(componentDiff(toQuat(AxisAngle{k * a, angle}), unit), 1e-15) << "scale " << k;
      ASSERT_LT(maxAbsDiff(toMat3(AxisAngle{k * a, angle}), toMat3(AxisAngle{a, angle})), 2e-15) << "scale " << k;
    }
  }
}

TEST(AxisAngle, ZeroAxisWithZeroAngleIsTheIdentity) {
  EXPECT_EQ(toQuat(AxisAngle{Vec3(0.0), 0.0}), Quat(1, 0, 0, 0));
  EXPECT_EQ(toQuat(AxisAngle{Vec3(0.0), -0.0}), Quat(1, 0, 0, 0));
  EXPECT_EQ(toMat3(AxisAngle{Vec3(0.0), 0.0}), Mat3(1.0));
}

TEST(AxisAngle, ZeroAxisWithNonZeroAngleThrows) {
  for (const double angle : {0.5, -kPi, 1e-300}) {
    EXPECT_THROW(toQuat(AxisAngle{Vec3(0.0), angle}), orbit::InputError) << angle;
    EXPECT_THROW(toMat3(AxisAngle{Vec3(0.0), angle}), orbit::InputError) << angle;
  }
}

TEST(AxisAngle, NonFiniteInputThrows) {
  const std::array<AxisAngle, 6> bad{{{Vec3(kNaN, 0, 0), 1.0},
                                      {Vec3(0, kInf, 0), 1.0},
                                      {Vec3(0, 0, -kInf), 0.0},
                                      {kX, kNaN},
                                      {kX, kInf},
                                      {Vec3(0.0), kNaN}}};
  for (std::size_t i = 0; i < bad.size(); ++i) {
    EXPECT_THROW(toQuat(bad[i]), orbit::InputError) << "case " << i;
    EXPECT_THROW(toMat3(bad[i]), orbit::InputError) << "case " << i;
  }
}

// The angle is not reduced first, and need not be: θ + 2π gives -q, the same rotation.
TEST(AxisAngle, AnglesBeyondAFullTurnAndNegativeAngles) {
  const double h = std::sqrt(0.5);
  EXPECT_LT(rotationDiff(toQuat(AxisAngle{kZ, radians(450)}), Quat(h, 0, 0, h)), 1e-15);
  EXPECT_LT(rotationDiff(toQuat(AxisAngle{kZ, radians(-270)}), Quat(h, 0, 0, h)), 1e-15);
  EXPECT_LT(maxAbsDiff(toMat3(AxisAngle{kZ, radians(450)}), rotationZ(kPi / 2)), 2e-15);
  // -90° about z takes +x to -y: clockwise.
  EXPECT_LT(maxAbsDiff(rotate(toQuat(AxisAngle{kZ, -kPi / 2}), kX), -kY), 4e-16);

  RandomRotations rr(2002u);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = rr.unitVector();
    const double angle = rr.uniform(-kPi, kPi);
    const Quat q = toQuat(AxisAngle{a, angle});
    // The turns are rounded to ulp(angle + 4π) ≈ 2e-15 before they reach sin and cos.
    for (const int turns : {-2, -1, 1, 2}) {
      const double wound = angle + 2 * kPi * turns;
      ASSERT_LT(rotationDiff(toQuat(AxisAngle{a, wound}), q), 4e-15) << turns << " turns";
      ASSERT_LT(maxAbsDiff(toMat3(AxisAngle{a, wound}), toMat3(AxisAngle{a, angle})), 8e-15);
    }
    // -θ about a is θ about -a, exactly: sin is odd and cos even.
    ASSERT_EQ(toQuat(AxisAngle{a, -angle}), toQuat(AxisAngle{-a, angle}));
    ASSERT_LT(maxAbsDiff(toMat3(AxisAngle{a, -angle}), toMat3(AxisAngle{-a, angle})), 1e-15);
  }
}

// ---- toAxisAngle ---------------------------------------------------------------------------

TEST(AxisAngle, ExtractionIsCanonicalAndRoundTrips) {
  RandomRotations rr(2003u);
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rr.quat();
    const AxisAngle aa = toAxisAngle(q);
    ASSERT_GE(aa.angle, 0.0);
    ASSERT_LE(aa.angle, kPi);
    ASSERT_NEAR(glm::length(aa.axis), 1.0, 1e-15);
    ASSERT_LT(rotationDiff(toQuat(aa), q), 1e-15);
    // q and -q are one rotation.
    const AxisAngle fromNegated = toAxisAngle(Quat(-q.w, -q.x, -q.y, -q.z));
    ASSERT_LT(maxAbsDiff(fromNegated.axis, aa.axis), 1e-15);
    ASSERT_NEAR(fromNegated.angle, aa.angle, 1e-15);
    // What the numbers mean: q fixes the axis and turns a perpendicular vector by the angle.
    const Vec3 p = perpendicularTo(aa.axis, rr);
    ASSERT_TRUE(turnsAbout(aa.axis, aa.angle, rotate(q, aa.axis), p, rotate(q, p), 1e-14));
  }
}

TEST(AxisAngle, IdentityHasAxisXAndAngleZero) {
  for (const Quat& q : {Quat(1, 0, 0, 0), Quat(-1, 0, 0, 0), Quat(3.5, 0, 0, 0)}) {
    const AxisAngle aa = toAxisAngle(q);
    EXPECT_EQ(aa.axis, kX);
    EXPECT_EQ(aa.angle, 0.0);
  }
  EXPECT_EQ(toRotationVector(Quat(1, 0, 0, 0)).v, Vec3(0.0));
}

// w = 0 exactly: the axis is the vector part with its first non-zero component made positive.
TEST(AxisAngle, HalfTurns) {
  const std::array<std::array<Vec3, 2>, 5> cases{{{kX, kX},
                                                  {-kZ, kZ},
                                                  {Vec3(0, -0.6, 0.8), Vec3(0, 0.6, -0.8)},
                                                  {Vec3(-0.6, -0.8, 0), Vec3(0.6, 0.8, 0)},
                                                  {Vec3(0.48, -0.6, 0.64), Vec3(0.48, -0.6, 0.64)}}};
  for (const auto& [v, axis] : cases) {
    const AxisAngle aa = toAxisAngle(Quat(0, v.x, v.y, v.z));
    EXPECT_NEAR(aa.angle, kPi, 1e-15);
    EXPECT_LT(maxAbsDiff(aa.axis, axis), 2e-16) << v.x << " " << v.y << " " << v.z;
  }
  RandomRotations rr(2004u);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = rr.unitVector();
    const AxisAngle aa = toAxisAngle(Quat(0, a.x, a.y, a.z));
    ASSERT_NEAR(aa.angle, kPi, 1e-15);
    ASSERT_LT(std::min(maxAbsDiff(aa.axis, a), maxAbsDiff(aa.axis, -a)), 1e-15);
    ASSERT_GT(aa.axis.x, 0.0);
    // Through toQuat: π about -a is π about a, whichever axis comes back.
    const AxisAngle back = toAxisAngle(toQuat(AxisAngle{-a, kPi}));
    ASSERT_NEAR(back.angle, kPi, 1e-15);
    ASSERT_LT(maxAbsDiff(toMat3(back), toMat3(AxisAngle{a, kPi})), 2e-15);
  }
}

// ---- toMat3(AxisAngle): Rodrigues ----------------------------------------------------------

TEST(AxisAngle, RodriguesMatrixEqualsTheQuaternionMatrix) {
  RandomRotations rr(2005u);
  for (int i = 0; i < 10000; ++i) {
    const AxisAngle aa{rr.unitVector() * randomScale(rr), rr.uniform(-4 * kPi, 4 * kPi)};
    const Mat3 m = toMat3(aa);
    ASSERT_LT(maxAbsDiff(m, toMat3(toQuat(aa))), 2e-15) << "angle " << aa.angle;
    ASSERT_LT(orthonormalityError(m), 4e-15);
  }
}

TEST(AxisAngle, FixesTheAxisAndTurnsPerpendicularsByTheAngle) {
  RandomRotations rr(2006u);
  for (int i = 0; i < 10000; ++i) {
    const auto [a, angle] = rr.axisAngle();
    const Vec3 p = perpendicularTo(a, rr);
    const Mat3 m = toMat3(AxisAngle{a, angle});
    // Rp carries the rounding of entries as large as 1 - cos θ ≈ 2, and p × Rp adds two such
    // products per component: up to ~25 units of rounding.
    ASSERT_TRUE(turnsAbout(a, angle, m * a, p, m * p, 1e-14));
    const Quat q = toQuat(AxisAngle{a, angle});
    ASSERT_TRUE(turnsAbout(a, angle, rotate(q, a), p, rotate(q, p), 1e-14));
  }
}

// ---- Rotation vectors ----------------------------------------------------------------------

TEST(RotationVector, RoundTripsWithLengthInZeroToPi) {
  RandomRotations rr(2007u);
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rr.quat();
    const RotationVector rv = toRotationVector(q);
    const double length = glm::length(rv.v);
    ASSERT_LE(length, kPi + 1e-15);
    ASSERT_LT(rotationDiff(toQuat(rv), q), 1e-15);
    // Its direction is the axis, its length the angle.
    const AxisAngle aa = toAxisAngle(q);
    ASSERT_LT(maxAbsDiff(rv.v, aa.axis * aa.angle), 1e-15);
    // And from the vector side: any vector shorter than π comes back unchanged.
    const RotationVector w{rr.unitVector() * rr.uniform(0.0, kPi - 1e-3)};
    ASSERT_LT(maxAbsDiff(toRotationVector(toQuat(w)).v, w.v), 4e-15);
  }
}

TEST(RotationVector, ZeroIsTheIdentityAndNonFiniteThrows) {
  EXPECT_EQ(toQuat(RotationVector{}), Quat(1, 0, 0, 0));
  EXPECT_EQ(toQuat(RotationVector{Vec3(-0.0, 0.0, -0.0)}), Quat(1, 0, 0, 0));
  EXPECT_THROW(toQuat(RotationVector{Vec3(kNaN, 0, 0)}), orbit::InputError);
  EXPECT_THROW(toQuat(RotationVector{Vec3(0, 0, kInf)}), orbit::InputError);
}

// exp(v/2) = (cos(|v|/2), v/2 · sinc) → (1, v/2) as v → 0, to well below rounding here.
TEST(RotationVector, TinyVectorsGiveAccurateQuaternions) {
  RandomRotations rr(2008u);
  for (const double length : {1e-8, 1e-12, 1e-100, 1e-300}) {
    for (int i = 0; i < 100; ++i) {
      const Vec3 v = rr.unitVector() * length;
      const Quat q = toQuat(RotationVector{v});
      ASSERT_TRUE(isFinite(q)) << length;
      ASSERT_NEAR(q.w, 1.0, 1e-15) << length;
      // Relative to |v|: the vector part must keep its digits, not merely be small.
      ASSERT_LT(maxAbsDiff(Vec3(q.x, q.y, q.z), 0.5 * v), 1e-15 * length) << length;
      ASSERT_LT(maxAbsDiff(toRotationVector(q).v, v), 1e-15 * length) << length;
    }
  }
}

TEST(RotationVector, QAndMinusQGiveTheSameVector) {
  RandomRotations rr(2009u);
  for (int i = 0; i < 10000; ++i) {
    const Quat q = rr.quat();
    ASSERT_LT(maxAbsDiff(toRotationVector(q).v, toRotationVector(Quat(-q.w, -q.x, -q.y, -q.z)).v), 1e-15);
  }
  // Half turns included: (0, a) and (0, -a) are one rotation.
  const Vec3 a = glm::normalize(Vec3(1, -2, 3)), b = -a;
  EXPECT_LT(maxAbsDiff(toRotationVector(Quat(0, a.x, a.y, a.z)).v, toRotationVector(Quat(0, b.x, b.y, b.z)).v), 1e-15);
}

// ---- convert.hpp: every pair of representations ----------------------------------------------

using Rotation = std::variant<Quat, Mat3, Mat4, AxisAngle, RotationVector, EulerAngles>;
constexpr std::array<const char*, 6> kRepresentations{"Quat", "Mat3", "Mat4", "AxisAngle", "RotationVector", "Euler"};

/// Any representation to the hub.
Quat quatOf(const Rotation& r) {
  return std::visit([](const auto& x) { return toQuat(x); }, r);
}

/// r converted to representation `to` (an index into kRepresentations), by convert.hpp's
/// overloads for r's own type; Euler angles in sequence seq.
Rotation convert(const Rotation& r, std::size_t to, EulerSequence seq) {
  return std::visit(
      [&](const auto& x) -> Rotation {
        switch (to) {
          case 0:
            return toQuat(x);
          case 1:
            return toMat3(x);
          case 2:
            return toMat4(x);
          case 3:
            return toAxisAngle(x);
          case 4:
            return toRotationVector(x);
          default:
            return toEuler(x, seq);
        }
      },
      r);
}

/// v rotated by r, each representation applied its own way (no conversion to a quaternion).
Vec3 applyDirectly(const Rotation& r, const Vec3& v) {
  struct Apply {
    const Vec3& v;
    Vec3 operator()(const Quat& q) const { return rotate(q, v); }
    Vec3 operator()(const Mat3& m) const { return m * v; }
    Vec3 operator()(const Mat4& m) const { return Vec3(m * Vec4(v, 1.0)); }
    Vec3 operator()(const AxisAngle& aa) const { return toMat3(aa) * v; }
    Vec3 operator()(const RotationVector& rv) const {  // the axis need not be unit
      return toMat3(AxisAngle{rv.v, glm::length(rv.v)}) * v;
    }
    Vec3 operator()(const EulerAngles& e) const { return toMat3(e) * v; }
  };
  return std::visit(Apply{v}, r);
}

/// Random rotations plus the special ones: identity, quarter and half turns.
std::vector<Quat> conversionSamples() {
  const double h = std::sqrt(0.5);
  std::vector<Quat> out{Quat(1, 0, 0, 0), Quat(0, 1, 0, 0), Quat(0, 0, 1, 0), Quat(0, 0, 0, 1),
                        Quat(h, h, 0, 0), Quat(h, 0, h, 0), Quat(h, 0, 0, h), Quat(0, 0.48, -0.6, 0.64)};
  RandomRotations rr(2014u);
  while (out.size() < 2000) out.push_back(rr.quat());
  return out;
}

// Tait-Bryan and proper Euler, extrinsic and intrinsic.
const std::array<EulerSequence, 4> kSequences{EulerSequence::parse("xyz"), EulerSequence::parse("ZYX"),
                                              EulerSequence::parse("zxz"), EulerSequence::parse("YXY")};

// Converting A -> B -> Quat gives the rotation of A -> Quat, for all 30 ordered pairs.
TEST(Convert, EveryPairOfRepresentationsAgrees) {
  const std::vector<Quat> samples = conversionSamples();
  for (std::size_t from = 0; from < kRepresentations.size(); ++from) {
    for (std::size_t to = 0; to < kRepresentations.size(); ++to) {
      if (from == to) continue;
      double worst = 0.0;
      for (std::size_t i = 0; i < samples.size(); ++i) {
        const EulerSequence seq = kSequences[i % kSequences.size()];
        const Rotation a = convert(Rotation{samples[i]}, from, seq);
        const Rotation b = convert(a, to, kSequences[(i / 2) % kSequences.size()]);
        ASSERT_EQ(b.index(), to);
        worst = std::max(worst, rotationDiff(quatOf(b), quatOf(a)));
      }
      EXPECT_LT(worst, 2e-15) << kRepresentations[from] << " -> " << kRepresentations[to];
    }
  }
}

// Anchors the pairs: each representation made from q, applied its own way, rotates like q.
TEST(Convert, EveryRepresentationRotatesLikeItsQuaternion) {
  const std::vector<Quat> samples = conversionSamples();
  RandomRotations rr(2015u);
  for (std::size_t to = 0; to < kRepresentations.size(); ++to) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const Vec3 v = rr.unitVector();
      const Rotation r = convert(Rotation{samples[i]}, to, kSequences[i % kSequences.size()]);
      ASSERT_LT(maxAbsDiff(applyDirectly(r, v), rotate(samples[i], v)), 4e-15)
          << kRepresentations[to] << " sample " << i;
    }
  }
}

}  // namespace axis_angle_test
