#pragma once
// Nearest neighbours among a fixed point set, for ICP's pairing (and the k nearest, for fitting
// normals, align/normals.hpp): nanoflann's k-d tree
// (Debian's libnanoflann-dev) over the points, built once; the points and queries in float (the
// pairs' distances are measured again in double by ICP). Queries go fastest in spatial order:
// spatialOrder() gives one (bench/align_notes.md).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "math/types.hpp"

namespace orbit::align {

class NearestPoints {
 public:
  /// Builds the tree over `points` (kept by reference: they must outlive this object).
  explicit NearestPoints(std::span<const math::Vec3> points);
  ~NearestPoints();
  NearestPoints(const NearestPoints&) = delete;
  NearestPoints& operator=(const NearestPoints&) = delete;

  std::size_t size() const;  ///< the number of points

  struct Hit {
    std::size_t index = 0;
    double distance2 = 0.0;  ///< squared distance
  };
  /// The point nearest `query` (ties: the tree's choice, the same every run), if one is within
  /// sqrt(limit2): else distance2 is +inf. The limit prunes the search.
  Hit nearest(const math::Vec3& query, double limit2 = std::numeric_limits<double>::infinity()) const;
  /// The indices of the k points nearest `query` (all of them if there are fewer, and fewer if
  /// some are so far that their squared distance overflows a float), nearest first, into `out`;
  /// k at most kMaxNeighbours.
  void nearestK(const math::Vec3& query, std::size_t k, std::vector<std::size_t>& out) const;
  static constexpr std::size_t kMaxNeighbours = 100;

  /// The nearest point of each query, visited in `order` (indices into queries; empty: as they
  /// come), split over the hardware's threads (the tree is read-only while they run): the same
  /// answers as one nearest() each.
  std::vector<Hit> nearest(std::span<const math::Vec3> queries, std::span<const std::uint32_t> order = {},
                           double limit2 = std::numeric_limits<double>::infinity()) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

/// The points' indices in Morton order (10 bits a coordinate over their bounding box): queries
/// that follow it walk the tree's nodes while they are still in cache.
std::vector<std::uint32_t> spatialOrder(std::span<const math::Vec3> points);

}  // namespace orbit::align
