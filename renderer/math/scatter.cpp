#include "math/scatter.hpp"

namespace orbit::math {

SymmetricEigen<3> scatterEigen(std::span<const Vec3> points, std::span<const double> weights, const Vec3& centre) {
  SquareMatrix<3> scatter{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 d = points[i] - centre;
    const double w = weights.empty() ? 1.0 : weights[i];
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) scatter[r][c] += w * d[r] * d[c];  // the solver reads the upper triangle
  }
  return symmetricEigen(scatter);
}

bool spansPlane(const SymmetricEigen<3>& scatter) {
  return scatter.values[0] > 0.0 && scatter.values[1] > 1e-10 * scatter.values[0];
}

}  // namespace orbit::math
