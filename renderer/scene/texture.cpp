#include "scene/texture.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

// Debian's libstb.so carries stb_image's implementation (stbi_load, stbi_failure_reason), so
// STB_IMAGE_IMPLEMENTATION is not defined here: a second copy would clash with it.
#include <stb_image.h>

#include "base/error.hpp"
#include "base/input_files.hpp"

namespace orbit::scene {
namespace {

/// stb_image's decoded RGBA pixels as a Texture.
Texture fromPixels(const stbi_uc* pixels, int width, int height) {
  Texture t;
  t.width = static_cast<std::uint32_t>(width);
  t.height = static_cast<std::uint32_t>(height);
  t.rgba.assign(pixels, pixels + std::size_t{t.width} * t.height * 4);
  return t;
}

}  // namespace

Texture loadTexture(const std::string& path) {
  const std::string what = path + ": cannot read texture: ";
  std::error_code ec;
  // fopen() opens a directory on Linux, and stb_image would call it an unknown image type.
  if (std::filesystem::is_directory(path, ec)) throw InputError(what + "is a directory");
  base::noteInputFile(path);
  int width = 0, height = 0, channels = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load(path.c_str(), &width, &height, &channels, 4),
                                                         stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    throw InputError(what + (reason ? reason : "unknown error"));
  }
  if (width <= 0 || height <= 0) throw InputError(what + "image has no pixels");
  return fromPixels(pixels.get(), width, height);
}

Texture decodeTexture(const std::uint8_t* bytes, std::size_t size, const std::string& name) {
  const std::string what = name + ": cannot read texture: ";
  constexpr int kMaxSide = 16384;
  if (size == 0 || size > std::size_t(INT_MAX)) throw InputError(what + "no image data, or too much");
  int width = 0, height = 0, channels = 0;
  const int n = static_cast<int>(size);
  if (!stbi_info_from_memory(bytes, n, &width, &height, &channels)) {
    const char* reason = stbi_failure_reason();
    throw InputError(what + (reason ? reason : "unknown image format"));
  }
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    throw InputError(what + "an image of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels (at most " + std::to_string(kMaxSide) + " a side)");
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(stbi_load_from_memory(bytes, n, &width, &height, &channels, 4),
                                                         stbi_image_free);
  if (!pixels) {
    const char* reason = stbi_failure_reason();
    throw InputError(what + (reason ? reason : "unknown error"));
  }
  return fromPixels(pixels.get(), width, height);
}

std::optional<Texture> tryLoadTexture(const std::string& path, std::vector<std::string>& warnings) {
  try {
    return loadTexture(path);
  } catch (const InputError& e) {
    warnings.emplace_back(std::string(e.what()) + "; drawn with the material's colour");
    return std::nullopt;
  }
}

std::array<std::uint8_t, 4> sampleNearest(const Texture& texture, glm::vec2 uv) {
  if (texture.width == 0 || texture.height == 0 ||
      texture.rgba.size() != std::size_t{texture.width} * texture.height * 4)
    throw std::invalid_argument("sampleNearest: the texture is empty or its size does not match its pixels");
  auto wrapped = [](double coordinate, std::uint32_t size) {
    const double texel = std::floor(coordinate * size);
    const double m = texel - std::floor(texel / size) * size;  // in [0, size) for any sign
    return std::min(static_cast<std::uint32_t>(m), size - 1);
  };
  const std::uint32_t column = wrapped(static_cast<double>(uv.x), texture.width);
  const std::uint32_t row = wrapped(1.0 - static_cast<double>(uv.y), texture.height);  // v = 0 is the bottom row
  const std::size_t at = (std::size_t{row} * texture.width + column) * 4;
  return {texture.rgba[at], texture.rgba[at + 1], texture.rgba[at + 2], texture.rgba[at + 3]};
}

}  // namespace orbit::scene
