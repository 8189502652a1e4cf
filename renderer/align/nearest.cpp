#include "align/nearest.hpp"

#include <nanoflann.hpp>

namespace orbit::align {

/// nanoflann's dataset adaptor: the points, read where they are.
struct Cloud {
  std::span<const math::Vec3> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // let the tree compute it
  }
};

struct NearestPoints::Tree {
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::size_t>;
  Cloud cloud;
  Index index;
  explicit Tree(std::span<const math::Vec3> points)
      : cloud{points}, index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)) {
    index.buildIndex();
  }
};

NearestPoints::NearestPoints(std::span<const math::Vec3> points) : tree_(std::make_unique<Tree>(points)) {}
NearestPoints::~NearestPoints() = default;

NearestPoints::Hit NearestPoints::nearest(const math::Vec3& query) const {
  const double q[3] = {query.x, query.y, query.z};
  std::size_t index = 0;
  double distance2 = 0.0;
  nanoflann::KNNResultSet<double, std::size_t> result(1);
  result.init(&index, &distance2);
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  return {index, distance2};
}

}  // namespace orbit::align
