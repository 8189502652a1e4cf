// The plain-draw baseline (issue 13): the same mesh, framed as `orbit render` frames it, drawn
// by the plainest Vulkan program: position and normal in (24 bytes a vertex), Lambert, UNORM
// colour, D32 depth, one sample or four, back faces culled or not. It prints its steady draw time
// (the median of --frames submissions, each waited for), which bench/draw_bench.py sets beside
// Orbit's own.
//
//   orbit_plain_draw MODEL.obj [--size 1024x1024] [--cull back|none] [--samples 1|4] [--frames 20]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>
#include <glm/mat4x4.hpp>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/device_image.hpp"
#include "gpu/vulkan_error.hpp"
#include "plain_frag.h"
#include "plain_vert.h"
#include "render/frame_setup.hpp"
#include "render/scene_loading.hpp"
#include "scene/scene_json.hpp"

namespace {

using namespace orbit;

struct Options {
  std::string model;
  std::uint32_t width = 1024, height = 1024, samples = 1, frames = 20;
  bool cull = true;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&] {
      return i + 1 < argc ? std::string(argv[++i]) : throw std::runtime_error(a + " needs a value");
    };
    if (a == "--size") {
      const std::string v = value();
      if (std::sscanf(v.c_str(), "%ux%u", &o.width, &o.height) != 2) throw std::runtime_error("--size WxH");
    } else if (a == "--cull") {
      o.cull = value() == "back";
    } else if (a == "--samples") {
      o.samples = static_cast<std::uint32_t>(std::stoul(value()));
    } else if (a == "--frames") {
      o.frames = static_cast<std::uint32_t>(std::stoul(value()));
    } else {
      o.model = a;
    }
  }
  if (o.samples != 1 && o.samples != 4) throw std::runtime_error("--samples must be 1 or 4");
  if (o.frames == 0) throw std::runtime_error("--frames must be at least 1");
  if (o.model.empty())
    throw std::runtime_error("usage: orbit_plain_draw MODEL.obj [--size WxH] [--cull back|none] [--samples 1|4]");
  return o;
}

/// Interleaved position and normal, and the indices, of the scene's one mesh.
struct PlainMesh {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  glm::mat4 viewProjection{1.0f};
};

PlainMesh loadFramed(const Options& o) {
  const scene::Scene scene = render::loadScene(o.model);
  // In the triangle order Orbit draws sequences with (vertex-cache order): the same work.
  const render::LoadedMeshes loaded = render::loadMeshes(scene, render::MeshUse::ManyFrames);
  const scene::Mesh& mesh = loaded.meshes.at(scene.meshes.front().source);
  PlainMesh plain;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    for (const glm::vec3& v : {mesh.positions[i], mesh.normals[i]})
      plain.vertices.insert(plain.vertices.end(), {v.x, v.y, v.z});
  plain.indices = mesh.indices;
  const double aspect = double(o.width) / double(o.height);
  plain.viewProjection = glm::mat4(
      render::resolveCamera(scene.camera,
                            render::sceneExtent(render::geometryObjects(scene, loaded),
                                                render::ScenePosing(scene, loaded).transforms(0.0)),
                            aspect)
          .viewProjection);
  return plain;
}

gpu::UniqueRenderPass makeRenderPass(const gpu::Context& context, VkSampleCountFlagBits samples) {
  VkAttachmentDescription attachments[2]{};
  attachments[0].format = VK_FORMAT_R8G8B8A8_UNORM;
  attachments[0].samples = samples;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachments[1] = attachments[0];
  attachments[1].format = VK_FORMAT_D32_SFLOAT;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  const VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  const VkAttachmentReference depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color;
  subpass.pDepthStencilAttachment = &depth;
  VkSubpassDependency dependency{};  // the previous frame's attachment writes before this one's
  dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT;
  dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &dependency;
  VkRenderPass pass = VK_NULL_HANDLE;
  gpu::check(vkCreateRenderPass(context.device(), &info, nullptr, &pass), "vkCreateRenderPass");
  return gpu::UniqueRenderPass(context.device(), pass);
}

gpu::UniqueShaderModule module(const gpu::Context& context, const std::uint32_t* code, std::size_t bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = code;
  VkShaderModule m = VK_NULL_HANDLE;
  gpu::check(vkCreateShaderModule(context.device(), &info, nullptr, &m), "vkCreateShaderModule");
  return gpu::UniqueShaderModule(context.device(), m);
}

struct Pipeline {
  gpu::UniquePipelineLayout layout;
  gpu::UniquePipeline pipeline;
};

