// Keyframed camera paths against flythrough_path.hpp: keys are hit exactly; slerp turns at a
// constant rate; squad is C1 through the keys where piecewise slerp is not, with even and
// uneven key times; Euler-angle lerp differs from slerp as the course notes warn (its path
// depends on the sequence) except for a turn about one axis; the short way is taken whatever
// the stored sign, the long way when asked; centripetal Catmull-Rom behaves on lines and
// repeated keys; bad input is refused.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "camera/flythrough_path.hpp"
#include "math/interpolation.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace orbit::camera {
namespace flythrough_path_test {

using math::Quat;
using math::Vec3;
using orbit::testing::maxAbsDiff;
using orbit::testing::rotationDiff;

constexpr double kTol = 1e-12;
const Vec3 kX{1.0, 0.0, 0.0}, kY{0.0, 1.0, 0.0}, kZ{0.0, 0.0, 1.0};

/// The rotation by `angle` about the unit `axis`, written out: <cos θ/2, a sin θ/2>.
Quat about(const Vec3& axis, double angle) {
  const Vec3 a = glm::normalize(axis);
  const double s = std::sin(angle / 2.0);
  return Quat(std::cos(angle / 2.0), a.x * s, a.y * s, a.z * s);
}

/// Intrinsic XYZ (a, b, c) = Rx(a) Ry(b) Rz(c), by docs/design.md, multiplied with glm's operator.
Quat intrinsicXYZ(double a, double b, double c) { return about(kX, a) * about(kY, b) * about(kZ, c); }

OrientationMethod method(const std::string& text) { return OrientationMethod::parse(text); }

Keyframe key(double t, const Vec3& p, const Quat& q, bool longWay = false) { return Keyframe{t, p, q, longWay}; }

/// Four keys with uneven times, turning by different amounts about different axes.
std::vector<Keyframe> unevenKeys() {
  return {key(0.0, {0.0, 0.0, 5.0}, about({0.2, 1.0, 0.1}, 0.3)),
          key(1.0, {3.0, 1.0, 4.0}, about({1.0, 2.0, 0.0}, 0.9)),
          key(3.0, {5.0, 0.5, -1.0}, about({0.0, 1.0, 1.0}, 1.7)),
          key(3.5, {1.0, -2.0, -4.0}, about({-1.0, 0.5, 1.0}, 2.4))};
}

/// The body angular velocity (radians per second, camera axes) from q(t) to q(t + h):
/// 2 log(q(t)* q(t + h)) / h.
Vec3 bodyVelocity(const FlythroughPath& path, double t, double h) {
  const Quat d = math::multiply(math::conjugate(path.orientationAt(t)), path.orientationAt(t + h));
  const Quat l = math::log(math::alignHemisphere(Quat(1.0, 0.0, 0.0, 0.0), d));
  return Vec3(l.x, l.y, l.z) * (2.0 / h);
}

/// Angles between consecutive samples of [t0, t1] taken at n equal time steps.
std::vector<double> stepAngles(const FlythroughPath& path, double t0, double t1, int n) {
  std::vector<double> out;
  Quat prev = path.orientationAt(t0);
  for (int i = 1; i <= n; ++i) {
    const Quat q = path.orientationAt(t0 + (t1 - t0) * i / n);
    out.push_back(math::angleBetween(prev, q));
    prev = q;
  }
  return out;
}

double sum(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s;
}

// ---- Keys --------------------------------------------------------------------------------

TEST(Flythrough, HitsEveryKeyExactly) {
  const std::vector<Keyframe> keys = unevenKeys();
  for (const char* m : {"slerp", "squad", "euler:XYZ"})
    for (PositionInterp p : {PositionInterp::Linear, PositionInterp::CatmullRom}) {
      const FlythroughPath path(keys, method(m), p);
      for (const Keyframe& k : keys) {
        const Pose pose = path.at(k.time);
        EXPECT_EQ(pose.position, k.position) << m << " at t = " << k.time;
        const Quat n = math::normalize(k.orientation);
        EXPECT_TRUE(pose.orientation == n || pose.orientation == -n) << m << " at t = " << k.time;
      }
    }
}

TEST(Flythrough, IsContinuousThroughEveryKey) {
  // Exact at a key is no use if the segments beside it start somewhere else.
  const std::vector<Keyframe> keys = unevenKeys();
  for (const char* m : {"slerp", "squad", "euler:XYZ", "euler:zyx"})
    for (PositionInterp p : {PositionInterp::Linear, PositionInterp::CatmullRom}) {
      const FlythroughPath path(keys, method(m), p);
      for (const Keyframe& k : keys)
        for (double dt : {-1e-9, 1e-9}) {
          const double t = std::clamp(k.time + dt, path.startTime(), path.endTime());
          EXPECT_LT(maxAbsDiff(path.at(t).position, k.position), 1e-7) << m << " near t = " << k.time;
          EXPECT_LT(rotationDiff(path.orientationAt(t), math::normalize(k.orientation)), 1e-7)
              << m << " near t = " << k.time;
        }
    }
}

TEST(Flythrough, ClampsTimeToThePath) {
  const std::vector<Keyframe> keys = unevenKeys();
  const FlythroughPath path(keys);
  EXPECT_EQ(path.startTime(), 0.0);
  EXPECT_EQ(path.endTime(), 3.5);
  EXPECT_EQ(path.at(-10.0).position, keys.front().position);
  EXPECT_EQ(path.at(1e9).position, keys.back().position);
  EXPECT_LT(rotationDiff(path.orientationAt(1e9), keys.back().orientation), 1e-15);
}

// ---- Slerp and squad ---------------------------------------------------------------------

TEST(FlythroughSlerp, TurnsAtAConstantRateWithinASegment) {
  const Quat q0 = about({0.3, 1.0, -0.2}, 0.4);
  const Quat q1 = about({1.0, -1.0, 2.0}, 2.5) * q0;
  const Quat q2 = about({0.0, 1.0, 0.0}, 0.8) * q1;
  const FlythroughPath path({key(0.0, {}, q0), key(1.0, {}, q1), key(3.0, {}, q2)}, method("slerp"));
  // 100 samples (99 equal steps) over each segment; the second lasts twice as long.
  for (const auto& [t0, t1, total] : {std::tuple{0.0, 1.0, 2.5}, std::tuple{1.0, 3.0, 0.8}}) {
    const std::vector<double> steps = stepAngles(path, t0, t1, 99);
    for (double s : steps) ASSERT_NEAR(s, total / 99.0, 1e-9);
    EXPECT_NEAR(sum(steps), total, 1e-9);
  }
}

/// Relative jump of the body angular velocity across the key at time tk.
/// Each side's velocity is extrapolated to the key from steps h and h/2 (Richardson), which
/// cancels the O(h) error of a one-sided difference: what is left is O(h²), so a jump well below
/// the tolerance is not an artefact of how fast the path bends near the key.
double velocityJump(const FlythroughPath& path, double tk) {
  const double h = 1e-4;
  const Vec3 before = 2.0 * bodyVelocity(path, tk - h / 2, h / 2) - bodyVelocity(path, tk - h, h);
  const Vec3 after = 2.0 * bodyVelocity(path, tk, h / 2) - bodyVelocity(path, tk, h);
  return glm::length(after - before) / glm::length(after);
}

TEST(FlythroughSquad, IsC1AtInteriorKeysWherePiecewiseSlerpIsNot) {
  orbit::testing::RandomRotations rnd(47u);
  for (const std::vector<double>& times :
       {std::vector<double>{0.0, 1.0, 2.0, 3.0}, std::vector<double>{0.0, 1.0, 3.0, 3.5},
        std::vector<double>{0.0, 0.2, 2.2, 2.5, 6.0}}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<Keyframe> keys;
      Quat q = rnd.quat();
      for (double t : times) {
        keys.push_back(key(t, {}, q));
        q = about(rnd.unitVector(), rnd.uniform(0.3, 1.5)) * q;
      }
      const FlythroughPath squad(keys, method("squad"));
      const FlythroughPath slerp(keys, method("slerp"));
      for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
        const double tk = keys[i].time;
        // The extrapolated differences leave O(h²) = 1e-8 of the path's bending; a kink is O(1).
        EXPECT_LT(velocityJump(squad, tk), 1e-4) << "squad, key " << i << " at t = " << tk;
        EXPECT_GT(velocityJump(slerp, tk), 1e-2) << "slerp, key " << i << " at t = " << tk;
      }
    }
  }
}

