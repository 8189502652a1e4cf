#pragma once
// Pixel-by-pixel comparison of two images (image.hpp: 8-bit RGBA, row 0 = top). A pixel differs
// when any of its four channels, R, G, B or A, differs by more than `tolerance` (so tolerance 0
// asks for exact equality). Colour values are compared as stored (sRGB-encoded bytes).
//
// The visualization `diff` has the size of the inputs and is opaque: a pixel that differs is
// red, brighter the larger its largest channel difference (R = 96 + 159 * d / 255, G = B = 0);
// every other pixel is the grey level of `expected` at a third of its brightness (luma
// (54 R + 183 G + 19 B) / 256, divided by 3), so that the red stands out over the picture.

#include <cstdint>

#include "image/image.hpp"

namespace orbit::image {

struct ImageDifference {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::uint64_t differingPixels = 0;  ///< pixels with a channel off by more than tolerance
  double differingFraction = 0.0;     ///< differingPixels / (width * height); 0 for an empty image
  int maxChannelDifference = 0;       ///< largest |actual - expected| over all pixels and channels
  Image diff;                         ///< visualization, described above
};

/// Compares `actual` with `expected`. Throws InputError when their sizes differ ("images differ
/// in size: actual WxH, expected WxH") or tolerance is outside 0..255, std::invalid_argument when
/// either pixel buffer does not hold width * height * 4 bytes.
ImageDifference compareImages(const Image& actual, const Image& expected, int tolerance);

}  // namespace orbit::image
