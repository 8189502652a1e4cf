#include "render/resident_memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace orbit::render {

std::optional<std::size_t> residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t totalPages = 0, residentPages = 0;
  if (!(statm >> totalPages >> residentPages)) return std::nullopt;
  const long pageSize = sysconf(_SC_PAGESIZE);
  if (pageSize <= 0) return std::nullopt;
  return residentPages * static_cast<std::size_t>(pageSize);
}

std::optional<std::size_t> peakResidentBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return std::nullopt;
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports KiB
}

void ResidentSamples::frameDone(std::size_t done, std::size_t total) {
  if (done != 1 && done != 100 && done != total) return;
  if (const std::optional<std::size_t> bytes = residentBytes()) samples_.emplace_back(done, *bytes);
}

void ResidentSamples::print() const {
  if (samples_.empty()) return;
  std::string line = "resident memory (MiB) after frame";
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    char item[64];
    std::snprintf(item, sizeof item, "%s %zu: %.2f", i == 0 ? "" : ",", samples_[i].first,
                  static_cast<double>(samples_[i].second) / (1024.0 * 1024.0));
    line += item;
  }
  std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace orbit::render
