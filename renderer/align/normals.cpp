#include "align/normals.hpp"

#include <stdexcept>

#include "align/parallel.hpp"
#include "math/symmetric_eigen.hpp"

namespace orbit::align {
namespace {

/// The normal of the plane through `points[neighbours]`, or zero when they span no plane.
math::Vec3 fittedNormal(std::span<const math::Vec3> points, const std::vector<std::size_t>& neighbours) {
  math::Vec3 centre(0.0);
  for (const std::size_t j : neighbours) centre += points[j];
  centre /= double(neighbours.size());
  math::SquareMatrix<3> scatter{};
  for (const std::size_t j : neighbours) {
    const math::Vec3 d = points[j] - centre;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) scatter[r][c] += d[r] * d[c];
  }
  const math::SymmetricEigen<3> e = math::symmetricEigen(scatter);
  // A plane needs two directions of spread; below a trillionth of the first, the second is rounding.
  if (!(e.values[1] > 1e-12 * e.values[0])) return math::Vec3(0.0);
  return {e.vectors[2][0], e.vectors[2][1], e.vectors[2][2]};
}

}  // namespace

std::vector<math::Vec3> estimateNormals(std::span<const math::Vec3> points, const NearestPoints& tree, std::size_t k) {
  if (k < 3 || k > NearestPoints::kMaxNeighbours)
    throw std::invalid_argument("estimateNormals: k must be in [3, kMaxNeighbours]");
  if (tree.size() != points.size()) throw std::invalid_argument("estimateNormals: the tree is not of these points");
  std::vector<math::Vec3> normals(points.size());
  inParallelBlocks(points.size(), [&](std::size_t i) {
    thread_local std::vector<std::size_t> neighbours;
    tree.nearestK(points[i], k, neighbours);
    normals[i] = fittedNormal(points, neighbours);
  });
  return normals;
}

}  // namespace orbit::align