// About 70 lines, as the renderer's own pipeline is (renderer/gpu/mesh_pipeline.cpp): one
// create-info a fixed-function stage, read top to bottom.
Pipeline makePipeline(const gpu::Context& context, VkRenderPass pass, const Options& o) {
  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  gpu::check(vkCreatePipelineLayout(context.device(), &layoutInfo, nullptr, &layout), "vkCreatePipelineLayout");
  Pipeline p{gpu::UniquePipelineLayout(context.device(), layout), {}};

  const gpu::UniqueShaderModule vert = module(context, orbit_plain_vert, sizeof orbit_plain_vert);
  const gpu::UniqueShaderModule frag = module(context, orbit_plain_frag, sizeof orbit_plain_frag);
  VkPipelineShaderStageCreateInfo stages[2]{{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                            {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vert.get();
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = frag.get();
  stages[1].pName = "main";
  const VkVertexInputBindingDescription binding{0, 6 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX};
  const VkVertexInputAttributeDescription attributes[2]{{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 3 * sizeof(float)}};
  VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  input.vertexBindingDescriptionCount = 1;
  input.pVertexBindingDescriptions = &binding;
  input.vertexAttributeDescriptionCount = 2;
  input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  const VkViewport viewport{0, 0, float(o.width), float(o.height), 0, 1};
  const VkRect2D scissor{{0, 0}, {o.width, o.height}};
  VkPipelineViewportStateCreateInfo viewportState{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewportState.viewportCount = 1;
  viewportState.pViewports = &viewport;
  viewportState.scissorCount = 1;
  viewportState.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = o.cull ? VK_CULL_MODE_BACK_BIT : VK_CULL_MODE_NONE;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;  // as Orbit's projection leaves OBJ's winding
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = static_cast<VkSampleCountFlagBits>(o.samples);
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo blending{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blending.attachmentCount = 1;
  blending.pAttachments = &blend;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewportState;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blending;
  info.layout = p.layout.get();
  info.renderPass = pass;
  VkPipeline pipeline = VK_NULL_HANDLE;
  gpu::check(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
             "vkCreateGraphicsPipelines");
  p.pipeline = gpu::UniquePipeline(context.device(), pipeline);
  return p;
}

gpu::Buffer filled(const gpu::Context& context, const void* data, std::size_t bytes, VkBufferUsageFlags usage) {
  gpu::Buffer buffer(context, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUse::Device);
  gpu::upload(context, buffer, data, bytes);
  return buffer;
}

int run(const Options& o) {
  const PlainMesh mesh = loadFramed(o);
  const gpu::Context context(gpu::contextOptionsFromEnvironment(""));
  const auto samples = static_cast<VkSampleCountFlagBits>(o.samples);
  const gpu::DeviceImage color(context, {o.width, o.height, VK_FORMAT_R8G8B8A8_UNORM,
                                         VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, samples, VK_IMAGE_ASPECT_COLOR_BIT});
  const gpu::DeviceImage depth(
      context, {o.width, o.height, VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, samples,
                VK_IMAGE_ASPECT_DEPTH_BIT});
  const gpu::UniqueRenderPass pass = makeRenderPass(context, samples);
  const VkImageView views[2] = {color.view(), depth.view()};
  VkFramebufferCreateInfo fbInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fbInfo.renderPass = pass.get();
  fbInfo.attachmentCount = 2;
  fbInfo.pAttachments = views;
  fbInfo.width = o.width;
  fbInfo.height = o.height;
  fbInfo.layers = 1;
  VkFramebuffer fb = VK_NULL_HANDLE;
  gpu::check(vkCreateFramebuffer(context.device(), &fbInfo, nullptr, &fb), "vkCreateFramebuffer");
  const gpu::UniqueFramebuffer framebuffer(context.device(), fb);
  const Pipeline pipeline = makePipeline(context, pass.get(), o);
  const gpu::Buffer vertices =
      filled(context, mesh.vertices.data(), mesh.vertices.size() * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  const gpu::Buffer indices = filled(context, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                                     VK_BUFFER_USAGE_INDEX_BUFFER_BIT);

  gpu::CommandRunner runner(context);
  runner.record([&](VkCommandBuffer cmd) {
    VkClearValue clears[2]{};
    clears[0].color = {{0.1f, 0.1f, 0.12f, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = pass.get();
    begin.framebuffer = framebuffer.get();
    begin.renderArea = {{0, 0}, {o.width, o.height}};
    begin.clearValueCount = 2;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline.get());
    vkCmdPushConstants(cmd, pipeline.layout.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4),
                       &mesh.viewProjection);
    const VkBuffer buffer = vertices.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
    vkCmdBindIndexBuffer(cmd, indices.get(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cmd, static_cast<std::uint32_t>(mesh.indices.size()), 1, 0, 0, 0);
    vkCmdEndRenderPass(cmd);
  });
  std::vector<double> ms;
  for (std::uint32_t f = 0; f <= o.frames; ++f) {  // frame 0 pays first use, and is not counted
    const auto start = std::chrono::steady_clock::now();
    runner.submitAndWait();
    if (f > 0)
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  std::printf(
      "plain draw: %s, %ux%u, %u sample%s, cull %s, %zu triangles: median %.2f ms, min %.2f ms over %u frames\n",
      o.model.c_str(), o.width, o.height, o.samples, o.samples == 1 ? "" : "s", o.cull ? "back" : "none",
      mesh.indices.size() / 3, ms[ms.size() / 2], ms.front(), o.frames);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbit_plain_draw: %s\n", e.what());
    return 1;
  }
}
