// Image quality metrics (image/quality.hpp), against their formulas written out here.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "base/error.hpp"
#include "image/quality.hpp"
#include "image/srgb.hpp"

namespace quality_test {

using orbit::image::Image;

Image filled(std::uint32_t w, std::uint32_t h, std::uint8_t v) {
  Image im(w, h);
  for (std::size_t i = 0; i < im.rgba.size(); ++i) im.rgba[i] = i % 4 == 3 ? 255 : v;
  return im;
}

TEST(Psnr, IsInfiniteForEqualImagesAndFollowsTheMeanSquaredError) {
  const Image a = filled(16, 8, 100);
  EXPECT_EQ(orbit::image::psnr(a, a), std::numeric_limits<double>::infinity());
  Image b = filled(16, 8, 105);
  b.rgba[3] = 0;                                                                          // alpha is not compared
  EXPECT_NEAR(orbit::image::psnr(b, a), 10.0 * std::log10(255.0 * 255.0 / 25.0), 1e-12);  // every channel 5 off
  EXPECT_THROW(orbit::image::psnr(a, filled(8, 8, 100)), orbit::InputError);
}

TEST(Ssim, IsOneForEqualImagesAndTheFormulaForFlatOnes) {
  Image noisy = filled(32, 24, 0);
  std::uint32_t state = 3;
  for (std::size_t i = 0; i < noisy.rgba.size(); ++i)
    if (i % 4 != 3) noisy.rgba[i] = static_cast<std::uint8_t>((state = state * 1664525u + 1013904223u) >> 24);
  EXPECT_NEAR(orbit::image::ssim(noisy, noisy), 1.0, 1e-12);
  // Flat grey a against flat grey b: no variance, so each window is (2ab + C1) / (a² + b² + C1).
  const double a = 80, b = 120, c1 = (0.01 * 255) * (0.01 * 255);
  EXPECT_NEAR(orbit::image::ssim(filled(32, 24, 80), filled(32, 24, 120)), (2 * a * b + c1) / (a * a + b * b + c1),
              1e-9);
  // Symmetric, and below one for a real difference.
  const Image grey = filled(32, 24, 128);
  EXPECT_NEAR(orbit::image::ssim(noisy, grey), orbit::image::ssim(grey, noisy), 1e-12);
  EXPECT_LT(orbit::image::ssim(noisy, grey), 0.5);
  EXPECT_THROW(orbit::image::ssim(filled(7, 7, 0), filled(7, 7, 0)), orbit::InputError);
}

TEST(DownsampleBox, AveragesInLinearLight) {
  Image checker(4, 2);
  for (std::uint32_t y = 0; y < 2; ++y)
    for (std::uint32_t x = 0; x < 4; ++x) {
      std::uint8_t* p = checker.pixel(x, y);
      p[0] = p[1] = p[2] = (x + y) % 2 ? 255 : 0;
      p[3] = 255;
    }
  const Image half = orbit::image::downsampleBox(checker, 2);
  ASSERT_EQ(half.width, 2u);
  ASSERT_EQ(half.height, 1u);
  // Half the light of white, encoded: not 128 (the average of the stored values).
  const auto expected = static_cast<int>(std::lround(255.0 * orbit::image::srgbFromLinear(0.5f)));
  EXPECT_EQ(expected, 188);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(half.pixel(0, 0)[c], expected);
  EXPECT_EQ(half.pixel(1, 0)[3], 255);
  EXPECT_THROW(orbit::image::downsampleBox(checker, 3), orbit::InputError);
}

}  // namespace quality_test