TEST(FlythroughSquad, StaysUnitAndIsSlerpForASingleSegment) {
  const FlythroughPath path(unevenKeys(), method("squad"));
  for (int i = 0; i <= 700; ++i) {
    const Quat q = path.orientationAt(3.5 * i / 700.0);
    ASSERT_NEAR(math::norm(q), 1.0, 1e-15);
  }
  // Squad with a single segment has no interior key: it is slerp.
  const std::vector<Keyframe> two{unevenKeys()[0], unevenKeys()[2]};
  const FlythroughPath s(two, method("squad")), l(two, method("slerp"));
  for (double t : {0.3, 1.5, 2.9}) EXPECT_LT(rotationDiff(s.orientationAt(t), l.orientationAt(t)), 1e-12);
}

// ---- Euler-angle lerp (course notes, "Interpolating Euler Angles") ------------------------

TEST(FlythroughEuler, LerpsTheAnglesOfTheNamedSequence) {
  const Quat a = intrinsicXYZ(0.1, 0.2, 0.3), b = intrinsicXYZ(1.2, 0.8, -1.0);
  const FlythroughPath euler({key(0.0, {}, a), key(2.0, {}, b)}, method("euler:XYZ"));
  for (double u : {0.25, 0.5, 0.75}) {
    const Quat expected = intrinsicXYZ(0.1 + u * 1.1, 0.2 + u * 0.6, 0.3 - u * 1.3);
    EXPECT_LT(rotationDiff(euler.orientationAt(2.0 * u), expected), kTol) << u;
  }
}

