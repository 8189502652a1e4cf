#include "gpu/draw_recorder.hpp"

#include <cstring>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.hpp"
#include "image/surface_maps.hpp"

namespace orbit::gpu {
namespace {

/// The picture's pipeline of a lit draw.
MeshVariant litVariant(VkCullModeFlags cull, std::uint32_t lights, const Draw& draw) {
  return {.cull = cull, .lights = lights, .textured = draw.texture >= 0, .colored = draw.colored};
}

}  // namespace

DrawRecorder::DrawRecorder(const Context& context, const SceneGeometry& geometry, const OffscreenTarget& target)
    : context_(&context),
      geometry_(&geometry),
      target_(&target),
      pipelines_(context),
      frameUniforms_(context, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Staging),
      materials_(context, pipelines_.layout(), geometry, frameUniforms_) {}

void DrawRecorder::writeFrameUniforms(const FrameParams& frame) {
  if (frame.lights.size() > kMaxLights)
    throw InternalError("at most " + std::to_string(kMaxLights) + " lights reach the GPU, got " +
                        std::to_string(frame.lights.size()));
  FrameUniforms u{};
  u.viewProjection = glm::mat4(frame.viewProjection);
  u.eye = glm::vec4(glm::vec3(frame.eye), 1.0f);
  u.ambient = glm::vec4(frame.ambient, 0.0f);
  for (std::size_t i = 0; i < frame.lights.size(); ++i) {
    u.toLight[i] = glm::vec4(-glm::normalize(frame.lights[i].direction), 0.0f);
    u.lightColor[i] = glm::vec4(frame.lights[i].color, 0.0f);
  }
  u.counts = glm::uvec4(static_cast<std::uint32_t>(frame.lights.size()), 0u, 0u, 0u);
  u.viewAxis = glm::vec4(glm::normalize(glm::vec3(frame.viewAxis)), 0.0f);
  u.depthRange = glm::vec4(frame.depthRange, 0.0f, 0.0f);
  std::memcpy(frameUniforms_.mapped(), &u, sizeof u);
}

void DrawRecorder::recordPart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces,
                              const FrameParams& frame) {
  recordPicture(cmd, part, pieces, frame);
  if (surface_) recordSurface(cmd, part, pieces);
}

void DrawRecorder::setSurfacePass(bool on, bool rayDistance) {
  surface_ =
      on ? std::make_unique<SurfaceTarget>(*context_, target_->extent().width, target_->extent().height) : nullptr;
  rayDistance_ = rayDistance;
}

void DrawRecorder::preparePipelines(std::uint32_t lights) {
  for (const Draw& draw : geometry_->draws()) {
    for (const VkCullModeFlags cull : {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT}) {
      if (cull == VK_CULL_MODE_FRONT_BIT && draw.cullBackFaces) continue;
      pipeline(litVariant(cull, lights, draw));
      if (surface_) pipeline(surfaceVariant(cull));
    }
  }
}

MeshVariant DrawRecorder::surfaceVariant(VkCullModeFlags cull) const {
  return {.cull = cull, .lights = 0, .surface = true, .rayDistance = rayDistance_};
}

VkPipeline DrawRecorder::pipeline(const MeshVariant& variant) {
  if (variant.surface) return pipelines_.get(variant, surface_->renderPass(PassPart::Whole), VK_SAMPLE_COUNT_1_BIT);
  return pipelines_.get(variant, target_->renderPass(), target_->samples());
}

void DrawRecorder::recordPicture(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces,
                                 const FrameParams& frame) {
  VkClearValue clears[2]{};
  clears[0].color = {{frame.clear.r, frame.clear.g, frame.clear.b, frame.clear.a}};
  clears[1].depthStencil = {1.0f, 0};
  const VkRenderPass pass = part == PassPart::Whole   ? target_->renderPass()
                            : part == PassPart::First ? target_->firstPartPass()
                                                      : target_->nextPartPass();
  beginPass(cmd, pass, target_->framebuffer(), clears);
  const auto lights = static_cast<std::uint32_t>(frame.lights.size());
  const Shown shown = frame.shown;
  if (shown == Shown::Lit)
    recordDraws(cmd, pieces, false,
                [lights](VkCullModeFlags cull, const Draw& draw) { return litVariant(cull, lights, draw); });
  else
    recordDraws(cmd, pieces, true, [shown](VkCullModeFlags cull, const Draw&) {
      return MeshVariant{.cull = cull, .lights = 0, .shown = shown};
    });
  vkCmdEndRenderPass(cmd);
}

