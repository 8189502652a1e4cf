#include "math/symmetric_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace orbit::math {

template <std::size_t N>
SymmetricEigen<N> symmetricEigen(const SquareMatrix<N>& input) {
  SquareMatrix<N> a{}, v{};
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) {
      a[i][j] = i <= j ? input[i][j] : input[j][i];
      v[i][j] = i == j ? 1.0 : 0.0;
    }
  for (int sweep = 0; sweep < 64; ++sweep) {
    double off = 0.0, diagonal = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      diagonal += a[i][i] * a[i][i];
      for (std::size_t j = i + 1; j < N; ++j) off += a[i][j] * a[i][j];
    }
    if (off == 0.0 || off < 1e-36 * diagonal) break;
    for (std::size_t p = 0; p < N; ++p)
      for (std::size_t q = p + 1; q < N; ++q) {
        if (std::abs(a[p][q]) <= 1e-18 * (std::abs(a[p][p]) + std::abs(a[q][q]))) {
          a[p][q] = a[q][p] = 0.0;  // below the rounding of the diagonal: already zero
          continue;
        }
        // The rotation by angle θ in the (p, q) plane that zeroes a[p][q]: t = tan θ, the
        // smaller root of t² + 2τt - 1 = 0 with τ = (a_qq - a_pp) / (2 a_pq).
        const double tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
        const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
        for (std::size_t k = 0; k < N; ++k) {  // columns p and q: A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (std::size_t k = 0; k < N; ++k) {  // rows p and q: Jᵀ (A J)
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        a[p][q] = a[q][p] = 0.0;
        for (std::size_t k = 0; k < N; ++k) {  // V J: the columns of V become the eigenvectors
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  std::array<std::size_t, N> order;
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&a](std::size_t x, std::size_t y) { return a[x][x] > a[y][y]; });
  SymmetricEigen<N> out;
  for (std::size_t k = 0; k < N; ++k) {
    out.values[k] = a[order[k]][order[k]];
    std::size_t largest = 0;
    for (std::size_t i = 0; i < N; ++i) {
      out.vectors[k][i] = v[i][order[k]];
      if (std::abs(out.vectors[k][i]) > std::abs(out.vectors[k][largest])) largest = i;
    }
    if (out.vectors[k][largest] < 0.0)
      for (double& x : out.vectors[k]) x = -x;
  }
  return out;
}

template SymmetricEigen<3> symmetricEigen<3>(const SquareMatrix<3>&);
template SymmetricEigen<4> symmetricEigen<4>(const SquareMatrix<4>&);
template SymmetricEigen<6> symmetricEigen<6>(const SquareMatrix<6>&);

}  // namespace orbit::math
