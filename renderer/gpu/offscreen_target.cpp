#include "gpu/offscreen_target.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_SRGB;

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

VkFormat depthFormat(const Context& context) {
  for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
  }
  throw GpuError("the device offers no depth attachment format");
}

/// The render pass of one frame drawn in one submission (Whole), or of the first and later
/// parts of a frame drawn in several (First, Next: colour and depth kept between them).
enum class PassPart { Whole, First, Next };

/// The attachments of `part`: 0 what the subpass draws into (MSAA or the final image), 1 depth,
/// 2 with MSAA the single-sample image it resolves into. Colour and depth are stored only for a
/// later part of the frame, and loaded by one.
std::vector<VkAttachmentDescription> attachmentsFor(VkSampleCountFlagBits samples, VkFormat depth, PassPart part) {
  const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
  const bool keep = part != PassPart::Whole, load = part == PassPart::Next;
  VkAttachmentDescription color{};
  color.format = kColorFormat;
  color.samples = samples;
  color.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = msaa && !keep ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  color.initialLayout = load ? color.finalLayout : VK_IMAGE_LAYOUT_UNDEFINED;
  VkAttachmentDescription depthAttachment = color;
  depthAttachment.format = depth;
  depthAttachment.storeOp = keep ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depthAttachment.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depthAttachment.initialLayout = load ? depthAttachment.finalLayout : VK_IMAGE_LAYOUT_UNDEFINED;
  if (!msaa) return {color, depthAttachment};
  VkAttachmentDescription resolve = color;
  resolve.samples = VK_SAMPLE_COUNT_1_BIT;
  resolve.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  resolve.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  resolve.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  resolve.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  return {color, depthAttachment, resolve};
}

UniqueRenderPass makeRenderPass(VkDevice device, VkSampleCountFlagBits samples, VkFormat depth, PassPart part) {
  const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
  const std::vector<VkAttachmentDescription> attachments = attachmentsFor(samples, depth, part);
  const VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference resolveRef{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colorRef;
  subpass.pResolveAttachments = msaa ? &resolveRef : nullptr;
  subpass.pDepthStencilAttachment = &depthRef;

  // Before: earlier frames' transfers out of the colour image and their depth use are done, and
  // so are an earlier part's colour and depth writes (read again by LOAD and the depth test).
  // After: the colour writes (and resolve) are done before the readback copy.
  VkSubpassDependency deps[2]{};
  deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  deps[0].dstSubpass = 0;
  deps[0].srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;  // the edge filter's read of the last frame
  deps[0].srcAccessMask =
      VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                         VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                          VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  deps[1].srcSubpass = 0;
  deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = deps;
  VkRenderPass pass = VK_NULL_HANDLE;
  check(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass");
  return UniqueRenderPass(device, pass);
}

}  // namespace

OffscreenTarget::OffscreenTarget(const Context& context, std::uint32_t width, std::uint32_t height,
                                 std::uint32_t samples)
    : context_(&context),
      extent_(checkedExtent(context, width, height)),
      samples_(checkedSamples(context, samples)),
      depthFormat_(depthFormat(context)),
      color_(context, ImageDesc{width, height, kColorFormat,
                                VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                    VK_IMAGE_USAGE_SAMPLED_BIT,
                                VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT}),
      // Not transient: a frame drawn in parts stores and loads them (firstPartPass()).
      multisampled_(samples_ == VK_SAMPLE_COUNT_1_BIT
                        ? nullptr
                        : std::make_unique<Image>(
                              context, ImageDesc{width, height, kColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                                 samples_, VK_IMAGE_ASPECT_COLOR_BIT})),
      depth_(context, ImageDesc{width, height, depthFormat_, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, samples_,
                                VK_IMAGE_ASPECT_DEPTH_BIT}),
      readback_(context, VkDeviceSize(width) * height * 4,
                VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Staging),
      renderPass_(makeRenderPass(context.device(), samples_, depthFormat_, PassPart::Whole)),
      firstPartPass_(makeRenderPass(context.device(), samples_, depthFormat_, PassPart::First)),
      nextPartPass_(makeRenderPass(context.device(), samples_, depthFormat_, PassPart::Next)) {
  std::vector<VkImageView> views;
  views.push_back(multisampled_ ? multisampled_->view() : color_.view());
  views.push_back(depth_.view());
  if (multisampled_) views.push_back(color_.view());
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = renderPass_.get();
  info.attachmentCount = static_cast<std::uint32_t>(views.size());
  info.pAttachments = views.data();
  info.width = width;
  info.height = height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  check(vkCreateFramebuffer(context.device(), &info, nullptr, &framebuffer), "vkCreateFramebuffer");
  framebuffer_ = UniqueFramebuffer(context.device(), framebuffer);
}

std::uint64_t OffscreenTarget::bytesFor(std::uint32_t width, std::uint32_t height, std::uint32_t samples) {
  const std::uint64_t pixels = std::uint64_t{width} * height;
  const std::uint64_t perSample = 4 + 4;                 // colour (RGBA8) and depth (32-bit)
  const std::uint64_t resolved = samples > 1 ? 4 : 0;    // the single-sample image MSAA resolves into
  return pixels * (samples * perSample + resolved + 4);  // + the readback buffer
}

void OffscreenTarget::recordReadback(VkCommandBuffer cmd) const {
  VkBufferImageCopy region{};
  region.bufferRowLength = 0;  // tightly packed
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent_.width, extent_.height, 1};
  vkCmdCopyImageToBuffer(cmd, color_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1, &region);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0,
                       nullptr);
}

image::Image OffscreenTarget::readback() const {
  image::Image out(extent_.width, extent_.height);
  std::memcpy(out.rgba.data(), readback_.mapped(), out.rgba.size());
  return out;
}

}  // namespace orbit::gpu
