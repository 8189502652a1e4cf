#include "gpu/submission_plan.hpp"

#include <algorithm>

namespace orbit::gpu {

SubmissionPlan::SubmissionPlan(std::span<const Draw> draws, std::uint64_t triangles) : parts_(1) {
  const std::uint64_t budget = 3 * std::max<std::uint64_t>(triangles, 1);  // indices
  std::uint64_t used = 0;
  for (std::uint32_t d = 0; d < draws.size(); ++d) {
    for (std::uint32_t done = 0; done < draws[d].indexCount;) {
      if (used == budget) {
        parts_.emplace_back();
        used = 0;
      }
      const auto n = static_cast<std::uint32_t>(std::min<std::uint64_t>(budget - used, draws[d].indexCount - done));
      parts_.back().push_back({d, draws[d].firstIndex + done, n});
      used += n;
      done += n;
    }
  }
}

}  // namespace orbit::gpu