TEST(FlythroughEuler, DiffersFromSlerpAndDependsOnTheSequence) {
  const Quat a = intrinsicXYZ(0.1, 0.2, 0.3), b = intrinsicXYZ(1.2, 0.8, -1.0);
  const std::vector<Keyframe> keys{key(0.0, {}, a), key(2.0, {}, b)};
  const Quat slerpMid = glm::normalize(a + (math::dot(a, b) < 0.0 ? -b : b));  // on the great arc
  const FlythroughPath slerp(keys, method("slerp"));
  ASSERT_LT(rotationDiff(slerp.orientationAt(1.0), slerpMid), kTol);

  const Quat xyzMid = FlythroughPath(keys, method("euler:XYZ")).orientationAt(1.0);
  EXPECT_GT(math::angleBetween(xyzMid, slerpMid), 1e-2);
  // "A different path depending on which of the 12 schemes you choose": extrinsic xyz and zyx.
  const FlythroughPath ext(keys, method("euler:xyz")), extZyx(keys, method("euler:zyx"));
  EXPECT_GT(math::angleBetween(ext.orientationAt(1.0), extZyx.orientationAt(1.0)), 1e-2);
  EXPECT_GT(math::angleBetween(ext.orientationAt(1.0), slerpMid), 1e-2);
  // Extrinsic xyz (a, b, c) = Rz(c) Ry(b) Rx(a) is intrinsic ZYX (c, b, a): the same angles in
  // reverse, so the very same path. What matters is the parametrization, not the name.
  const FlythroughPath intZYX(keys, method("euler:ZYX"));
  for (double t : {0.2, 1.0, 1.7}) EXPECT_LT(rotationDiff(ext.orientationAt(t), intZYX.orientationAt(t)), kTol);
}

