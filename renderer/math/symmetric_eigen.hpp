#pragma once
// Eigen-decomposition of small real symmetric matrices (3x3 scatter matrices, Horn's 4x4) by the
// cyclic Jacobi method: plane rotations that zero each off-diagonal entry in turn, sweep after
// sweep, until the off-diagonal part is below the rounding of the diagonal. Jacobi is slow for
// large matrices and the best there is for tiny ones: every eigenvalue to nearly full relative
// precision, eigenvectors orthonormal to rounding, no special cases for repeated eigenvalues.
// GLM has no eigensolver; this one is small enough to test completely (tests/unit).

#include <array>
#include <cstddef>

namespace orbit::math {

template <std::size_t N>
using SquareMatrix = std::array<std::array<double, N>, N>;  ///< [row][column]

template <std::size_t N>
struct SymmetricEigen {
  std::array<double, N> values{};  ///< largest first
  SquareMatrix<N> vectors{};       ///< vectors[k] is the unit eigenvector of values[k]
};

/// The eigenvalues and eigenvectors of the symmetric matrix `a` (only its upper triangle is
/// read). Each eigenvector's sign is chosen so that its largest-magnitude component is positive.
template <std::size_t N>
SymmetricEigen<N> symmetricEigen(const SquareMatrix<N>& a);

extern template SymmetricEigen<3> symmetricEigen<3>(const SquareMatrix<3>&);
extern template SymmetricEigen<4> symmetricEigen<4>(const SquareMatrix<4>&);
extern template SymmetricEigen<6> symmetricEigen<6>(const SquareMatrix<6>&);

}  // namespace orbit::math
