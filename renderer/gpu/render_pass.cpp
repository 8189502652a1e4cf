#include "gpu/render_pass.hpp"

#include <vector>

#include "base/error.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

VkAttachmentDescription colorAttachment(VkFormat format, VkSampleCountFlagBits samples, PassPart part) {
  const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
  const bool keep = part != PassPart::Whole, load = part == PassPart::Next;
  VkAttachmentDescription color{};
  color.format = format;
  color.samples = samples;
  color.loadOp = load ? VK_ATTACHMENT_LOAD_OP_LOAD : VK_ATTACHMENT_LOAD_OP_CLEAR;
  color.storeOp = msaa && !keep ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  color.initialLayout = load ? color.finalLayout : VK_IMAGE_LAYOUT_UNDEFINED;
  return color;
}

/// Attachments in the order of RenderPassDesc (colours, depth, resolve).
std::vector<VkAttachmentDescription> attachmentsFor(const RenderPassDesc& desc, PassPart part) {
  const bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
  const bool keep = part != PassPart::Whole, load = part == PassPart::Next;
  std::vector<VkAttachmentDescription> attachments;
  for (const VkFormat format : desc.colors) attachments.push_back(colorAttachment(format, desc.samples, part));
  VkAttachmentDescription depth = attachments.front();
  depth.format = desc.depth;
  depth.storeOp = keep ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depth.initialLayout = load ? depth.finalLayout : VK_IMAGE_LAYOUT_UNDEFINED;
  attachments.push_back(depth);
  if (!msaa) return attachments;
  VkAttachmentDescription resolve = attachments.front();
  resolve.samples = VK_SAMPLE_COUNT_1_BIT;
  resolve.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  resolve.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  resolve.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  resolve.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  attachments.push_back(resolve);
  return attachments;
}

}  // namespace

UniqueRenderPass makeRenderPass(VkDevice device, const RenderPassDesc& desc, PassPart part) {
  const bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
  if (desc.colors.empty() || (msaa && desc.colors.size() != 1))
    throw InternalError("a render pass needs one colour attachment, or several at one sample");
  const std::vector<VkAttachmentDescription> attachments = attachmentsFor(desc, part);
  const auto colorCount = static_cast<std::uint32_t>(desc.colors.size());
  std::vector<VkAttachmentReference> colorRefs;
  for (std::uint32_t i = 0; i < colorCount; ++i) colorRefs.push_back({i, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
  const VkAttachmentReference depthRef{colorCount, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference resolveRef{colorCount + 1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = colorCount;
  subpass.pColorAttachments = colorRefs.data();
  subpass.pResolveAttachments = msaa ? &resolveRef : nullptr;
  subpass.pDepthStencilAttachment = &depthRef;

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

VkFormat depthAttachmentFormat(const Context& context) {
  for (VkFormat format : {VK_FORMAT_D32_SFLOAT, VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D16_UNORM}) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
    if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
  }
  throw GpuError("the device offers no depth attachment format");
}

UniqueFramebuffer makeFramebuffer(VkDevice device, VkRenderPass pass, std::span<const VkImageView> views,
                                  VkExtent2D extent) {
  VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  info.renderPass = pass;
  info.attachmentCount = static_cast<std::uint32_t>(views.size());
  info.pAttachments = views.data();
  info.width = extent.width;
  info.height = extent.height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  check(vkCreateFramebuffer(device, &info, nullptr, &framebuffer), "vkCreateFramebuffer");
  return UniqueFramebuffer(device, framebuffer);
}

}  // namespace orbit::gpu
