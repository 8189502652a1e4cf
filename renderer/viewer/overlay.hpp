#pragma once
// The viewer's readout (readout.hpp) drawn with Dear ImGui (Debian's libimgui-dev, its GLFW and
// Vulkan backends) into the presenter's overlay pass, on top of the rendered picture. It takes
// no input: the camera keeps every click and key. Screenshots never include it (they are the
// offscreen picture, before the overlay).

#include <string>
#include <vector>

#include "gpu/context.hpp"
#include "gpu/presenter.hpp"
#include "gpu/unique_handle.hpp"
#include "viewer/window.hpp"

namespace orbit::viewer {

class Overlay {
 public:
  Overlay(const Window& window, const gpu::Context& context, const gpu::Presenter& presenter);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  /// Lays out this frame's readout (nothing when `lines` is empty).
  void build(const std::vector<std::string>& lines);
  /// Records the laid-out frame into the overlay pass.
  void record(VkCommandBuffer cmd) const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  gpu::UniqueDescriptorPool pool_;  // outlives the backend's descriptor sets (freed in ~Overlay first)
};

}  // namespace orbit::viewer
