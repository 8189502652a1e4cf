#include "align/normals.hpp"

#include <stdexcept>

#include "align/parallel.hpp"
#include "math/scatter.hpp"

namespace orbit::align {
namespace {

/// The normal of the least-squares plane through `near`, or zero when they span no plane.
math::Vec3 fittedNormal(std::span<const math::Vec3> near) {
  math::Vec3 centre(0.0);
  for (const math::Vec3& p : near) centre += p;
  centre /= double(near.size());
  const math::SymmetricEigen<3> e = math::scatterEigen(near, {}, centre);
  if (!math::spansPlane(e)) return math::Vec3(0.0);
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
    thread_local std::vector<math::Vec3> near;
    tree.nearestK(points[i], k, neighbours);
    near.clear();
    for (const std::size_t j : neighbours) near.push_back(points[j]);
    normals[i] = fittedNormal(near);
  });
  return normals;
}

}  // namespace orbit::align
