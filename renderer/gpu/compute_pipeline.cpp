#include "gpu/compute_pipeline.hpp"

#include <algorithm>
#include <map>

#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {

ComputeLayout::ComputeLayout(const Context& context, std::span<const VkDescriptorType> bindings,
                             std::uint32_t pushConstantBytes)
    : bindings_(bindings.begin(), bindings.end()) {
  VkDevice device = context.device();
  std::vector<VkDescriptorSetLayoutBinding> entries(bindings.size());
  for (std::uint32_t i = 0; i < entries.size(); ++i)
    entries[i] = {i, bindings[i], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = static_cast<std::uint32_t>(entries.size());
  setInfo.pBindings = entries.data();
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &set), "vkCreateDescriptorSetLayout");
  set_ = UniqueDescriptorSetLayout(device, set);

  const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = 1;
  info.pSetLayouts = &set;
  info.pushConstantRangeCount = pushConstantBytes > 0 ? 1 : 0;
  info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  check(vkCreatePipelineLayout(device, &info, nullptr, &layout), "vkCreatePipelineLayout");
  layout_ = UniquePipelineLayout(device, layout);
}

UniqueShaderModule makeShaderModule(const Context& context, std::span<const std::uint32_t> spirv) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  check(vkCreateShaderModule(context.device(), &info, nullptr, &module), "vkCreateShaderModule");
  return UniqueShaderModule(context.device(), module);
}

UniquePipeline makeComputePipeline(const Context& context, const ComputeLayout& layout, VkShaderModule module,
                                   std::span<const std::uint32_t> specialization) {
  std::vector<VkSpecializationMapEntry> entries(specialization.size());
  for (std::uint32_t i = 0; i < entries.size(); ++i)
    entries[i] = {i, i * static_cast<std::uint32_t>(sizeof(std::uint32_t)), sizeof(std::uint32_t)};
  const VkSpecializationInfo spec{static_cast<std::uint32_t>(entries.size()), entries.data(),
                                  specialization.size_bytes(), specialization.data()};
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  info.stage.module = module;
  info.stage.pName = "main";
  info.stage.pSpecializationInfo = entries.empty() ? nullptr : &spec;
  info.layout = layout.pipeline();
  VkPipeline pipeline = VK_NULL_HANDLE;
  check(vkCreateComputePipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
        "vkCreateComputePipelines");
  return UniquePipeline(context.device(), pipeline);
}

UniqueBufferView makeBufferView(const Context& context, VkBuffer buffer, VkFormat format, VkDeviceSize offset,
                                VkDeviceSize range) {
  VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
  info.buffer = buffer;
  info.format = format;
  info.offset = offset;
  info.range = range;
  VkBufferView view = VK_NULL_HANDLE;
  check(vkCreateBufferView(context.device(), &info, nullptr, &view), "vkCreateBufferView");
  return UniqueBufferView(context.device(), view);
}

DescriptorSets::DescriptorSets(const Context& context, const ComputeLayout& layout, std::uint32_t capacity)
    : context_(&context), layout_(&layout) {
  reset(capacity);
}

void DescriptorSets::reset(std::uint32_t sets) {
  if (pool_ && sets <= capacity_) {
    check(vkResetDescriptorPool(context_->device(), pool_.get(), 0), "vkResetDescriptorPool");
    return;
  }
  capacity_ = std::max(sets, 1u);
  std::map<VkDescriptorType, std::uint32_t> perType;
  for (VkDescriptorType type : layout_->bindings()) perType[type] += capacity_;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : perType) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = capacity_;
  info.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  info.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  check(vkCreateDescriptorPool(context_->device(), &info, nullptr, &pool), "vkCreateDescriptorPool");
  pool_ = UniqueDescriptorPool(context_->device(), pool);
}

VkDescriptorSet DescriptorSets::allocate() {
  const VkDescriptorSetLayout set = layout_->set();
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_.get();
  alloc.descriptorSetCount = 1;
  alloc.pSetLayouts = &set;
  VkDescriptorSet out = VK_NULL_HANDLE;
  check(vkAllocateDescriptorSets(context_->device(), &alloc, &out), "vkAllocateDescriptorSets");
  return out;
}

void DescriptorSets::write(VkDescriptorSet set, std::uint32_t binding, const VkDescriptorBufferInfo& range,
                           VkBufferView view) const {
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = layout_->bindings()[binding];
  const bool texel = w.descriptorType == VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER ||
                     w.descriptorType == VK_DESCRIPTOR_TYPE_STORAGE_TEXEL_BUFFER;
  if (texel) {
    w.pTexelBufferView = &view;
  } else {
    w.pBufferInfo = &range;
  }
  vkUpdateDescriptorSets(context_->device(), 1, &w, 0, nullptr);
}

}  // namespace orbit::gpu
