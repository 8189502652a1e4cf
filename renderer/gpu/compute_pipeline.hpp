#pragma once
// Compute pipelines and their descriptors. A ComputeLayout is set 0 (one descriptor per
// binding, of the given types) plus push constants, shared by the specializations of a shader;
// each specialization is a pipeline of its own (constant_id 0, 1, ..., 32 bits each).

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"

namespace orbit::gpu {

class ComputeLayout {
 public:
  /// bindings[i] is the type of binding i of set 0, visible to the compute stage.
  ComputeLayout(const Context& context, std::span<const VkDescriptorType> bindings, std::uint32_t pushConstantBytes);

  VkDescriptorSetLayout set() const { return set_.get(); }
  VkPipelineLayout pipeline() const { return layout_.get(); }
  std::span<const VkDescriptorType> bindings() const { return bindings_; }

 private:
  std::vector<VkDescriptorType> bindings_;
  UniqueDescriptorSetLayout set_;
  UniquePipelineLayout layout_;  // destroyed before the set layout it names
};

UniqueShaderModule makeShaderModule(const Context& context, std::span<const std::uint32_t> spirv);

/// The pipeline of `module`'s main with the given specialization constants.
UniquePipeline makeComputePipeline(const Context& context, const ComputeLayout& layout, VkShaderModule module,
                                   std::span<const std::uint32_t> specialization);

/// A view of buffer bytes [offset, offset + range) as texels of `format`.
UniqueBufferView makeBufferView(const Context& context, VkBuffer buffer, VkFormat format, VkDeviceSize offset,
                                VkDeviceSize range);

/// Sets of one ComputeLayout, allocated from a pool that grows on demand and is reset as a whole.
class DescriptorSets {
 public:
  DescriptorSets(const Context& context, const ComputeLayout& layout, std::uint32_t capacity);
  /// Frees every set and makes room for `sets` of them; none may still be in use by the GPU.
  void reset(std::uint32_t sets);
  /// A set whose bindings still have to be written (write()).
  VkDescriptorSet allocate();
  /// Points binding `binding` of `set` at a buffer range, or at a texel view when the binding
  /// is a texel buffer (then `view` is used and `range` ignored).
  void write(VkDescriptorSet set, std::uint32_t binding, const VkDescriptorBufferInfo& range,
             VkBufferView view = VK_NULL_HANDLE) const;

 private:
  const Context* context_;
  const ComputeLayout* layout_;
  std::uint32_t capacity_ = 0;
  UniqueDescriptorPool pool_;
};

}  // namespace orbit::gpu
