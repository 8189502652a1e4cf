#pragma once
// 2D images and their memory, one allocation each, with a view of the whole image: colour and
// depth attachments of the offscreen target, and sampled textures.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

struct DeviceImageDesc {
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  VkFormat format = VK_FORMAT_R8G8B8A8_SRGB;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class DeviceImage {
 public:
  /// Device-local, optimal tiling, one mip level, one layer. Throws GpuError on failure.
  DeviceImage(const Context& context, const DeviceImageDesc& desc);

  VkImage get() const { return image_.get(); }
  VkImageView view() const { return view_.get(); }

 private:
  // Destroyed in reverse: the view, then the image, then the memory it is bound to.
  UniqueMemory memory_;
  UniqueImage image_;
  UniqueImageView view_;
};

/// Records a layout transition of the whole image (one mip, one layer) with the given stages
/// and accesses on both sides.
void transitionImage(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                     VkImageLayout to, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
                     VkPipelineStageFlags dstStage, VkAccessFlags dstAccess);

/// Records the copy of a colour image's texels (in TRANSFER_SRC_OPTIMAL layout, the whole of
/// `extent`) into `buffer` at `offset`, rows tightly packed: a readback.
void recordImageToBuffer(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer,
                         VkDeviceSize offset = 0);

/// Records the barrier that makes the transfers before it visible to the host.
void recordHostReadBarrier(VkCommandBuffer cmd);

}  // namespace orbit::gpu
