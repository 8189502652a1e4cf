#pragma once
// Work over many items split across the hardware's threads in blocks that are handed out as
// threads come free (some blocks can take several times as long as others: ICP's queries far
// from the target).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace orbit::align {

/// Calls `work(i)` once for each i in [0, count), on this thread and others, as many in all as
/// the hardware has threads (fewer for small counts); returns when all are done. `work` must be
/// safe to call from several threads at once, and must not throw (an exception on another thread
/// ends the process).
template <class Work>
void inParallelBlocks(std::size_t count, const Work& work) {
  constexpr std::size_t kBlock = 2048;
  std::atomic<std::size_t> next{0};
  const auto run = [&] {
    for (std::size_t begin; (begin = next.fetch_add(kBlock)) < count;)
      for (std::size_t i = begin; i < std::min(begin + kBlock, count); ++i) work(i);
  };
  // Below a few blocks a thread costs more to start than it saves.
  const std::size_t threads =
      std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), (count + 2 * kBlock - 1) / (2 * kBlock));
  std::vector<std::jthread> workers;
  for (std::size_t t = 1; t < threads; ++t) workers.emplace_back(run);
  run();
}  // the workers joined here

}  // namespace orbit::align
