#pragma once
// An 8-bit RGBA image in memory: row 0 is the top of the picture (docs/design.md, "Conventions"),
// rows tightly packed, channels in R, G, B, A order, colour values sRGB-encoded, alpha linear
// (255 = opaque). The renderer reads its offscreen target back into one of these; PNG writing,
// reading and comparison work on it.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace orbit::image {

struct Image {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes

  Image() = default;
  Image(std::uint32_t w, std::uint32_t h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}

  std::uint8_t* pixel(std::uint32_t x, std::uint32_t y) { return rgba.data() + (std::size_t(y) * width + x) * 4; }
  const std::uint8_t* pixel(std::uint32_t x, std::uint32_t y) const {
    return rgba.data() + (std::size_t(y) * width + x) * 4;
  }
  bool operator==(const Image&) const = default;
};

}  // namespace orbit::image
