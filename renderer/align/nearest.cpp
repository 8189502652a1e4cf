#include "align/nearest.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <glm/vec3.hpp>
#include <nanoflann.hpp>

#include "align/parallel.hpp"

namespace orbit::align {
namespace {

/// nanoflann's dataset adaptor: the points in float (half the memory a query walks through, and
/// the pairs' distances are measured again in double by ICP).
struct Cloud {
  std::vector<glm::vec3> points;
  std::size_t kdtree_get_point_count() const { return points.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][int(dim)]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;  // let the tree compute it
  }
};

/// 10 bits of each coordinate, interleaved: nearby points get nearby codes.
std::uint32_t morton(const math::Vec3& p, const math::Vec3& lo, const math::Vec3& scale) {
  const auto spread = [](std::uint32_t v) {
    v = (v | (v << 16)) & 0x030000FF;
    v = (v | (v << 8)) & 0x0300F00F;
    v = (v | (v << 4)) & 0x030C30C3;
    v = (v | (v << 2)) & 0x09249249;
    return v;
  };
  std::uint32_t c[3];
  for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint32_t>(std::clamp((p[k] - lo[k]) * scale[k], 0.0, 1023.0));
  return spread(c[0]) | (spread(c[1]) << 1) | (spread(c[2]) << 2);
}

/// nanoflann's result set for one neighbour within a limit: branches farther than the best so
/// far, or than the limit before anything is found, are never visited.
struct NearestWithin {
  float best;
  std::size_t index = 0;
  bool found = false;
  std::size_t size() const { return found ? 1 : 0; }
  bool full() const { return true; }  // worstDist() is always meaningful
  bool addPoint(float distance2, std::size_t i) {
    if (distance2 < best) best = distance2, index = i, found = true;
    return true;
  }
  float worstDist() const { return best; }
};

}  // namespace

struct NearestPoints::Tree {
  using Index =
      nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Cloud, float>, Cloud, 3, std::size_t>;
  Cloud cloud;
  Index index;
  explicit Tree(std::span<const math::Vec3> points)
      : cloud{std::vector<glm::vec3>(points.begin(), points.end())},
        index(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize)) {
    index.buildIndex();
  }
  static constexpr std::size_t kLeafSize = 16;
};

NearestPoints::NearestPoints(std::span<const math::Vec3> points) : tree_(std::make_unique<Tree>(points)) {}
NearestPoints::~NearestPoints() = default;

std::size_t NearestPoints::size() const { return tree_->cloud.points.size(); }

NearestPoints::Hit NearestPoints::nearest(const math::Vec3& query, double limit2) const {
  const float q[3] = {float(query.x), float(query.y), float(query.z)};
  // The limit a little past itself in float, so that a pair exactly at it is still found.
  NearestWithin result{std::isfinite(limit2) ? float(limit2) * (1.0f + 1e-6f) : std::numeric_limits<float>::max()};
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  if (!result.found) return {0, std::numeric_limits<double>::infinity()};
  return {result.index, double(result.best)};
}

void NearestPoints::nearestK(const math::Vec3& query, std::size_t k, std::vector<std::size_t>& out) const {
  if (k > kMaxNeighbours) throw std::invalid_argument("NearestPoints::nearestK: k past kMaxNeighbours");
  const float q[3] = {float(query.x), float(query.y), float(query.z)};
  out.resize(std::min(k, size()));
  if (out.empty()) return;  // nanoflann's result set needs room for one
  std::array<float, kMaxNeighbours> distances;
  nanoflann::KNNResultSet<float, std::size_t, std::size_t> result(out.size());
  result.init(out.data(), distances.data());
  tree_->index.findNeighbors(result, q, nanoflann::SearchParams());
  out.resize(result.size());
}

std::vector<std::uint32_t> spatialOrder(std::span<const math::Vec3> points) {
  math::Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const math::Vec3& p : points) lo = glm::min(lo, p), hi = glm::max(hi, p);
  math::Vec3 scale(0.0);
  for (int k = 0; k < 3; ++k) scale[k] = hi[k] > lo[k] ? 1023.0 / (hi[k] - lo[k]) : 0.0;
  std::vector<std::uint32_t> code(points.size()), order(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) code[i] = morton(points[i], lo, scale);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&code](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

std::vector<NearestPoints::Hit> NearestPoints::nearest(std::span<const math::Vec3> queries,
                                                       std::span<const std::uint32_t> order, double limit2) const {
  if (!order.empty() && order.size() != queries.size())
    throw std::invalid_argument("NearestPoints::nearest: the order is not one index a query");
  std::vector<Hit> hits(queries.size());
  inParallelBlocks(queries.size(), [&](std::size_t k) {
    const std::size_t i = order.empty() ? k : order[k];
    hits[i] = nearest(queries[i], limit2);
  });
  return hits;
}

}  // namespace orbit::align
