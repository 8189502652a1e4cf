#pragma once
// Helpers shared by the rotation tests: seeded random rotations, distances between them, and
// the constants the tests keep writing.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "math/axis_angle.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"

namespace orbit::testing {

using math::Mat3;
using math::Quat;
using math::Vec3;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// The basis vectors.
inline const Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

/// A fixed-seed source of random rotations, so that a failure reproduces.
class RandomRotations {
 public:
  explicit RandomRotations(unsigned seed = 20261212u) : rng_(seed) {}

  /// A rotation drawn uniformly (Haar measure): a normalized 4D Gaussian sample.
  Quat quat() {
    std::normal_distribution<double> n;
    Quat q(n(rng_), n(rng_), n(rng_), n(rng_));
    return math::normalize(q);
  }
  /// A uniformly distributed unit vector.
  Vec3 unitVector() {
    std::normal_distribution<double> n;
    Vec3 v(n(rng_), n(rng_), n(rng_));
    return v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  }
  /// A uniformly distributed unit axis, then an angle uniform in [-2π, 2π), past a half turn
  /// either way: `const auto [a, t] = rr.axisAngle();`.
  math::AxisAngle axisAngle() {
    const Vec3 axis = unitVector();
    return {axis, uniform(-2 * math::kPi, 2 * math::kPi)};
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  std::mt19937_64& engine() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

/// A unit vector perpendicular to the unit vector a, built from a random direction.
inline Vec3 perpendicularTo(const Vec3& a, RandomRotations& rnd) {
  for (;;) {
    const Vec3 r = rnd.unitVector();
    const Vec3 p = r - (r.x * a.x + r.y * a.y + r.z * a.z) * a;
    const double n = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (n > 0.1) return p / n;
  }
}

/// A scale factor spread over twelve orders of magnitude.
inline double randomScale(RandomRotations& rnd) { return std::pow(10.0, rnd.uniform(-6.0, 6.0)); }

/// Largest absolute difference between two matrices' entries.
inline double maxAbsDiff(const Mat3& a, const Mat3& b) {
  double worst = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
  return worst;
}

/// Largest absolute difference between two quaternions taken as the same rotation (q ~ -q).
inline double rotationDiff(const Quat& a, const Quat& b) {
  const double s = math::dot(a, b) < 0.0 ? -1.0 : 1.0;
  return std::max({std::abs(a.w - s * b.w), std::abs(a.x - s * b.x), std::abs(a.y - s * b.y), std::abs(a.z - s * b.z)});
}

/// Largest absolute difference between two quaternions' components, sign included.
inline double componentDiff(const Quat& a, const Quat& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

/// Largest absolute component difference of two vectors.
inline double maxAbsDiff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

}  // namespace orbit::testing
