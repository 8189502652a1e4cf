#pragma once
// The window's swapchain: FIFO presentation (vsync, never tearing, available everywhere), one
// image more than the surface's minimum so that acquiring never waits for the presentation
// engine to let go, an sRGB format when the surface offers one, and a view per image.
// Recreated whenever the framebuffer's size changes or the surface reports it out of date.

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

class Swapchain {
 public:
  /// A swapchain for context.surface() of the size `wanted` (clamped to what the surface
  /// allows; the surface's own size where it dictates one). `old`, when given, is retired.
  /// The images can be blitted to and rendered into. Throws GpuError.
  Swapchain(const Context& context, VkExtent2D wanted, VkSwapchainKHR old = VK_NULL_HANDLE);
  /// False while the surface has no area (a minimized window on some systems).
  static bool hasArea(const Context& context);

  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkSwapchainKHR get() const { return swapchain_.get(); }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  std::uint32_t imageCount() const { return static_cast<std::uint32_t>(images_.size()); }
  VkImage image(std::uint32_t i) const { return images_.at(i); }
  VkImageView view(std::uint32_t i) const { return views_.at(i).get(); }

 private:
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  // Destruction runs bottom-up: the views before the swapchain that owns their images.
  UniqueSwapchain swapchain_;
  std::vector<VkImage> images_;  // owned by the swapchain
  std::vector<UniqueImageView> views_;
};

}  // namespace orbit::gpu
