#include "render/heap_tuning.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace orbit::render {

void tuneHeapForRendering() {
#if defined(__GLIBC__) && defined(__linux__)
  constexpr std::size_t kMiB = std::size_t(1) << 20;
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, int(32 * kMiB));  // glibc's largest: up to here from the heap
  mallopt(M_TRIM_THRESHOLD, int(1024 * kMiB));
#endif
}

void backHeapWithHugePages() {
#if defined(__GLIBC__) && defined(__linux__)
  constexpr std::size_t kMiB = std::size_t(1) << 20;
  constexpr std::size_t kHugePage = 2 * kMiB;
  constexpr std::size_t kRegion = 256 * kMiB;
  // Grow the heap by the region in one step (an allocation larger than the heap's free top,
  // with a large top pad), mark it, then go back to ordinary growth.
  mallopt(M_TOP_PAD, int(kRegion));
  void* probe = std::malloc(4 * kMiB);
  const auto top = reinterpret_cast<std::uintptr_t>(sbrk(0));
  mallopt(M_TOP_PAD, int(16 * kMiB));
  if (probe == nullptr || top == std::uintptr_t(-1)) {
    std::free(probe);
    return;
  }
  const std::uintptr_t begin = (top - kRegion + kHugePage - 1) & ~(kHugePage - 1);
  if (begin < top) madvise(reinterpret_cast<void*>(begin), top - begin, MADV_HUGEPAGE);  // a hint: failure is fine
  std::free(probe);
#endif
}

}  // namespace orbit::render
