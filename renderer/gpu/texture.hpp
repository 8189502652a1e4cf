#pragma once
// Sampled textures: RGBA8 pixels (sRGB, row 0 first) uploaded into an R8G8B8A8_SRGB image that
// shaders sample as linear colour; and the sampler they share (linear filtering, repeat).

#include <cstdint>
#include <span>

#include "gpu/context.hpp"
#include "gpu/image.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

class Texture {
 public:
  /// Uploads width x height RGBA8 pixels (waits for the copy). Throws InputError when the size
  /// is zero, past maxImageDimension2D or does not match the pixel count.
  Texture(const Context& context, std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba);

  VkImageView view() const { return image_.view(); }

 private:
  Image image_;
};

/// Linear filtering, no mipmaps (the sampler clamps to level 0), repeat in u and v.
UniqueSampler makeTextureSampler(const Context& context);

}  // namespace orbit::gpu
