#pragma once
// How much of this process's memory is resident (in RAM), for `--timings` of long sequences: a
// sequence whose memory is flat from frame 100 to frame 1,000 keeps nothing per frame.

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace orbit::render {

/// The resident set size in bytes (Linux: /proc/self/statm), or nothing where it cannot be read.
std::optional<std::size_t> residentBytes();

/// The most this process has had resident so far (getrusage), or nothing.
std::optional<std::size_t> peakResidentBytes();

/// Resident memory after the first frame, the 100th and the last of a sequence: flat from the
/// 100th on means that nothing grows per frame (the first frames pay for caches and pools).
class ResidentSamples {
 public:
  /// Call after each frame: `done` frames of `total` are done.
  void frameDone(std::size_t done, std::size_t total);
  /// "resident memory (MiB) after frame 1: 40.12, 100: 41.00, 1000: 41.00" on stderr.
  void print() const;

 private:
  std::vector<std::pair<std::size_t, std::size_t>> samples_;  ///< (frames done, bytes)
};

}  // namespace orbit::render
