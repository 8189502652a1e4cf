#include "gpu/edge_filter_pass.hpp"

#include <array>

#include "gpu/device_image.hpp"
#include "gpu/embedded_shaders.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

struct Push {
  std::uint32_t width, height;
  float texelX, texelY;
};

constexpr std::array<VkDescriptorType, 2> kBindings{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};

/// Linear filtering, clamped at the border: taps past the edge of the picture repeat its rim.
UniqueSampler makeClampedSampler(const Context& context) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.maxLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  check(vkCreateSampler(context.device(), &info, nullptr, &sampler), "vkCreateSampler");
  return UniqueSampler(context.device(), sampler);
}

}  // namespace

EdgeFilterPass::EdgeFilterPass(const Context& context, VkImage image, VkImageView picture, const Buffer& readback,
                               VkExtent2D extent)
    : image_(image),
      extent_(extent),
      layout_(context, kBindings, sizeof(Push)),
      sampler_(makeClampedSampler(context)),
      sets_(context, layout_, 1) {
  const UniqueShaderModule module = makeShaderModule(context, shaders::edgeFilter());
  pipeline_ = makeComputePipeline(context, layout_, module.get(), {});
  sets_.reset(1);
  set_ = sets_.allocate();
  const VkDescriptorImageInfo imageInfo{sampler_.get(), picture, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  const VkDescriptorBufferInfo bufferInfo{readback.get(), 0, VK_WHOLE_SIZE};
  VkWriteDescriptorSet writes[2]{{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET}};
  writes[0].dstSet = set_;
  writes[0].dstBinding = 0;
  writes[0].descriptorCount = 1;
  writes[0].descriptorType = kBindings[0];
  writes[0].pImageInfo = &imageInfo;
  writes[1] = writes[0];
  writes[1].dstBinding = 1;
  writes[1].descriptorType = kBindings[1];
  writes[1].pImageInfo = nullptr;
  writes[1].pBufferInfo = &bufferInfo;
  vkUpdateDescriptorSets(context.device(), 2, writes, 0, nullptr);
}

void EdgeFilterPass::record(VkCommandBuffer cmd) const {
  // The copy read the image and wrote the buffer: the shader reads the one and rewrites the other.
  transitionImage(cmd, image_, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT,
                  VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
  VkMemoryBarrier copied{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  copied.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  copied.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &copied, 0,
                       nullptr, 0, nullptr);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline(), 0, 1, &set_, 0, nullptr);
  const Push push{extent_.width, extent_.height, 1.0f / float(extent_.width), 1.0f / float(extent_.height)};
  vkCmdPushConstants(cmd, layout_.pipeline(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
  vkCmdDispatch(cmd, (extent_.width + 7) / 8, (extent_.height + 7) / 8, 1);
  VkMemoryBarrier filtered{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  filtered.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  filtered.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &filtered, 0,
                       nullptr, 0, nullptr);
}

}  // namespace orbit::gpu