TEST(FlythroughEuler, AgreesWithSlerpWhenOnlyOneAngleChanges) {
  // Rx(a) Ry(b) Rz(c + tΔ) = q0 · Rz(tΔ), and likewise for the other two angles: one turn at a
  // constant rate about a fixed axis, which is slerp's great arc (for |Δ| < π).
  const double base[3] = {0.3, 0.4, 0.5};
  for (int i = 0; i < 3; ++i)
    for (const char* seq : {"euler:XYZ", "euler:zyx"}) {
      double other[3] = {base[0], base[1], base[2]};
      other[i] += i == 1 ? -1.3 : 2.1;  // the middle angle stays inside [-π/2, π/2]
      const math::EulerSequence s = math::EulerSequence::parse(std::string(seq).substr(6));
      const Quat a = math::toQuat(math::EulerAngles{s, {base[0], base[1], base[2]}});
      const Quat b = math::toQuat(math::EulerAngles{s, {other[0], other[1], other[2]}});
      const std::vector<Keyframe> keys{key(0.0, {}, a), key(1.0, {}, b)};
      const FlythroughPath euler(keys, method(seq)), slerp(keys, method("slerp"));
      for (double t : {0.1, 0.5, 0.77})
        EXPECT_LT(rotationDiff(euler.orientationAt(t), slerp.orientationAt(t)), kTol) << seq << " angle " << i;
    }
}

// ---- Hemispheres -------------------------------------------------------------------------

TEST(FlythroughHemisphere, TakesTheShortWayWhateverTheStoredSign) {
  // Key 2 is stored as -q: the same rotation, 1.2 rad on from key 1, but on the far hemisphere.
  const std::vector<Keyframe> keys{key(0.0, {}, Quat(1.0, 0.0, 0.0, 0.0)), key(1.0, {}, about(kY, 1.2)),
                                   key(2.0, {}, -about(kY, 2.4))};
  ASSERT_LT(math::dot(keys[1].orientation, keys[2].orientation), 0.0);
  for (const char* m : {"slerp", "squad"}) {
    const FlythroughPath path(keys, method(m));
    EXPECT_GE(math::dot(path.keys()[1].orientation, path.keys()[2].orientation), 0.0) << m;
    const std::vector<double> steps = stepAngles(path, 0.0, 2.0, 400);
    EXPECT_LT(*std::max_element(steps.begin(), steps.end()), 2.4 / 400.0 * 1.01) << m;
    EXPECT_NEAR(sum(steps), 2.4, 1e-9) << m;
  }
}

TEST(FlythroughHemisphere, LongWayTurnsThroughMoreThanAHalfTurn) {
  const std::vector<Keyframe> keys{key(0.0, {}, Quat(1.0, 0.0, 0.0, 0.0)), key(1.0, {}, about(kY, 1.2)),
                                   key(2.0, {}, about(kY, 2.4), true)};
  const FlythroughPath path(keys, method("slerp"));
  EXPECT_LT(math::dot(path.keys()[1].orientation, path.keys()[2].orientation), 0.0);
  EXPECT_NEAR(sum(stepAngles(path, 0.0, 1.0, 200)), 1.2, 1e-9);  // the segment before is untouched
  const std::vector<double> steps = stepAngles(path, 1.0, 2.0, 2000);
  EXPECT_GT(sum(steps), math::kPi);
  EXPECT_NEAR(sum(steps), 2.0 * math::kPi - 1.2, 1e-9);                           // the other way round the same axis
  for (double s : steps) ASSERT_NEAR(s, (2.0 * math::kPi - 1.2) / 2000.0, 1e-9);  // still at a constant rate
  EXPECT_LT(rotationDiff(path.orientationAt(2.0), about(kY, 2.4)), 1e-15);
  // The way round is the other one: half way it is 1.2 + (2π - 1.2)/2 = π + 0.6 back, not 1.8 on.
  EXPECT_LT(rotationDiff(path.orientationAt(1.5), about(kY, 1.2 - (math::kPi - 0.6))), 1e-12);
}

