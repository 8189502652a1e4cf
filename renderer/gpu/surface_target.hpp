#pragma once
// The single-sample target of the surface pass, drawn after the picture from the same posed
// vertices (shaders/surface.frag): attachment 0 RGBA32F holds the unit normal and the depth,
// attachment 1 R32_UINT the object id (0 = nothing), attachment 2 the depth test's own buffer.
// One sample, so each pixel's values come from the one surface at its centre, whatever the
// picture's antialiasing; a host-visible buffer takes both colour attachments back.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/device_image.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/unique_handle.hpp"
#include "image/surface_maps.hpp"

namespace orbit::gpu {

class SurfaceTarget {
 public:
  /// The size is checked by the picture's OffscreenTarget, made first.
  SurfaceTarget(const Context& context, std::uint32_t width, std::uint32_t height);
  SurfaceTarget(const SurfaceTarget&) = delete;
  SurfaceTarget& operator=(const SurfaceTarget&) = delete;
  /// Bytes of its images and readback buffer (for the memory estimate).
  static std::uint64_t bytesFor(std::uint32_t width, std::uint32_t height);

  VkRenderPass renderPass(PassPart part) const;
  VkFramebuffer framebuffer() const { return framebuffer_.get(); }
  VkExtent2D extent() const { return extent_; }

  /// Records, after the pass has ended, the copies of both colour attachments into the readback
  /// buffer and the barrier that makes them visible to the host.
  void recordReadback(VkCommandBuffer cmd) const;
  /// The maps from the readback buffer, once the recorded work has completed (the pass clears
  /// to what image/surface_maps.hpp says nothing seen holds: 0, 0, 0, +inf and id 0).
  image::SurfaceMaps readback() const;

 private:
  VkExtent2D extent_;
  VkFormat depthFormat_;
  DeviceImage surface_;  // RGBA32F: normal xyz, depth
  DeviceImage id_;       // R32_UINT
  DeviceImage depth_;
  Buffer readback_;             // the surface image's texels, then the ids'
  UniqueRenderPass passes_[3];  // by PassPart
  UniqueFramebuffer framebuffer_;
};

}  // namespace orbit::gpu
