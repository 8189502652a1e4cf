#pragma once
// The render passes of the offscreen targets (offscreen_target.hpp: the picture; surface_target.hpp:
// depth, normals and object ids): one subpass drawing into colour attachments and a depth
// attachment, the first colour resolved into a single-sample image when multisampled, every
// single-sample colour left in TRANSFER_SRC_OPTIMAL for its readback copy.

#include <span>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

/// The render pass of one frame drawn in one submission (Whole), or of the first and later
/// parts of a frame drawn in several (First, Next: colour and depth kept between them).
enum class PassPart { Whole, First, Next };

struct RenderPassDesc {
  std::span<const VkFormat> colors;       ///< attachments 0..n-1
  VkFormat depth = VK_FORMAT_D32_SFLOAT;  ///< attachment n
  /// With more than one sample, colour 0 is resolved into attachment n + 1 (single-sample); the
  /// other colours must then be absent.
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

/// Attachments in the order of RenderPassDesc. Colour and depth are stored only for a later
/// part of the frame, and loaded by one. Before the pass: earlier frames' transfers out of the
/// colour images, their compute reads and their depth use are done, and so are an earlier part's
/// writes; after it: the colour writes (and resolve) are done before the readback copies.
UniqueRenderPass makeRenderPass(VkDevice device, const RenderPassDesc& desc, PassPart part);

/// A framebuffer of `views` (in the render pass's attachment order) for passes compatible with `pass`.
UniqueFramebuffer makeFramebuffer(VkDevice device, VkRenderPass pass, std::span<const VkImageView> views,
                                  VkExtent2D extent);

/// The first depth format of D32_SFLOAT, X8_D24 and D16 the device can attach. Throws GpuError.
VkFormat depthAttachmentFormat(const Context& context);

}  // namespace orbit::gpu