// flythrough_path.hpp promises the long way for squad too ("slerp and squad follow the arc
// between the quaternions as stored"), but squad's control point at key 1 sits on the side of
// the incoming motion, so the inner arc s1 -> s2 is more than π long in 4D and slerp takes the
// other way round: the segment turns about 2.1 rad the short way, with a sign flip half way.
// Disabled until squad handles long-way segments; run with --gtest_also_run_disabled_tests.
// Squad slerps a segment that ends at a long_way key (its inner arc cannot follow such a turn).
TEST(FlythroughHemisphere, SquadLongWayTurnsThroughMoreThanAHalfTurn) {
  const std::vector<Keyframe> keys{key(0.0, {}, Quat(1.0, 0.0, 0.0, 0.0)), key(1.0, {}, about(kY, 1.2)),
                                   key(2.0, {}, about(kY, 2.4), true)};
  const FlythroughPath path(keys, method("squad"));
  const std::vector<double> steps = stepAngles(path, 1.0, 2.0, 2000);
  EXPECT_GT(sum(steps), math::kPi);
  EXPECT_LT(*std::max_element(steps.begin(), steps.end()), 0.01);
  EXPECT_LT(rotationDiff(path.orientationAt(2.0), about(kY, 2.4)), 1e-15);
}

TEST(FlythroughHemisphere, EulerLerpIgnoresLongWay) {
  // Keys in general position: no extracted angle sits on the ±π seam, where q and -q could come
  // out as π and -π.
  std::vector<Keyframe> keys{key(0.0, {}, intrinsicXYZ(0.1, 0.2, 0.3)), key(1.0, {}, intrinsicXYZ(0.5, -0.3, 0.9)),
                             key(2.0, {}, intrinsicXYZ(1.0, 0.4, 1.5), true)};
  const FlythroughPath withLong(keys, method("euler:XYZ"));
  keys[2].longWay = false;
  const FlythroughPath without(keys, method("euler:XYZ"));
  for (double t : {0.5, 1.3, 1.8}) EXPECT_LT(rotationDiff(withLong.orientationAt(t), without.orientationAt(t)), 1e-14);
}

// ---- Positions ---------------------------------------------------------------------------

/// Non-uniform Catmull-Rom on [p1, p2] in its cubic Hermite form (knots t0..t3), an independent
/// route to the same curve as Barry and Goldman's pyramid: tangents
/// m1 = (p1 - p0)/(t1 - t0) - (p2 - p0)/(t2 - t0) + (p2 - p1)/(t2 - t1), m2 likewise.
Vec3 hermiteCatmullRom(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3, double alpha, double u) {
  const double t0 = 0.0;
  const double t1 = t0 + std::pow(glm::length(p1 - p0), alpha);
  const double t2 = t1 + std::pow(glm::length(p2 - p1), alpha);
  const double t3 = t2 + std::pow(glm::length(p3 - p2), alpha);
  const Vec3 m1 = (p1 - p0) / (t1 - t0) - (p2 - p0) / (t2 - t0) + (p2 - p1) / (t2 - t1);
  const Vec3 m2 = (p2 - p1) / (t2 - t1) - (p3 - p1) / (t3 - t1) + (p3 - p2) / (t3 - t2);
  const double h = t2 - t1, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p1 + (u3 - 2 * u2 + u) * h * m1 + (-2 * u3 + 3 * u2) * p2 + (u3 - u2) * h * m2;
}

TEST(FlythroughCatmullRom, IsCentripetalWithMirroredEnds) {
  const std::vector<Keyframe> keys = unevenKeys();
  const FlythroughPath path(keys, {}, PositionInterp::CatmullRom);
  const auto p = [&](std::size_t i) { return keys[i].position; };
  for (double u : {0.1, 0.35, 0.5, 0.8}) {
    // Interior segment 1 -> 2 (t from 1 to 3), then the ends with their phantom neighbours.
    EXPECT_LT(maxAbsDiff(path.at(1.0 + 2.0 * u).position, hermiteCatmullRom(p(0), p(1), p(2), p(3), 0.5, u)), 1e-12);
    EXPECT_LT(maxAbsDiff(path.at(u).position, hermiteCatmullRom(2.0 * p(0) - p(1), p(0), p(1), p(2), 0.5, u)), 1e-12);
    EXPECT_LT(
        maxAbsDiff(path.at(3.0 + 0.5 * u).position, hermiteCatmullRom(p(1), p(2), p(3), 2.0 * p(3) - p(2), 0.5, u)),
        1e-12);
    // Uniform knots (alpha = 0) are another curve: the check can tell alpha apart.
    EXPECT_GT(maxAbsDiff(path.at(1.0 + 2.0 * u).position, hermiteCatmullRom(p(0), p(1), p(2), p(3), 0.0, u)), 1e-3);
  }
}

