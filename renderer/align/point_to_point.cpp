#include <vector>

#include "align/estimation.hpp"
#include "math/horn.hpp"

namespace orbit::align {

// Horn's solution from the pairs, the source points as they are (not posed): the transform
// solved is the whole one, not a step after `current`.
math::Similarity PointToPoint::estimate(const PairedSets& sets, const Correspondences& pairs,
                                        const math::Similarity&) const {
  std::vector<math::Vec3> a, b;
  a.reserve(pairs.size());
  b.reserve(pairs.size());
  for (const Correspondence& p : pairs) {
    a.push_back(sets.source[p.source]);
    b.push_back(sets.target[p.target]);
  }
  return math::horn(a, b, {}, {scale_});
}

}  // namespace orbit::align
