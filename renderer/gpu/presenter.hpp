#pragma once
// Shows finished pictures in the window. Each frame: acquire a swapchain image, blit the
// renderer's resolved colour image into it (scaling if the sizes differ), run an overlay (the
// viewer's readout) in a render pass on top, and present. Two frames in flight: present()
// submits its frame without waiting for it, so that the blit, the overlay and the window
// system's copy of frame N run while the CPU handles input and draws frame N + 1; each of the
// two slots (command buffer, fence, acquire semaphore) is waited for only when it comes round
// again. The renderer's next draw is ordered after the blit that reads its picture by its
// render pass's external dependency (offscreen_target.cpp), and the overlay's buffers rotate
// over at least two frames (overlay.cpp). Whoever destroys what a frame in flight uses (the
// renderers, the overlay) calls waitIdle() first.

#include <cstddef>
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

  /// Waits until the frames in flight have completed.
  void waitIdle() const;

  static constexpr std::size_t kFramesInFlight = 2;

 private:
  struct Slot {
    explicit Slot(const Context& context);
    CommandRunner runner;
    UniqueSemaphore acquired;  // signalled by the acquire, waited for by this slot's blit
  };
  void recordFrame(VkCommandBuffer cmd, VkImage source, VkExtent2D sourceExtent, std::uint32_t index,
                   const std::function<void(VkCommandBuffer)>& overlay);

  void createTargets();

  const Context* context_;
  // Destruction runs bottom-up: framebuffers before the pass and the swapchain's views.
  std::unique_ptr<Swapchain> swapchain_;
  UniqueRenderPass overlayPass_;
  VkFormat overlayFormat_ = VK_FORMAT_UNDEFINED;
  std::vector<UniqueFramebuffer> framebuffers_;
  std::vector<UniqueSemaphore> rendered_;     // one per swapchain image: present waits on it
  std::vector<std::unique_ptr<Slot>> slots_;  // kFramesInFlight of them
  std::size_t next_ = 0;                      // the slot the next present() uses
};

}  // namespace orbit::gpu