TEST(FlythroughCatmullRom, EvenlySpacedCollinearKeysMoveAlongTheLineAtConstantSpeed) {
  const Vec3 p{1.0, -2.0, 0.5}, d{0.7, 0.2, -1.1};
  std::vector<Keyframe> keys;
  for (int i = 0; i < 5; ++i) keys.push_back(key(i, p + d * double(i), Quat(1.0, 0.0, 0.0, 0.0)));
  const FlythroughPath path(keys, {}, PositionInterp::CatmullRom);
  // Equal spacing makes every knot interval equal: uniform Catmull-Rom, which reproduces
  // straight lines, with the mirrored end points on the same line.
  for (int i = 0; i <= 400; ++i) {
    const double t = 4.0 * i / 400.0;
    ASSERT_LT(maxAbsDiff(path.at(t).position, p + d * t), 1e-12) << t;
  }
}

TEST(FlythroughCatmullRom, UnevenlySpacedCollinearKeysStayOnTheLine) {
  const Vec3 p{1.0, -2.0, 0.5}, d = glm::normalize(Vec3(0.7, 0.2, -1.1));
  std::vector<Keyframe> keys;
  for (double s : {0.0, 1.0, 5.0, 5.5, 9.0})
    keys.push_back(key(0.8 * static_cast<double>(keys.size()), p + d * s, Quat(1, 0, 0, 0)));
  const FlythroughPath path(keys, {}, PositionInterp::CatmullRom);
  for (int i = 0; i <= 400; ++i) {
    const Vec3 x = path.at(path.endTime() * i / 400.0).position;
    ASSERT_LT(glm::length(glm::cross(x - p, d)), 1e-12);
  }
}

TEST(FlythroughCatmullRom, TangentDirectionIsContinuousAtTheKeys) {
  // Centripetal Catmull-Rom has no corners at its keys: the tangents on either side of a key
  // point the same way (their lengths differ with the segments' durations).
  const FlythroughPath path(unevenKeys(), {}, PositionInterp::CatmullRom);
  const double h = 1e-6;
  for (double tk : {1.0, 3.0}) {
    const Vec3 before = glm::normalize(path.at(tk).position - path.at(tk - h).position);
    const Vec3 after = glm::normalize(path.at(tk + h).position - path.at(tk).position);
    EXPECT_GT(glm::dot(before, after), 1.0 - 1e-8) << tk;
  }
  // Linear interpolation does have corners there: the check can tell.
  const FlythroughPath linear(unevenKeys(), {}, PositionInterp::Linear);
  const Vec3 before = glm::normalize(linear.at(1.0).position - linear.at(1.0 - h).position);
  const Vec3 after = glm::normalize(linear.at(1.0 + h).position - linear.at(1.0).position);
  EXPECT_LT(glm::dot(before, after), 0.99);
}

TEST(FlythroughCatmullRom, CoincidentKeysGiveNoNaN) {
  const Vec3 a{1.0, 2.0, 3.0}, b{4.0, 0.0, -1.0}, c{0.0, -3.0, 2.0};
  const Quat id(1.0, 0.0, 0.0, 0.0);
  const FlythroughPath path(
      {key(0.0, a, id), key(1.0, a, id), key(2.0, b, id), key(3.0, b, id), key(4.0, c, id), key(5.0, c, id)}, {},
      PositionInterp::CatmullRom);
  for (int i = 0; i <= 1000; ++i) {
    const double t = 5.0 * i / 1000.0;
    const Vec3 x = path.at(t).position;
    ASSERT_TRUE(std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z)) << t;
    // A segment between two equal keys stands still.
    if (t <= 1.0) {
      ASSERT_EQ(x, a) << t;
    }
    if (t >= 2.0 && t <= 3.0) {
      ASSERT_EQ(x, b) << t;
    }
    if (t >= 4.0) {
      ASSERT_EQ(x, c) << t;
    }
  }
  // All keys in one place: the camera stays there.
  const FlythroughPath still({key(0.0, a, id), key(1.0, a, id), key(2.0, a, id)}, {}, PositionInterp::CatmullRom);
  for (double t : {0.3, 1.0, 1.6}) EXPECT_EQ(still.at(t).position, a);
}

