#include "image/alpha.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "image/srgb.hpp"

namespace orbit::image {

void unpremultiplyAlpha(Image& image) {
  static const std::array<float, 256> kLinear = [] {
    std::array<float, 256> table{};
    for (int i = 0; i < 256; ++i) table[i] = linearFromSrgb(float(i) / 255.0f);
    return table;
  }();
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    std::uint8_t* p = &image.rgba[i];
    if (p[3] == 255) continue;
    if (p[3] == 0) {
      p[0] = p[1] = p[2] = 0;
      continue;
    }
    const float alpha = float(p[3]) / 255.0f;
    for (int c = 0; c < 3; ++c) {
      const float straight = std::min(kLinear[p[c]] / alpha, 1.0f);
      p[c] = static_cast<std::uint8_t>(std::lround(srgbFromLinear(straight) * 255.0f));
    }
  }
}

}  // namespace orbit::image
