#include "gpu/mesh_pipeline.hpp"

#include <array>
#include <span>

#include "gpu/compute_pipeline.hpp"
#include "gpu/embedded_shaders.hpp"
#include "gpu/vulkan_error.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

MeshLayout::MeshLayout(const Context& context) {
  VkDevice device = context.device();
  const VkDescriptorSetLayoutBinding bindings[2] = {
      {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}};
  VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  setInfo.bindingCount = 2;
  setInfo.pBindings = bindings;
  VkDescriptorSetLayout set = VK_NULL_HANDLE;
  check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &set), "vkCreateDescriptorSetLayout");
  set_ = UniqueDescriptorSetLayout(device, set);

  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(MaterialPush)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.setLayoutCount = 1;
  layoutInfo.pSetLayouts = &set;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout), "vkCreatePipelineLayout");
  layout_ = UniquePipelineLayout(device, layout);
}

namespace {

// Binding 0: the posed vertices (position, normal); binding 1: the mesh's texture coordinates;
// binding 2: its vertex colours, declared only by colored pipelines (the others read none).
constexpr VkVertexInputBindingDescription kVertexBindings[3] = {
    {0, sizeof(math::PackedVertex), VK_VERTEX_INPUT_RATE_VERTEX},
    {1, sizeof(float) * 2, VK_VERTEX_INPUT_RATE_VERTEX},
    {2, sizeof(float) * 4, VK_VERTEX_INPUT_RATE_VERTEX}};
constexpr VkVertexInputAttributeDescription kAttributes[4] = {
    {0, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(math::PackedVertex, position)},
    {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(math::PackedVertex, normal)},
    {2, 1, VK_FORMAT_R32G32_SFLOAT, 0},
    {3, 2, VK_FORMAT_R32G32B32A32_SFLOAT, 0}};

VkPipelineVertexInputStateCreateInfo vertexInputState(bool colored) {
  VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertexInput.vertexBindingDescriptionCount = colored ? 3 : 2;
  vertexInput.pVertexBindingDescriptions = kVertexBindings;
  vertexInput.vertexAttributeDescriptionCount = colored ? 4 : 3;
  vertexInput.pVertexAttributeDescriptions = kAttributes;
  return vertexInput;
}

// constant_id 0: LIGHTS, 1: TEXTURED, 2: RAY_DISTANCE (VkBool32s), 3: SHOW, 4: COLORED, in both
// stages; each constant four bytes of SpecializationConstants, in that order.
using SpecializationConstants = std::array<std::uint32_t, 5>;
constexpr VkSpecializationMapEntry kSpecializationEntries[5] = {
    {0, 0, 4}, {1, 4, 4}, {2, 8, 4}, {3, 12, 4}, {4, 16, 4}};

SpecializationConstants specializationConstants(const MeshVariant& variant) {
  return {variant.lights, variant.textured ? VK_TRUE : VK_FALSE, variant.rayDistance ? VK_TRUE : VK_FALSE,
          static_cast<std::uint32_t>(variant.shown), variant.colored ? VK_TRUE : VK_FALSE};
}

/// The SPIR-V of the variant's stages: the colored vertex shader reads binding 2; the fragment
/// shader lights the surface, writes the surface pass's maps or shows them.
std::span<const std::uint32_t> vertexCode(const MeshVariant& variant) {
  return variant.colored ? shaders::meshColoredVertex() : shaders::meshVertex();
}
std::span<const std::uint32_t> fragmentCode(const MeshVariant& variant) {
  return variant.shown != Shown::Lit ? shaders::surfaceViewFragment()
         : variant.surface           ? shaders::surfaceFragment()
                                     : shaders::meshFragment();
}

VkPipelineShaderStageCreateInfo shaderStage(VkShaderStageFlagBits stage, VkShaderModule module,
                                            const VkSpecializationInfo& specialization) {
  VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage = stage;
  info.module = module;
  info.pName = "main";
  info.pSpecializationInfo = &specialization;
  return info;
}

VkPipelineRasterizationStateCreateInfo rasterizationState(VkCullModeFlags cull) {
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = cull;
  // Counter-clockwise as seen in the upright image: the projection flips y into Vulkan's clip
  // space, and Vulkan's facing rule is stated in framebuffer coordinates (y down) with the sign
  // that makes this the counter-clockwise of the picture.
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  return raster;
}

VkPipelineDepthStencilStateCreateInfo depthState() {
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  return depth;
}

// Every colour attachment written whole, without blending.
constexpr VkColorComponentFlags kAllComponents =
    VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
constexpr VkPipelineColorBlendAttachmentState kBlendAttachments[2] = {{.colorWriteMask = kAllComponents},
                                                                      {.colorWriteMask = kAllComponents}};

VkPipelineColorBlendStateCreateInfo blendState(bool surface) {
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = surface ? 2 : 1;  // surface: normal and depth, object id
  blend.pAttachments = kBlendAttachments;
  return blend;
}

constexpr VkDynamicState kDynamicStates[2] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};

VkPipelineDynamicStateCreateInfo dynamicState() {
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = kDynamicStates;
  return dynamic;
}

}  // namespace

// Each fixed-function stage's create-info is made by the step named for it; those that point at
// data point at constants above or at this function's locals, which outlive the creation.
MeshPipeline::MeshPipeline(const Context& context, const MeshLayout& layout, VkRenderPass renderPass,
                           VkSampleCountFlagBits samples, const MeshVariant& variant) {
  const UniqueShaderModule vert = makeShaderModule(context, vertexCode(variant));
  const UniqueShaderModule frag = makeShaderModule(context, fragmentCode(variant));
  const SpecializationConstants constants = specializationConstants(variant);
  const VkSpecializationInfo specialization{5, kSpecializationEntries, sizeof constants, constants.data()};
  const VkPipelineShaderStageCreateInfo stages[2] = {
      shaderStage(VK_SHADER_STAGE_VERTEX_BIT, vert.get(), specialization),
      shaderStage(VK_SHADER_STAGE_FRAGMENT_BIT, frag.get(), specialization)};

  const VkPipelineVertexInputStateCreateInfo vertexInput = vertexInputState(variant.colored);
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;
  const VkPipelineRasterizationStateCreateInfo raster = rasterizationState(variant.cull);
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = samples;
  const VkPipelineDepthStencilStateCreateInfo depth = depthState();
  const VkPipelineColorBlendStateCreateInfo blend = blendState(variant.surface);
  const VkPipelineDynamicStateCreateInfo dynamic = dynamicState();

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.pDynamicState = &dynamic;
  info.layout = layout.get();
  info.renderPass = renderPass;
  info.subpass = 0;
  VkPipeline pipeline = VK_NULL_HANDLE;
  check(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
        "vkCreateGraphicsPipelines");
  pipeline_ = UniquePipeline(context.device(), pipeline);
}

}  // namespace orbit::gpu
