#pragma once
// Sampled textures: RGBA8 pixels (sRGB, row 0 first) uploaded into an R8G8B8A8_SRGB image that
// shaders sample as linear colour; and samplers (a material's filters and wrapping).

#include <cstdint>
#include <span>

#include "gpu/context.hpp"
#include "gpu/device_image.hpp"
#include "gpu/unique_handle.hpp"
#include "scene/mesh.hpp"

namespace orbit::gpu {

class DeviceTexture {
 public:
  /// Uploads width x height RGBA8 pixels (waits for the copy). Throws InputError when the size
  /// is zero, past maxImageDimension2D or does not match the pixel count.
  DeviceTexture(const Context& context, std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba);

  VkImageView view() const { return image_.view(); }

 private:
  DeviceImage image_;
};

/// A sampler for `sampling`'s filters and wrapping, without mipmaps (it clamps to level 0).
UniqueSampler makeTextureSampler(const Context& context, const scene::TextureSampling& sampling = {});

}  // namespace orbit::gpu
