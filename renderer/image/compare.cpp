#include "image/compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "base/error.hpp"

namespace orbit::image {
namespace {

std::string sizeOf(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

void checkBuffer(const Image& image, const char* which) {
  const std::size_t expected = std::size_t{image.width} * image.height * 4;
  if (image.rgba.size() != expected)
    throw std::invalid_argument(std::string("compareImages: ") + which + " image of " + sizeOf(image) +
                                " pixels holds " + std::to_string(image.rgba.size()) + " bytes, not " +
                                std::to_string(expected));
}

}  // namespace

ImageDifference compareImages(const Image& actual, const Image& expected, int tolerance) {
  if (tolerance < 0 || tolerance > 255)
    throw InputError("image comparison tolerance " + std::to_string(tolerance) + " is outside 0..255");
  if (actual.width != expected.width || actual.height != expected.height)
    throw InputError("images differ in size: actual " + sizeOf(actual) + ", expected " + sizeOf(expected));
  checkBuffer(actual, "actual");
  checkBuffer(expected, "expected");

  ImageDifference result;
  result.width = actual.width;
  result.height = actual.height;
  result.diff = Image(actual.width, actual.height);
  const std::size_t pixels = std::size_t{actual.width} * actual.height;
  const std::uint8_t* a = actual.rgba.data();
  const std::uint8_t* e = expected.rgba.data();
  std::uint8_t* d = result.diff.rgba.data();
  for (std::size_t i = 0; i < pixels; ++i, a += 4, e += 4, d += 4) {
    int largest = 0;
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int{a[c]} - int{e[c]}));
    result.maxChannelDifference = std::max(result.maxChannelDifference, largest);
    if (largest > tolerance) {
      ++result.differingPixels;
      d[0] = static_cast<std::uint8_t>(96 + 159 * largest / 255);
      d[1] = 0;
      d[2] = 0;
    } else {
      const int luma = (54 * e[0] + 183 * e[1] + 19 * e[2]) / 256;
      d[0] = d[1] = d[2] = static_cast<std::uint8_t>(luma / 3);
    }
    d[3] = 255;
  }
  result.differingFraction =
      pixels == 0 ? 0.0 : static_cast<double>(result.differingPixels) / static_cast<double>(pixels);
  return result;
}

}  // namespace orbit::image
