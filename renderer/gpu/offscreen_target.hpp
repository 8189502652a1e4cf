#pragma once
// The offscreen target a frame is drawn into: a colour attachment (R8G8B8A8_SRGB, so shaders
// write linear colour and the hardware encodes sRGB), a depth attachment, with 4x MSAA a
// multisampled colour image resolved into the single-sample one, the render pass and the
// framebuffer over them, and a host-visible buffer the resolved image is copied into.

#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/device_image.hpp"
#include "gpu/unique_handle.hpp"
#include "image/image.hpp"

namespace orbit::gpu {

class OffscreenTarget {
 public:
  /// Throws InputError for a size of zero, a size past the device's maxImageDimension2D or
  /// framebuffer limits, or a sample count other than 1 or 4 (or one the device lacks).
  OffscreenTarget(const Context& context, std::uint32_t width, std::uint32_t height, std::uint32_t samples);
  OffscreenTarget(const OffscreenTarget&) = delete;
  /// Bytes of the images and the readback buffer of a target of that size (for the memory
  /// estimate a scene is checked against before anything is allocated).
  static std::uint64_t bytesFor(std::uint32_t width, std::uint32_t height, std::uint32_t samples);
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  VkRenderPass renderPass() const { return renderPass_.get(); }
  /// Compatible with renderPass(), for a frame drawn in several submissions: the first part
  /// clears and keeps colour and depth, the next ones load and keep them (every part resolves).
  VkRenderPass firstPartPass() const { return firstPartPass_.get(); }
  VkRenderPass nextPartPass() const { return nextPartPass_.get(); }
  VkFramebuffer framebuffer() const { return framebuffer_.get(); }
  VkExtent2D extent() const { return extent_; }
  VkSampleCountFlagBits samples() const { return samples_; }
  /// The single-sample colour image a finished render pass leaves in TRANSFER_SRC_OPTIMAL.
  VkImage colorImage() const { return color_.get(); }
  VkImageView colorView() const { return color_.view(); }
  /// The host-visible buffer the picture is copied into (RGBA8, rows top first); a storage
  /// buffer too, for the edge filter (edge_filter_pass.hpp).
  const Buffer& readbackBuffer() const { return readback_; }

  /// Records, after the render pass has ended, the copy of the resolved colour image into the
  /// readback buffer and the barrier that makes it visible to the host.
  void recordReadback(VkCommandBuffer cmd) const;
  /// The image from the readback buffer, once the recorded work has completed.
  image::Image readback() const;

 private:
  VkExtent2D extent_;
  VkSampleCountFlagBits samples_;
  VkFormat depthFormat_;
  // Destruction runs bottom-up: the framebuffer before the render pass and the images it names.
  DeviceImage color_;                          // single-sample: drawn into, or resolved into with MSAA
  std::unique_ptr<DeviceImage> multisampled_;  // MSAA colour, when samples > 1
  DeviceImage depth_;
  Buffer readback_;
  UniqueRenderPass renderPass_;
  UniqueRenderPass firstPartPass_;
  UniqueRenderPass nextPartPass_;
  UniqueFramebuffer framebuffer_;
};

}  // namespace orbit::gpu
