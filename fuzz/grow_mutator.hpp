#pragma once
// Mutations that grow structure, which byte-level mutation almost never reaches (issue 12): an
// empty nest of arrays up to tens of thousands of levels deep dropped at a random place (a
// scene file must be refused past its depth limit, never recursed into), and a random span of
// the input repeated up to thousands of times (mesh entries, keys, faces: counts far past what
// any test writes). One mutation in eight; the rest are libFuzzer's own. Used as LLVMFuzzerCustomMutator where
// libFuzzer is linked (ORBIT_LIBFUZZER); the replay builds never mutate.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace orbit::fuzz {

inline std::size_t growStructure(std::uint8_t* data, std::size_t size, std::size_t maxSize, unsigned seed) {
  std::minstd_rand rng(seed);
  const unsigned choice = rng() % 16;
  if (choice >= 2 || size == 0 || size >= maxSize) return LLVMFuzzerMutate(data, size, maxSize);
  const std::size_t room = maxSize - size;
  const std::size_t at = rng() % (size + 1);
  std::vector<std::uint8_t> grown(data, data + at);
  // Sizes spread evenly over their orders of magnitude: mostly small, so that inputs stay fast
  // to run, now and then far past every limit.
  const auto logUniform = [&rng](unsigned maxBits) { return (std::size_t{1} << rng() % maxBits) + rng() % 4; };
  if (choice == 0) {  // deepen: [[[...]]] of 1 to about 65,000 levels, as far as room allows
    const std::size_t depth = std::min<std::size_t>(room / 2, logUniform(17));
    grown.insert(grown.end(), depth, '[');
    grown.insert(grown.end(), depth, ']');
  } else {  // repeat a span of up to 256 bytes 2 to about 8,000 times
    const std::size_t length = std::min<std::size_t>(size - std::min(at, size - 1), 1 + rng() % 256);
    const std::size_t start = std::min(at, size - length);
    const std::size_t times = std::min<std::size_t>(room / length, 1 + logUniform(13));
    for (std::size_t k = 0; k < times; ++k) grown.insert(grown.end(), data + start, data + start + length);
  }
  grown.insert(grown.end(), data + at, data + size);
  const std::size_t n = std::min(grown.size(), maxSize);
  std::memcpy(data, grown.data(), n);
  return n;
}

}  // namespace orbit::fuzz

#ifdef ORBIT_LIBFUZZER
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize,
                                               unsigned int seed) {
  return orbit::fuzz::growStructure(data, size, maxSize, seed);
}
#endif
