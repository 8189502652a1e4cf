#include "align/correspondences.hpp"

#include <cmath>

#include "math/matrix.hpp"

namespace orbit::align {

void transformPoints(std::span<const math::Vec3> source, const math::Similarity& transform,
                     std::vector<math::Vec3>& moved) {
  const math::Mat3 m = transform.scale * math::toMat3(transform.rotation);
  moved.resize(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) moved[i] = m * source[i] + transform.translation;
}

void searchCorrespondences(const NearestPoints& tree, std::span<const math::Vec3> target, const PosedSource& source,
                           double limit2, Correspondences& out) {
  const std::vector<NearestPoints::Hit> hits = tree.nearest(source.posed, source.order, limit2);
  out.clear();
  for (std::size_t i = 0; i < hits.size(); ++i) {
    if (!std::isfinite(hits[i].distance2)) continue;
    const math::Vec3 d = source.moved[i] - target[hits[i].index];
    out.push_back({i, hits[i].index, glm::dot(d, d)});
  }
}

double distanceRmse(const Correspondences& pairs) {
  double sum = 0.0;
  for (const Correspondence& p : pairs) sum += p.distance2;
  return pairs.empty() ? 0.0 : std::sqrt(sum / double(pairs.size()));
}

}  // namespace orbit::align