TEST(FlythroughLinear, MovesAtAConstantRateWithinASegment) {
  const FlythroughPath path(unevenKeys(), {}, PositionInterp::Linear);
  const std::vector<Keyframe> keys = unevenKeys();
  for (double u : {0.25, 0.5, 0.9})
    EXPECT_LT(maxAbsDiff(path.at(1.0 + 2.0 * u).position, keys[1].position + (keys[2].position - keys[1].position) * u),
              kTol);
}

// ---- Bad input and parsing ---------------------------------------------------------------

TEST(Flythrough, RefusesBadKeys) {
  const Quat id(1.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(FlythroughPath({}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id)}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(0.0, {}, id)}), InputError);  // equal times
  EXPECT_THROW(FlythroughPath({key(1.0, {}, id), key(0.5, {}, id)}), InputError);  // going back
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(2.0, {}, id), key(1.0, {}, id)}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(std::nan(""), {}, id)}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(1.0, {}, Quat(0.0, 0.0, 0.0, 0.0))}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, Quat(0.0, 0.0, 0.0, 0.0)), key(1.0, {}, id)}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(1.0, {}, Quat(std::nan(""), 0.0, 0.0, 0.0))}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {}, id), key(1.0, {0.0, std::nan(""), 0.0}, id)}), InputError);
  EXPECT_THROW(FlythroughPath({key(0.0, {std::numeric_limits<double>::infinity(), 0.0, 0.0}, id), key(1.0, {}, id)}),
               InputError);
  // The message names the key.
  try {
    FlythroughPath({key(0.0, {}, id), key(1.0, {}, id), key(2.0, {}, Quat(0.0, 0.0, 0.0, 0.0))});
    ADD_FAILURE() << "a zero quaternion was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("key 2"), std::string::npos) << e.what();
  }
  // Keys that need normalizing are fine.
  const FlythroughPath scaled({key(0.0, {}, Quat(2.0, 0.0, 0.0, 0.0)), key(1.0, {}, Quat(0.0, 0.0, 3.0, 0.0))});
  EXPECT_NEAR(math::norm(scaled.orientationAt(0.5)), 1.0, 1e-15);
}

TEST(Flythrough, ParsesInterpolationNames) {
  EXPECT_EQ(OrientationMethod::parse("slerp").kind, OrientationInterp::Slerp);
  EXPECT_EQ(OrientationMethod::parse("squad").kind, OrientationInterp::Squad);
  const OrientationMethod zyx = OrientationMethod::parse("euler:ZYX");
  EXPECT_EQ(zyx.kind, OrientationInterp::EulerLerp);
  EXPECT_TRUE(zyx.sequence.intrinsic);
  EXPECT_EQ(zyx.sequence.axes, (std::array<math::Axis, 3>{math::Axis::Z, math::Axis::Y, math::Axis::X}));
  const OrientationMethod xyx = OrientationMethod::parse("euler:xyx");
  EXPECT_EQ(xyx.kind, OrientationInterp::EulerLerp);
  EXPECT_FALSE(xyx.sequence.intrinsic);
  EXPECT_EQ(xyx.sequence.name(), "xyx");
  for (const char* bad :
       {"", "Slerp", "SQUAD", "lerp", "euler", "euler:", "euler:xyy", "euler:abc", "euler:XYZW", " slerp", "slerp "})
    EXPECT_THROW(OrientationMethod::parse(bad), InputError) << "'" << bad << "'";

  EXPECT_EQ(parsePositionInterp("linear"), PositionInterp::Linear);
  EXPECT_EQ(parsePositionInterp("catmull-rom"), PositionInterp::CatmullRom);
  for (const char* bad : {"", "Linear", "catmull_rom", "catmullrom", "cubic"})
    EXPECT_THROW(parsePositionInterp(bad), InputError) << "'" << bad << "'";
}

}  // namespace flythrough_path_test
}  // namespace orbit::camera
