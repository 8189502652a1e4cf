#pragma once
// The sRGB transfer function (IEC 61966-2-1): scene colours are written as sRGB values, as a
// colour picker shows them; shading happens in linear light.

#include <cmath>

#include <glm/vec3.hpp>

namespace orbit::image {

/// sRGB-encoded value in 0..1 to linear light.
inline float linearFromSrgb(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

/// Linear light in 0..1 to the sRGB-encoded value.
inline float srgbFromLinear(float c) {
  return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// Each channel of an sRGB colour to linear light.
inline glm::vec3 linearFromSrgb(const glm::vec3& c) {
  return {linearFromSrgb(c.r), linearFromSrgb(c.g), linearFromSrgb(c.b)};
}

}  // namespace orbit::image
