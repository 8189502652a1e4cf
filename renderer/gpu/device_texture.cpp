#include "gpu/device_texture.hpp"

#include <cstring>
#include <string>

#include "base/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

/// The image a texture of width x height RGBA8 pixels needs, once the size has been checked.
DeviceImageDesc textureDesc(const Context& context, std::uint32_t width, std::uint32_t height,
                            std::span<const std::uint8_t> rgba) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::uint32_t max = context.properties().limits.maxImageDimension2D;
  if (width == 0 || height == 0 || width > max || height > max)
    throw InputError("texture of " + size + " pixels: each side must be from 1 to " + std::to_string(max));
  if (rgba.size() != std::size_t(width) * height * 4)
    throw InputError("texture of " + size + " pixels: expected " + std::to_string(std::size_t(width) * height * 4) +
                     " bytes, got " + std::to_string(rgba.size()));
  return DeviceImageDesc{width,
                         height,
                         VK_FORMAT_R8G8B8A8_SRGB,
                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                         VK_SAMPLE_COUNT_1_BIT,
                         VK_IMAGE_ASPECT_COLOR_BIT};
}

}  // namespace

DeviceTexture::DeviceTexture(const Context& context, std::uint32_t width, std::uint32_t height,
                             std::span<const std::uint8_t> rgba)
    : image_(context, textureDesc(context, width, height, rgba)) {
  Buffer staging(context, rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Staging);
  std::memcpy(staging.mapped(), rgba.data(), rgba.size());
  CommandRunner(context).run([&](VkCommandBuffer cmd) {
    transitionImage(cmd, image_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                    VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0,
                    VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width, height, 1};
    vkCmdCopyBufferToImage(cmd, staging.get(), image_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transitionImage(cmd, image_.get(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                    VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  });
}

UniqueSampler makeTextureSampler(const Context& context, const scene::TextureSampling& sampling) {
  using Filter = scene::TextureSampling::Filter;
  using Wrap = scene::TextureSampling::Wrap;
  const auto filter = [](Filter f) { return f == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; };
  const auto wrap = [](Wrap w) {
    return w == Wrap::ClampToEdge      ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
           : w == Wrap::MirroredRepeat ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                                       : VK_SAMPLER_ADDRESS_MODE_REPEAT;
  };
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = filter(sampling.magnify);
  info.minFilter = filter(sampling.minify);
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = wrap(sampling.wrapU);
  info.addressModeV = wrap(sampling.wrapV);
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  check(vkCreateSampler(context.device(), &info, nullptr, &sampler), "vkCreateSampler");
  return UniqueSampler(context.device(), sampler);
}

}  // namespace orbit::gpu
