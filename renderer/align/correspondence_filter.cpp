#include "align/correspondence_filter.hpp"

#include <algorithm>
#include <cmath>

#include "align/option_error.hpp"

namespace orbit::align {

void checkFilter(const CorrespondenceFilter& filter) {
  if (!(filter.trim >= 0.0 && filter.trim < 1.0)) throw OptionError(Option::Trim, "must be in [0, 1)");
  if (!(filter.maxDistance > 0.0)) throw OptionError(Option::MaxDistance, "must be positive");
}

double searchLimit2(const CorrespondenceFilter& filter) {
  return filter.maxDistance * filter.maxDistance * (1.0 + 1e-4);
}

void filterCorrespondences(Correspondences& pairs, const CorrespondenceFilter& filter) {
  const double max2 = filter.maxDistance * filter.maxDistance;
  std::erase_if(pairs, [max2](const Correspondence& p) { return !(p.distance2 <= max2); });
  if (filter.trim <= 0.0 || pairs.empty()) return;
  const auto keep = pairs.size() - static_cast<std::size_t>(std::floor(filter.trim * double(pairs.size())));
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const Correspondence& a, const Correspondence& b) { return a.distance2 < b.distance2; });
  pairs.resize(keep);
  std::sort(pairs.begin(), pairs.end(),
            [](const Correspondence& a, const Correspondence& b) { return a.source < b.source; });
}

}  // namespace orbit::align
