#pragma once
// A compute pipeline whose descriptor set 0 holds `storageBuffers` storage buffers at bindings
// 0..n-1, with push constants and specialization constants 0..m-1 (each 32 bits).

#include <cstdint>
#include <span>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

struct ComputePipelineDesc {
  std::span<const std::uint32_t> spirv;
  std::uint32_t storageBuffers = 0;
  std::uint32_t pushConstantBytes = 0;
  std::span<const std::uint32_t> specialization;  ///< values of constant_id 0, 1, ...
};

class ComputePipeline {
 public:
  ComputePipeline(const Context& context, const ComputePipelineDesc& desc);

  VkPipeline get() const { return pipeline_.get(); }
  VkPipelineLayout layout() const { return layout_.get(); }
  VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }

 private:
  UniqueDescriptorSetLayout setLayout_;
  UniquePipelineLayout layout_;
  UniquePipeline pipeline_;  // destroyed first
};

/// A descriptor pool for up to `sets` sets of `buffersPerSet` storage buffers, reset as a whole.
class StorageDescriptorPool {
 public:
  StorageDescriptorPool(const Context& context, std::uint32_t sets, std::uint32_t buffersPerSet);
  /// Frees every set allocated so far (none may be in use by the GPU).
  void reset();
  /// A set of `layout` whose bindings 0..n-1 refer to the given buffer ranges.
  VkDescriptorSet allocate(VkDescriptorSetLayout layout, std::span<const VkDescriptorBufferInfo> buffers);
  std::uint32_t capacity() const { return sets_; }

 private:
  VkDevice device_;
  std::uint32_t sets_;
  UniqueDescriptorPool pool_;
};

}  // namespace orbit::gpu
