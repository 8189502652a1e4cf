#pragma once
// When an iterative registration stops: its fit (RMSE and fitness of the kept pairs) has settled,
// or it has solved as many transforms as it may.

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "math/types.hpp"

namespace orbit::align {

struct Criteria {
  int maxIterations = 30;
  double relativeRmse = 1e-6;     ///< stop when |ΔRMSE| <= this · RMSE (or a trillionth of the
                                  ///< target's size, where an RMSE is rounding) ...
  double relativeFitness = 1e-6;  ///< ... and |Δfitness| <= this
};

/// How well a transform's pairs fit.
struct Fit {
  double rmse = 0.0;
  double fitness = 0.0;  ///< pairs kept / source points
};

/// Below this an RMSE is rounding: a trillionth of the size of `target`'s bounding box.
inline double roundingRmse(std::span<const math::Vec3> target) {
  math::Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const math::Vec3& q : target) lo = glm::min(lo, q), hi = glm::max(hi, q);
  return 1e-12 * glm::length(hi - lo);
}

/// Whether the fit went from `before` to `after` by less than the criteria's thresholds.
inline bool settled(const Fit& before, const Fit& after, const Criteria& criteria, double rounding) {
  return std::abs(after.rmse - before.rmse) <= std::max(criteria.relativeRmse * after.rmse, rounding) &&
         std::abs(after.fitness - before.fitness) <= criteria.relativeFitness;
}

}  // namespace orbit::align
