#include "image/quality.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "image/srgb.hpp"

namespace orbit::image {
namespace {

void requireSameSize(const Image& a, const Image& b, std::uint32_t minimum) {
  if (a.width != b.width || a.height != b.height)
    throw InputError("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                     std::to_string(b.width) + "x" + std::to_string(b.height));
  if (a.width < minimum || a.height < minimum)
    throw InputError("images of " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     " are too small (at least " + std::to_string(minimum) + "x" + std::to_string(minimum) + ")");
}

std::vector<double> luma(const Image& image) {
  std::vector<double> y(std::size_t{image.width} * image.height);
  for (std::size_t i = 0; i < y.size(); ++i) {
    const std::uint8_t* p = image.rgba.data() + 4 * i;
    y[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
  }
  return y;
}

}  // namespace

double psnr(const Image& actual, const Image& reference) {
  requireSameSize(actual, reference, 1);
  double sum = 0.0;
  for (std::size_t i = 0; i < actual.rgba.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha
    const double d = double(actual.rgba[i]) - double(reference.rgba[i]);
    sum += d * d;
  }
  const double mse = sum / (3.0 * double(actual.width) * actual.height);
  return mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
}

double ssim(const Image& actual, const Image& reference) {
  constexpr std::uint32_t kWindow = 8, kStep = 4;
  constexpr double kC1 = (0.01 * 255) * (0.01 * 255), kC2 = (0.03 * 255) * (0.03 * 255);
  requireSameSize(actual, reference, kWindow);
  const std::vector<double> x = luma(actual), y = luma(reference);
  double total = 0.0;
  std::size_t windows = 0;
  for (std::uint32_t top = 0; top + kWindow <= actual.height; top += kStep)
    for (std::uint32_t left = 0; left + kWindow <= actual.width; left += kStep) {
      double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
      for (std::uint32_t j = top; j < top + kWindow; ++j)
        for (std::uint32_t i = left; i < left + kWindow; ++i) {
          const double a = x[std::size_t{j} * actual.width + i], b = y[std::size_t{j} * actual.width + i];
          sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b;
        }
      const double n = kWindow * kWindow;
      const double mx = sx / n, my = sy / n;
      const double vx = sxx / n - mx * mx, vy = syy / n - my * my, cov = sxy / n - mx * my;
      total += ((2 * mx * my + kC1) * (2 * cov + kC2)) / ((mx * mx + my * my + kC1) * (vx + vy + kC2));
      ++windows;
    }
  return total / double(windows);
}

Image downsampleBox(const Image& image, std::uint32_t factor) {
  if (factor == 0 || image.width % factor != 0 || image.height % factor != 0)
    throw InputError("cannot box-filter " + std::to_string(image.width) + "x" + std::to_string(image.height) + " by " +
                     std::to_string(factor));
  Image out(image.width / factor, image.height / factor);
  const double n = double(factor) * factor;
  for (std::uint32_t y = 0; y < out.height; ++y)
    for (std::uint32_t x = 0; x < out.width; ++x) {
      double sum[4] = {0, 0, 0, 0};
      for (std::uint32_t j = 0; j < factor; ++j)
        for (std::uint32_t i = 0; i < factor; ++i) {
          const std::uint8_t* p = image.pixel(x * factor + i, y * factor + j);
          for (int c = 0; c < 3; ++c) sum[c] += linearFromSrgb(float(p[c]) / 255.0f);
          sum[3] += p[3];
        }
      std::uint8_t* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        q[c] = static_cast<std::uint8_t>(std::lround(255.0 * srgbFromLinear(float(sum[c] / n))));
      q[3] = static_cast<std::uint8_t>(std::lround(sum[3] / n));
    }
  return out;
}

}  // namespace orbit::image
