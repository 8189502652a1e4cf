#pragma once
// The median of timings, as the benchmarks and --timings report them: the middle value, or the
// mean of the two middle ones for an even count; 0 for none.

#include <algorithm>
#include <vector>

namespace orbit::render {

inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace orbit::render
