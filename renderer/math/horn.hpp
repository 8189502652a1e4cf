#pragma once
// Absolute orientation: the rotation (and translation, and optionally a uniform scale) that best
// maps paired source points onto target points in the least-squares sense, target ≈ s·R·p + t,
// by Horn's closed form with unit quaternions (B. K. P. Horn, "Closed-form solution of absolute
// orientation using unit quaternions", JOSA A 4(4), 1987):
//   - the weighted centroids of both sets are removed;
//   - S = Σ w (a - ā)(b - b̄)ᵀ, the cross-covariance of the centred points;
//   - the rotation's quaternion (w, x, y, z) is the unit eigenvector of the largest eigenvalue
//     of Horn's symmetric 4x4 matrix N(S), from math/symmetric_eigen.hpp;
//   - the scale, when asked for, is Umeyama's least-squares one, λ_max / Σ w |a - ā|² (the
//     scale that minimizes Σ w |b - (sRa + t)|²);
//   - t = b̄ - s R ā.
// A quaternion is always a proper rotation: a configuration whose best orthogonal fit would be a
// reflection (a mirrored target) still gets the best rotation, det +1. Coplanar points are exact;
// collinear ones (the centred scatter's second eigenvalue at most 1e-10 of its first), or fewer
// than three distinct points, leave the rotation about their line undetermined and are refused.

#include <span>
#include <string>

#include "math/types.hpp"

namespace orbit::math {

/// p ↦ s·R·p + t.
struct Similarity {
  Quat rotation{1.0, 0.0, 0.0, 0.0};  ///< unit
  Vec3 translation{0.0};
  double scale = 1.0;
};

/// s·R·p + t.
Vec3 apply(const Similarity& x, const Vec3& p);
/// a after b: p ↦ a(b(p)).
Similarity compose(const Similarity& a, const Similarity& b);

struct HornOptions {
  bool scale = false;  ///< solve for a uniform scale too (else s = 1)
};

/// The similarity that maps source[i] onto target[i]. `weights` (empty: all 1) must be finite and
/// non-negative with a positive sum. Throws InputError, one line: different counts, non-finite
/// coordinates, bad weights, or points (of either set) that are collinear or fewer than three
/// distinct ones.
Similarity horn(std::span<const Vec3> source, std::span<const Vec3> target, std::span<const double> weights = {},
                const HornOptions& options = {});

}  // namespace orbit::math
