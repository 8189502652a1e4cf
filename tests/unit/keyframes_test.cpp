// glTF 2.0 keyframe sampling (math/keyframes.hpp) against the specification's appendix on
// interpolation, whose formulas are written out again, independently, in
// tests/support/spec_interpolation.hpp: STEP, LINEAR (lerp for
// vectors, the appendix's slerp with its sign rule for rotations) and CUBICSPLINE (the Hermite
// basis with tangents scaled by the key interval, rotations normalized), for translation- and
// scale-like vectors and rotations, at many times inside and outside the keys, with uneven key
// intervals, keys of opposite sign, keys 180° apart; all to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "math/keyframes.hpp"
#include "spec_interpolation.hpp"

namespace {

using orbit::InputError;
using orbit::math::Interpolation;
using orbit::math::Quat;
using orbit::math::QuatTrack;
using orbit::math::Vec3;
using orbit::math::Vec3Track;

constexpr double kTolerance = 1e-12;

using orbit::testing::specRotation;
using orbit::testing::specVector;

// ---- Tracks ------------------------------------------------------------------------------------

const std::vector<double> kUneven = {-0.5, 0.0, 0.1, 1.6, 2.0};  // intervals 0.5, 0.1, 1.5, 0.4

/// Times from before the first key to past the last, every key time itself included.
std::vector<double> sampleTimes() {
  std::vector<double> t = kUneven;
  for (double x = -1.3; x <= 2.9; x += 0.0137) t.push_back(x);
  return t;
}

Quat axisAngle(double deg, Vec3 axis) { return glm::angleAxis(glm::radians(deg), glm::normalize(axis)); }

/// Rotation keys with every awkward neighbour: opposite signs (the short path needs the flip),
/// 180° apart (a dot product of zero), nearly equal, and a large turn.
std::vector<Quat> rotationKeys() {
  const Quat a = axisAngle(30, {0, 1, 0});
  return {a, -axisAngle(100, {0, 1, 0.2}), axisAngle(100, {0, 1, 0.2}) * axisAngle(180, {1, 0, 0}),
          axisAngle(100.0001, {0, 1, 0.2}) * axisAngle(180, {1, 0, 0}), -axisAngle(-150, {1, 2, 3})};
}

template <typename V>
std::vector<V> withTangents(const std::vector<V>& keys, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-2, 2);
  std::vector<V> out;
  for (const V& k : keys) {
    V in = k, outTangent = k;
    if constexpr (std::is_same_v<V, Quat>) {
      in = Quat(d(rng), d(rng), d(rng), d(rng));
      outTangent = Quat(d(rng), d(rng), d(rng), d(rng));
    } else {
      in = V(d(rng), d(rng), d(rng));
      outTangent = V(d(rng), d(rng), d(rng));
    }
    out.insert(out.end(), {in, k, outTangent});
  }
  return out;
}

double distance(const Vec3& a, const Vec3& b) { return glm::length(a - b); }
/// Rotations compared as quaternions, sign included: the sampler must pick the same sign.
double distance(const Quat& a, const Quat& b) {
  return std::sqrt((a.w - b.w) * (a.w - b.w) + (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

TEST(Keyframes, VectorTracksFollowTheSpecificationInEveryInterpolation) {
  std::mt19937_64 rng(15);
  const std::vector<Vec3> keys = {{0, 0, 0}, {1, -2, 3}, {1.5, -2, 2.5}, {-4, 0.25, 8}, {2, 2, 2}};
  for (const Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
    Vec3Track track{interpolation, kUneven, keys};
    if (interpolation == Interpolation::CubicSpline) track.values = withTangents(keys, rng);
    orbit::math::checkTrack(track, "translation");
    for (const double t : sampleTimes())
      ASSERT_LT(distance(orbit::math::sample(track, t), specVector(track, t)), kTolerance)
          << "interpolation " << int(interpolation) << " at t = " << t;
  }
}

TEST(Keyframes, ScaleTracksAreVectorTracks) {
  // Scale keys are plain vectors too: interpolated linearly, not multiplicatively (the spec).
  const Vec3Track track{Interpolation::Linear, {0, 1}, {{1, 1, 1}, {4, 0.25, 2}}};
  orbit::math::checkTrack(track, "scale");
  EXPECT_LT(distance(orbit::math::sample(track, 0.5), Vec3(2.5, 0.625, 1.5)), kTolerance);
}

TEST(Keyframes, RotationTracksFollowTheSpecificationWithTheShortPathAndUnitCubics) {
  std::mt19937_64 rng(16);
  for (const Interpolation interpolation : {Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline}) {
    QuatTrack track{interpolation, kUneven, rotationKeys()};
    if (interpolation == Interpolation::CubicSpline) track.values = withTangents(rotationKeys(), rng);
    orbit::math::checkTrack(track, "rotation");
    for (const double t : sampleTimes()) {
      const Quat q = orbit::math::sample(track, t);
      ASSERT_LT(distance(q, specRotation(track, t)), kTolerance)
          << "interpolation " << int(interpolation) << " at t = " << t;
      ASSERT_NEAR(std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z), 1.0, kTolerance);
    }
  }
}

TEST(Keyframes, LinearRotationBetweenOppositeSignsTakesTheShortWay) {
  // 30° and -(100°) about +Y: the same rotations as 30° and 100°. Halfway is 65°, not the long
  // way round (which passes 245°).
  const QuatTrack track{Interpolation::Linear, {0, 1}, {axisAngle(30, {0, 1, 0}), -axisAngle(100, {0, 1, 0})}};
  const Quat half = orbit::math::sample(track, 0.5);
  EXPECT_NEAR(glm::degrees(2 * std::acos(std::abs(half.w))), 65.0, 1e-9);
  EXPECT_NEAR(std::abs(half.y), std::sin(glm::radians(32.5)), 1e-12);
}

TEST(Keyframes, BadTracksAreRefusedWithTheirName) {
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::Linear, {}, {}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::Linear, {0, 0}, {{}, {}}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::Linear, {1, 0}, {{}, {}}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::Linear, {0, NAN}, {{}, {}}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::CubicSpline, {0, 1}, {{}, {}}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(Vec3Track{Interpolation::Step, {0}, {Vec3(INFINITY, 0, 0)}}, "t"), InputError);
  EXPECT_THROW(orbit::math::checkTrack(QuatTrack{Interpolation::Step, {0}, {Quat(0, 0, 0, 0)}}, "r"), InputError);
  EXPECT_THROW(orbit::math::parseInterpolation("linear"), InputError);
  // A time that is not a number gets the first value, never a read past the keys.
  const Vec3Track steps{Interpolation::Step, {0, 1}, {{1, 2, 3}, {4, 5, 6}}};
  EXPECT_EQ(orbit::math::sample(steps, NAN), Vec3(1, 2, 3));
  EXPECT_EQ(orbit::math::sample(steps, INFINITY), Vec3(4, 5, 6));
  EXPECT_EQ(orbit::math::parseInterpolation("CUBICSPLINE"), Interpolation::CubicSpline);
  try {
    orbit::math::checkTrack(Vec3Track{Interpolation::Linear, {0, 1, 1}, {{}, {}, {}}}, "animations[2].channels[0]");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("animations[2].channels[0]: ", 0), 0u) << e.what();
  }
}

}  // namespace
