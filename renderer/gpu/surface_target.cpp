#include "gpu/surface_target.hpp"

#include <cstring>


namespace orbit::gpu {
namespace {

constexpr VkFormat kColorFormats[2] = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32_UINT};
constexpr VkDeviceSize kSurfaceTexel = 16, kIdTexel = 4;

DeviceImageDesc colorDesc(std::uint32_t width, std::uint32_t height, VkFormat format) {
  return {width,
          height,
          format,
          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
          VK_SAMPLE_COUNT_1_BIT,
          VK_IMAGE_ASPECT_COLOR_BIT};
}

}  // namespace

SurfaceTarget::SurfaceTarget(const Context& context, std::uint32_t width, std::uint32_t height)
    : extent_{width, height},
      depthFormat_(depthAttachmentFormat(context)),
      surface_(context, colorDesc(width, height, kColorFormats[0])),
      id_(context, colorDesc(width, height, kColorFormats[1])),
      depth_(context, DeviceImageDesc{width, height, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                      VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_DEPTH_BIT}),
      readback_(context, VkDeviceSize(width) * height * (kSurfaceTexel + kIdTexel), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                MemoryUse::Staging) {
  for (const PassPart part : {PassPart::Whole, PassPart::First, PassPart::Next})
    passes_[static_cast<int>(part)] = makeRenderPass(context.device(), {kColorFormats, depthFormat_}, part);
  const VkImageView views[3] = {surface_.view(), id_.view(), depth_.view()};
  framebuffer_ = makeFramebuffer(context.device(), passes_[0].get(), views, extent_);
}

std::uint64_t SurfaceTarget::bytesFor(std::uint32_t width, std::uint32_t height) {
  // The two colour images and their readback, and a 32-bit depth buffer.
  return std::uint64_t{width} * height * (2 * (kSurfaceTexel + kIdTexel) + 4);
}

VkRenderPass SurfaceTarget::renderPass(PassPart part) const { return passes_[static_cast<int>(part)].get(); }

void SurfaceTarget::recordReadback(VkCommandBuffer cmd) const {
  recordImageToBuffer(cmd, surface_.get(), extent_, readback_.get());
  recordImageToBuffer(cmd, id_.get(), extent_, readback_.get(),
                      VkDeviceSize(extent_.width) * extent_.height * kSurfaceTexel);
  recordHostReadBarrier(cmd);
}

image::SurfaceMaps SurfaceTarget::readback() const {
  image::SurfaceMaps maps;
  maps.width = extent_.width;
  maps.height = extent_.height;
  const std::size_t n = maps.pixels();
  maps.texels.resize(4 * n);
  maps.id.resize(n);
  // Plain copies, each in one go: on a discrete GPU the mapped memory may be uncached.
  const auto* bytes = static_cast<const std::uint8_t*>(readback_.mapped());
  std::memcpy(maps.texels.data(), bytes, n * kSurfaceTexel);
  std::memcpy(maps.id.data(), bytes + n * kSurfaceTexel, n * kIdTexel);
  return maps;
}

}  // namespace orbit::gpu
