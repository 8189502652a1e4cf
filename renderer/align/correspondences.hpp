#pragma once
// Correspondences between a source and a target point set, and the search that finds them: each
// source point, as posed, paired with its nearest target point. The pairs are then filtered
// (align/correspondence_filter.hpp) and a transform estimated from them
// (align/estimation.hpp); ICP (align/icp.hpp) repeats the three, and any other registration
// reuses them.
//
// The search chooses the pairs from the posed points (floats, whoever posed them); each pair's
// distance is measured again in double from the source transformed on the CPU, so that two
// posers whose floats differ in the last bit give the same distances whenever they pick the same
// neighbours.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "align/nearest.hpp"
#include "math/horn.hpp"
#include "math/types.hpp"

namespace orbit::align {

struct Correspondence {
  std::size_t source, target;  ///< indices into the two sets
  double distance2;            ///< squared, in double, from the source point transformed on the CPU
};
/// In the order of their source indices, each source index at most once.
using Correspondences = std::vector<Correspondence>;

/// `moved[i]` = `transform` applied to source[i] in double (a matrix product: a third of the
/// quaternion sandwich's work). `moved` is resized to the source's count.
void transformPoints(std::span<const math::Vec3> source, const math::Similarity& transform,
                     std::vector<math::Vec3>& moved);

/// The source's view of one search: the points as posed (floats) to query the tree with, in
/// `order` (spatialOrder() of the source, or empty), and the same points transformed in double.
struct PosedSource {
  std::span<const math::Vec3> posed, moved;
  std::span<const std::uint32_t> order;
};

/// Into `out` (cleared first): each source point whose nearest target point (`tree` is
/// NearestPoints(target)) lies within sqrt(limit2) of its posed self, with the pair's distance
/// measured from `moved`. The limit prunes the search only: the distances kept may lie a little
/// past it (floats against doubles), which filtering settles.
void searchCorrespondences(const NearestPoints& tree, std::span<const math::Vec3> target, const PosedSource& source,
                           double limit2, Correspondences& out);

/// The root mean square of the pairs' distances (0 for no pairs).
double distanceRmse(const Correspondences& pairs);

}  // namespace orbit::align
