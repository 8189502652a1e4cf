#include "gpu/presenter.hpp"

#include <cstdint>
#include <limits>

#include "gpu/device_image.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

UniqueRenderPass makeOverlayPass(VkDevice device, VkFormat format) {
  VkAttachmentDescription color{};
  color.format = format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  const VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  // The blit into the image happens before the overlay draws over it.
  VkSubpassDependency dep{};
  dep.srcSubpass = VK_SUBPASS_EXTERNAL;
  dep.dstSubpass = 0;
  dep.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &color;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &dep;
  VkRenderPass pass = VK_NULL_HANDLE;
  check(vkCreateRenderPass(device, &info, nullptr, &pass), "vkCreateRenderPass");
  return UniqueRenderPass(device, pass);
}

UniqueSemaphore makeSemaphore(VkDevice device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore s = VK_NULL_HANDLE;
  check(vkCreateSemaphore(device, &info, nullptr, &s), "vkCreateSemaphore");
  return UniqueSemaphore(device, s);
}

}  // namespace

Presenter::Slot::Slot(const Context& context) : runner(context), acquired(makeSemaphore(context.device())) {}

Presenter::Presenter(const Context& context, VkExtent2D size) : context_(&context) {
  for (std::size_t i = 0; i < kFramesInFlight; ++i) slots_.push_back(std::make_unique<Slot>(context));
  swapchain_ = std::make_unique<Swapchain>(context, size);
  createTargets();
}

Presenter::~Presenter() { vkDeviceWaitIdle(context_->device()); }

void Presenter::waitIdle() const { check(vkDeviceWaitIdle(context_->device()), "vkDeviceWaitIdle"); }

void Presenter::createTargets() {
  const VkDevice device = context_->device();
  framebuffers_.clear();
  rendered_.clear();
  if (!overlayPass_ || overlayFormat_ != swapchain_->format()) {
    overlayPass_ = makeOverlayPass(device, swapchain_->format());
    overlayFormat_ = swapchain_->format();
  }
  for (std::uint32_t i = 0; i < swapchain_->imageCount(); ++i) {
    const VkImageView view = swapchain_->view(i);
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = overlayPass_.get();
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = swapchain_->extent().width;
    info.height = swapchain_->extent().height;
    info.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    check(vkCreateFramebuffer(device, &info, nullptr, &fb), "vkCreateFramebuffer");
    framebuffers_.emplace_back(device, fb);
    rendered_.push_back(makeSemaphore(device));
  }
}

bool Presenter::resize(VkExtent2D size) {
  check(vkDeviceWaitIdle(context_->device()), "vkDeviceWaitIdle");
  if (!Swapchain::hasArea(*context_)) return false;
  auto next = std::make_unique<Swapchain>(*context_, size, swapchain_->get());
  framebuffers_.clear();         // they name the old swapchain's views
  swapchain_ = std::move(next);  // the old one, retired by the new, goes now
  createTargets();
  return true;
}

bool Presenter::present(VkImage source, VkExtent2D sourceExtent, const std::function<void(VkCommandBuffer)>& overlay) {
  const VkDevice device = context_->device();
  Slot& slot = *slots_[next_];
  slot.runner.wait();  // the frame of kFramesInFlight presents ago: its semaphore and buffers are free
  std::uint32_t index = 0;
  const VkResult acquired = vkAcquireNextImageKHR(device, swapchain_->get(), std::numeric_limits<std::uint64_t>::max(),
                                                  slot.acquired.get(), VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return false;
  if (acquired != VK_SUBOPTIMAL_KHR) check(acquired, "vkAcquireNextImageKHR");

  slot.runner.record([&](VkCommandBuffer cmd) { recordFrame(cmd, source, sourceExtent, index, overlay); });
  const VkSemaphore rendered = rendered_[index].get();
  slot.runner.submit({slot.acquired.get(), VK_PIPELINE_STAGE_TRANSFER_BIT, rendered});
  next_ = (next_ + 1) % kFramesInFlight;

  VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  present.waitSemaphoreCount = 1;
  present.pWaitSemaphores = &rendered;
  present.swapchainCount = 1;
  const VkSwapchainKHR swapchain = swapchain_->get();
  present.pSwapchains = &swapchain;
  present.pImageIndices = &index;
  const VkResult presented = vkQueuePresentKHR(context_->queue(), &present);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || acquired == VK_SUBOPTIMAL_KHR)
    return false;
  check(presented, "vkQueuePresentKHR");
  return true;
}

void Presenter::recordFrame(VkCommandBuffer cmd, VkImage source, VkExtent2D sourceExtent, std::uint32_t index,
                            const std::function<void(VkCommandBuffer)>& overlay) {
  const VkImage target = swapchain_->image(index);
  const VkExtent2D extent = swapchain_->extent();
  // The source was written by the renderer's earlier submission; make its writes visible here.
  transitionImage(cmd, source, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_READ_BIT);
  transitionImage(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                  VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {static_cast<std::int32_t>(sourceExtent.width), static_cast<std::int32_t>(sourceExtent.height),
                        1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {static_cast<std::int32_t>(extent.width), static_cast<std::int32_t>(extent.height), 1};
  const bool sameSize = sourceExtent.width == extent.width && sourceExtent.height == extent.height;
  vkCmdBlitImage(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                 &blit, sameSize ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
  transitionImage(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                  VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                  VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT);
  VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass.renderPass = overlayPass_.get();
  pass.framebuffer = framebuffers_[index].get();
  pass.renderArea = {{0, 0}, extent};
  vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
  if (overlay) overlay(cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace orbit::gpu
