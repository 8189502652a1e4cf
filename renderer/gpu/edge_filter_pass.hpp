#pragma once
// The post-process edge filter (shaders/edge_filter.comp) of `--aa edge`: after the readback
// copy of a one-sample picture, it rewrites the readback buffer's pixels that sit on an edge
// with a blend along it. Records into the frame's command buffer; owns its pipeline, sampler
// and descriptor set, which point at the target's colour image and readback buffer.

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

class EdgeFilterPass {
 public:
  /// `picture`: a view of the resolved colour image (sRGB, sampled); `readback`: its RGBA8
  /// copy, `extent` pixels, which the pass rewrites where there are edges.
  EdgeFilterPass(const Context& context, VkImage image, VkImageView picture, const Buffer& readback, VkExtent2D extent);
  EdgeFilterPass(const EdgeFilterPass&) = delete;
  EdgeFilterPass& operator=(const EdgeFilterPass&) = delete;

  /// After the copy of the image (in TRANSFER_SRC_OPTIMAL) into the readback buffer: the image
  /// to SHADER_READ_ONLY_OPTIMAL, the dispatch, and the barrier that makes the buffer visible to
  /// the host. The image stays in SHADER_READ_ONLY_OPTIMAL (the next render pass starts from
  /// UNDEFINED).
  void record(VkCommandBuffer cmd) const;

 private:
  VkImage image_;
  VkExtent2D extent_;
  ComputeLayout layout_;
  UniquePipeline pipeline_;
  UniqueSampler sampler_;
  DescriptorSets sets_;  // one set, written once
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

}  // namespace orbit::gpu
