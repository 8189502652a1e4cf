#include "gpu/pipeline_cache.hpp"

namespace orbit::gpu {

PipelineCache::PipelineCache(const Context& context) : context_(&context), layout_(context) {}

VkPipeline PipelineCache::get(const MeshVariant& variant, VkRenderPass pass, VkSampleCountFlagBits samples) {
  auto it = pipelines_.find(variant);
  if (it == pipelines_.end()) it = pipelines_.try_emplace(variant, *context_, layout_, pass, samples, variant).first;
  return it->second.get();
}

}  // namespace orbit::gpu
