#pragma once
// Normals for point sets that come without them (a scan's x y z lines), for point-to-plane ICP:
// each point's normal is that of the plane fitted by least squares through its k nearest points
// (itself among them), the eigenvector of the smallest eigenvalue of their scatter matrix, as
// PCL's and Open3D's estimators do. Its sign is arbitrary: point-to-plane ICP squares (p - q)·n,
// so a normal and its opposite give the same step.

#include <cstddef>
#include <span>
#include <vector>

#include "align/nearest.hpp"
#include "math/types.hpp"

namespace orbit::align {

/// One unit normal a point, or the zero vector where its neighbourhood does not span a plane (all
/// on a line, or all one point), which point-to-plane ICP leaves out. `tree` is
/// NearestPoints(points); k in [3, NearestPoints::kMaxNeighbours]. Split over the threads.
std::vector<math::Vec3> estimateNormals(std::span<const math::Vec3> points, const NearestPoints& tree, std::size_t k);

}  // namespace orbit::align
