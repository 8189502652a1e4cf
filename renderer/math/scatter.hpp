#pragma once
// The scatter of a point set about a centre, Σ w (p - c)(p - c)ᵀ, and what its eigenvalues say
// about the set's shape: spread in a volume, a plane (rank 3 or 2), or only along a line or at
// a point (rank 1 or 0). Horn's method needs two directions of spread in each set (a rotation
// about a line is undetermined); a fitted normal needs them in a neighbourhood.

#include <span>

#include "math/symmetric_eigen.hpp"
#include "math/types.hpp"

namespace orbit::math {

/// The eigen-decomposition of the scatter of `points` about `centre`, each weighted by `weights`
/// (empty: all 1). Largest eigenvalue first; the last eigenvector is the normal of the
/// least-squares plane through the points, when centre is their (weighted) mean.
SymmetricEigen<3> scatterEigen(std::span<const Vec3> points, std::span<const double> weights, const Vec3& centre);

/// Whether a scatter spreads in two directions at least: its second eigenvalue above 1e-10 of
/// its first. Rounding leaves a line's near 1e-17 of the first in double, and near 1e-14 for
/// points rounded to float; any plane a scan samples is far above 1e-10.
bool spansPlane(const SymmetricEigen<3>& scatter);

}  // namespace orbit::math