void DrawRecorder::recordSurface(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces) {
  VkClearValue clears[3]{};  // nothing seen: normal 0, depth +inf, id 0; the depth buffer 1
  clears[0].color.float32[3] = image::kBackgroundDepth;
  clears[2].depthStencil = {1.0f, 0};
  beginPass(cmd, surface_->renderPass(part), surface_->framebuffer(), clears);
  recordDraws(cmd, pieces, true, [this](VkCullModeFlags cull, const Draw&) { return surfaceVariant(cull); });
  vkCmdEndRenderPass(cmd);
}

void DrawRecorder::recordDraws(VkCommandBuffer cmd, const std::vector<DrawPiece>& pieces, bool objectIds,
                               const std::function<MeshVariant(VkCullModeFlags, const Draw&)>& variantOf) {
  // Every draw's front faces first, then the back faces of open meshes against the filled depth:
  // the back faces hidden behind front ones then fail the depth test before they are shaded
  // (12 % of the bunny's draw at one sample, bench/draw_notes.md), where one two-sided pass
  // shades whichever comes first. The picture is the same, and so is the surface each pixel of
  // the surface pass sees.
  std::optional<std::uint32_t> boundObject;
  VkPipeline bound = VK_NULL_HANDLE;
  for (const VkCullModeFlags cull : {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT}) {
    for (const DrawPiece& piece : pieces) {
      const Draw& draw = geometry_->draws()[piece.draw];
      if (cull == VK_CULL_MODE_FRONT_BIT && draw.cullBackFaces) continue;  // closed: no back face shows
      const VkPipeline p = pipeline(variantOf(cull, draw));
      if (p != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound = p);
      recordDraw(cmd, piece, boundObject, objectIds);
    }
  }
}

void DrawRecorder::recordDraw(VkCommandBuffer cmd, const DrawPiece& piece, std::optional<std::uint32_t>& boundObject,
                              bool objectIds) {
  const Draw& draw = geometry_->draws()[piece.draw];
  if (draw.object != boundObject) {  // its own posed vertices, its mesh's coordinates
    const ObjectRange& object = geometry_->objects()[draw.object];
    const MeshRange& mesh = geometry_->meshes()[object.mesh];
    const VkBuffer vertexBuffers[3] = {geometry_->posed().get(), geometry_->uvs().get(), geometry_->colors().get()};
    const VkDeviceSize offsets[3] = {object.firstVertex * VkDeviceSize{sizeof(math::PackedVertex)},
                                     mesh.firstVertex * VkDeviceSize{sizeof(glm::vec2)},
                                     mesh.firstColor * VkDeviceSize{sizeof(glm::vec4)}};
    vkCmdBindVertexBuffers(cmd, 0, draw.colored ? 3 : 2, vertexBuffers, offsets);
    boundObject = draw.object;
  }
  // Every pipeline shares one layout: bound descriptor sets and push constants stay valid.
  // The surface shaders read no texture: the white one's set serves them.
  const VkPipelineLayout layout = pipelines_.layout().get();
  const VkDescriptorSet set = materials_.forTexture(objectIds ? -1 : draw.texture);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  if (objectIds) {
    const SurfacePush push{glm::uvec4(geometry_->objects()[draw.object].id, 0u, 0u, 0u)};
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
  } else {
    const MaterialPush push{draw.linearColor};
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
  }
  vkCmdDrawIndexed(cmd, piece.indexCount, 1, piece.firstIndex, 0, 0);
}

void DrawRecorder::beginPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer,
                             std::span<const VkClearValue> clears) const {
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass;
  begin.framebuffer = framebuffer;
  begin.renderArea = {{0, 0}, target_->extent()};
  begin.clearValueCount = static_cast<std::uint32_t>(clears.size());
  begin.pClearValues = clears.data();
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  const VkExtent2D extent = target_->extent();
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindIndexBuffer(cmd, geometry_->indices().get(), 0, VK_INDEX_TYPE_UINT32);
}

}  // namespace orbit::gpu
