#include "gpu/material_bindings.hpp"

#include <cstdint>

#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

constexpr std::uint8_t kWhite[4] = {255, 255, 255, 255};

UniqueDescriptorPool makePool(const Context& context, std::uint32_t sets) {
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets},
                                         {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, sets}};
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = sets;
  info.poolSizeCount = 2;
  info.pPoolSizes = sizes;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  check(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool), "vkCreateDescriptorPool");
  return UniqueDescriptorPool(context.device(), pool);
}

/// Points binding 0 of `set` at the frame's uniforms and binding 1 at `texture`.
void writeSet(const Context& context, VkDescriptorSet set, const Buffer& frameUniforms,
              const VkDescriptorImageInfo& texture) {
  const VkDescriptorBufferInfo uniforms{frameUniforms.get(), 0, sizeof(FrameUniforms)};
  VkWriteDescriptorSet writes[2]{};
  writes[0].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  writes[0].dstSet = set;
  writes[0].dstBinding = 0;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  writes[0].pBufferInfo = &uniforms;
  writes[1] = writes[0];
  writes[1].dstBinding = 1;
  writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  writes[1].pBufferInfo = nullptr;
  writes[1].pImageInfo = &texture;
  vkUpdateDescriptorSets(context.device(), 2, writes, 0, nullptr);
}

}  // namespace

MaterialBindings::MaterialBindings(const Context& context, const MeshLayout& layout, const SceneGeometry& geometry,
                                   const Buffer& frameUniforms)
    : white_(context, 1, 1, kWhite),
      pool_(makePool(context, 1 + static_cast<std::uint32_t>(geometry.textureBindings().size()))) {
  allocateSets(context, layout, 1 + geometry.textureBindings().size());
  constexpr VkImageLayout kSampled = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  // The white texture's sampler is the first, the default sampling's.
  writeSet(context, sets_[0], frameUniforms, {samplerFor(context, {}), white_.view(), kSampled});
  const auto bindings = geometry.textureBindings();
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    const VkImageView view = geometry.textures()[bindings[i].texture]->view();
    writeSet(context, sets_[1 + i], frameUniforms, {samplerFor(context, bindings[i].sampling), view, kSampled});
  }
}

VkSampler MaterialBindings::samplerFor(const Context& context, const scene::TextureSampling& sampling) {
  auto it = samplers_.find(sampling);
  if (it == samplers_.end()) it = samplers_.emplace(sampling, makeTextureSampler(context, sampling)).first;
  return it->second.get();
}

void MaterialBindings::allocateSets(const Context& context, const MeshLayout& layout, std::size_t count) {
  const std::vector<VkDescriptorSetLayout> layouts(count, layout.set());
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_.get();
  alloc.descriptorSetCount = static_cast<std::uint32_t>(layouts.size());
  alloc.pSetLayouts = layouts.data();
  sets_.resize(layouts.size());
  check(vkAllocateDescriptorSets(context.device(), &alloc, sets_.data()), "vkAllocateDescriptorSets");
}

}  // namespace orbit::gpu
