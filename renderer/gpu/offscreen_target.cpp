#include "gpu/offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "gpu/render_pass.hpp"

namespace orbit::gpu {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;
constexpr VkFormat kColorFormats[1] = {kColorFormat};

VkExtent2D checkedExtent(const Context& context, std::uint32_t width, std::uint32_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width == 0 || height == 0) throw InputError("render size " + size + ": width and height must be at least 1");
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  const std::uint32_t max =
      std::min({limits.maxImageDimension2D, limits.maxFramebufferWidth, limits.maxFramebufferHeight});
  if (width > max || height > max)
    throw InputError("render size " + size + " is larger than this device allows (" + std::to_string(max) +
                     " per side)");
  return {width, height};
}

VkSampleCountFlagBits checkedSamples(const Context& context, std::uint32_t samples) {
  if (samples != 1 && samples != 4) throw InputError("samples " + std::to_string(samples) + ": must be 1 or 4");
  const VkSampleCountFlagBits bits = samples == 4 ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  if (!(limits.framebufferColorSampleCounts & bits) || !(limits.framebufferDepthSampleCounts & bits))
    throw InputError("samples " + std::to_string(samples) + ": this device does not support it");
  return bits;
}

}  // namespace

OffscreenTarget::OffscreenTarget(const Context& context, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t samples)
    : extent_(checkedExtent(context, width, height)),
      samples_(checkedSamples(context, samples)),
      depthFormat_(depthAttachmentFormat(context)),
      color_(context, DeviceImageDesc{width, height, kColorFormat,
                                      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                          VK_IMAGE_USAGE_SAMPLED_BIT,
                                      VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT}),
      // Not transient: a frame drawn in parts stores and loads them (firstPartPass()).
      multisampled_(samples_ == VK_SAMPLE_COUNT_1_BIT
                        ? nullptr
                        : std::make_unique<DeviceImage>(
                              context, DeviceImageDesc{width, height, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                                       samples_, VK_IMAGE_ASPECT_COLOR_BIT})),
      depth_(context, DeviceImageDesc{width, height, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                      samples_, VK_IMAGE_ASPECT_DEPTH_BIT}),
      readback_(context, VkDeviceSize(width) * height * 4,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Staging),
      renderPass_(makeRenderPass(context.device(), {kColorFormats, depthFormat_, samples_}, PassPart::Whole)),
      firstPartPass_(makeRenderPass(context.device(), {kColorFormats, depthFormat_, samples_}, PassPart::First)),
      nextPartPass_(makeRenderPass(context.device(), {kColorFormats, depthFormat_, samples_}, PassPart::Next)) {
  std::vector<VkImageView> views;
  views.push_back(multisampled_ ? multisampled_->view() : color_.view());
  views.push_back(depth_.view());
  if (multisampled_) views.push_back(color_.view());
  framebuffer_ = makeFramebuffer(context.device(), renderPass_.get(), views, extent_);
}

std::uint64_t OffscreenTarget::bytesFor(std::uint32_t width, std::uint32_t height, std::uint32_t samples) {
  const std::uint64_t pixels = std::uint64_t{width} * height;
  const std::uint64_t perSample = 4 + 4;                 // colour (RGBA8) and depth (32-bit)
  const std::uint64_t resolved = samples > 1 ? 4 : 0;    // the single-sample image MSAA resolves into
  return pixels * (samples * perSample + resolved + 4);  // + the readback buffer
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd) const {
  recordImageToBuffer(cmd, color_.get(), extent_, readback_.get());
  recordHostReadBarrier(cmd);
}

image::Image OffscreenTarget::readback() const {
  image::Image out(extent_.width, extent_.height);
  std::memcpy(out.rgba.data(), readback_.mapped(), out.rgba.size());
  return out;
}

}  // namespace orbit::gpu
