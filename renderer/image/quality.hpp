#pragma once
// How close a picture is to a reference, for choosing antialiasing by measured quality: PSNR and SSIM over 8-bit images
// (image.hpp), and the box filter that turns a render at k times the size into a many-sample reference.
//
// Both metrics compare the stored (sRGB-encoded) values, as a viewer sees them; alpha is
// ignored. PSNR = 10 log10(255^2 / MSE), MSE over R, G and B of every pixel (+infinity for equal
// images). SSIM (Wang, Bovik, Sheikh and Simoncelli 2004) on luma Y = 0.299 R + 0.587 G +
// 0.114 B, in 8x8 windows stepped by 4 pixels, each
//   ((2 mx my + C1)(2 sxy + C2)) / ((mx^2 + my^2 + C1)(sx^2 + sy^2 + C2)),
// C1 = (0.01 * 255)^2, C2 = (0.03 * 255)^2, population variances, averaged over the windows.

#include <cstdint>

#include "image/image.hpp"

namespace orbit::image {

/// Throws InputError when the sizes differ or an image is empty.
double psnr(const Image& actual, const Image& reference);

/// Throws InputError when the sizes differ or an image is smaller than 8x8.
double ssim(const Image& actual, const Image& reference);

/// Each `factor` x `factor` block averaged in linear light (sRGB decoded, averaged, encoded;
/// alpha averaged as it is) into one pixel. Throws InputError when the size is no multiple of
/// `factor`, or `factor` is 0.
Image downsampleBox(const Image& image, std::uint32_t factor);

}  // namespace orbit::image
