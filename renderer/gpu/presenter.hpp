#pragma once
// Shows finished pictures in the window. Each frame: acquire a swapchain image, blit the
// renderer's resolved colour image into it (scaling if the sizes differ), run an overlay (the
// viewer's readout) in a render pass on top, and present. One frame in flight: the CPU waits
// for each frame before building the next, which on lavapipe costs nothing (the CPU is the GPU)
// and keeps the delay from input to the presented frame at one frame.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/swapchain.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

class Presenter {
 public:
  /// Throws GpuError when the context has no surface.
  Presenter(const Context& context, VkExtent2D size);
  Presenter(const Presenter&) = delete;
  Presenter& operator=(const Presenter&) = delete;
  ~Presenter();

  /// Recreates the swapchain (and the overlay's framebuffers) for a framebuffer of `size`.
  /// Returns false, changing nothing, when the surface has no area now (the window was
  /// minimized meanwhile): the caller waits and tries again.
  bool resize(VkExtent2D size);

  /// The overlay's render pass: one colour attachment in the swapchain's format, loaded (the
  /// blitted picture is kept) and left ready to present. Kept across resizes; a new one (and
  /// so a new handle) only when the swapchain's format changes.
  VkRenderPass overlayPass() const { return overlayPass_.get(); }
  std::uint32_t imageCount() const { return swapchain_->imageCount(); }
  VkExtent2D extent() const { return swapchain_->extent(); }

  /// Presents `source` (a colour image in TRANSFER_SRC_OPTIMAL layout, written by earlier,
  /// completed work) with `overlay` recorded inside the overlay pass. Returns false when the
  /// swapchain no longer matches the window (out of date or suboptimal): the caller resizes.
  bool present(VkImage source, VkExtent2D sourceExtent, const std::function<void(VkCommandBuffer)>& overlay);

 private:
  void createTargets();

  const Context* context_;
  // Destruction runs bottom-up: framebuffers before the pass and the swapchain's views.
  std::unique_ptr<Swapchain> swapchain_;
  UniqueRenderPass overlayPass_;
  VkFormat overlayFormat_ = VK_FORMAT_UNDEFINED;
  std::vector<UniqueFramebuffer> framebuffers_;
  std::vector<UniqueSemaphore> rendered_;  // one per swapchain image: present waits on it
  UniqueSemaphore acquired_;
  CommandRunner runner_;
};

}  // namespace orbit::gpu
