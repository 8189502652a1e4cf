#pragma once
// The mesh pipelines a renderer draws with, one per MeshVariant, made at first use (each costs
// a shader compile), all of one MeshLayout, so that descriptor sets and push constants stay
// bound when a draw switches pipelines.

#include <map>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/mesh_pipeline.hpp"

namespace orbit::gpu {

class PipelineCache {
 public:
  explicit PipelineCache(const Context& context);
  PipelineCache(const PipelineCache&) = delete;
  PipelineCache& operator=(const PipelineCache&) = delete;

  const MeshLayout& layout() const { return layout_; }
  /// The variant's pipeline. One not made yet is made now, for render passes compatible with
  /// `pass` and `samples` samples (ignored when it exists).
  VkPipeline get(const MeshVariant& variant, VkRenderPass pass, VkSampleCountFlagBits samples);

 private:
  const Context* context_;
  MeshLayout layout_;
  std::map<MeshVariant, MeshPipeline> pipelines_;  // destroyed before the layout they use
};

}  // namespace orbit::gpu
