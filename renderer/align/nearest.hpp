#pragma once
// Nearest neighbours among a fixed point set, for ICP's pairing: nanoflann's k-d tree
// (Debian's libnanoflann-dev) over the points, built once, queried in double.

#include <cstddef>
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

  struct Hit {
    std::size_t index = 0;
    double distance2 = 0.0;  ///< squared distance
  };
  /// The point nearest `query` (ties: the tree's choice, the same every run).
  Hit nearest(const math::Vec3& query) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace orbit::align
