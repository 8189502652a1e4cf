#pragma once
// The filtering step between the search for correspondences and the estimation
// (align/correspondences.hpp): pairs farther apart than a maximum distance are dropped, then the
// worst `trim` fraction of the rest. Both are measured in double (Correspondence::distance2), so
// whoever posed the source, the same pairs survive.

#include <limits>

#include "align/correspondences.hpp"

namespace orbit::align {

struct CorrespondenceFilter {
  double maxDistance = std::numeric_limits<double>::infinity();  ///< pairs farther are dropped
  double trim = 0.0;  ///< in [0, 1): the fraction of the worst remaining pairs dropped
};

/// Throws OptionError (align/option_error.hpp) for a trim outside [0, 1) or a maximum distance
/// that is not positive.
void checkFilter(const CorrespondenceFilter& filter);

/// The squared radius to search within (searchCorrespondences' limit2) so that no pair the filter
/// keeps is missed: a little past the maximum distance, as the tree and the posed points are
/// floats.
double searchLimit2(const CorrespondenceFilter& filter);

/// Drops from `pairs` those farther than the maximum distance, then the worst `trim` of the rest
/// (in a stable order: distance, then source index, the same on every run); the survivors stay
/// in source order.
void filterCorrespondences(Correspondences& pairs, const CorrespondenceFilter& filter);

}  // namespace orbit::align
