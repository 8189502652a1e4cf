#include "gpu/offscreen_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/stopwatch.hpp"
#include "gpu/vulkan_error.hpp"
#include "image/alpha.hpp"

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

/// The draws in order, cut into submissions of at most `triangles` triangles (at least one
/// triangle each): a draw larger than that is cut at triangle boundaries.
std::vector<std::vector<DrawPiece>> splitIntoParts(std::span<const Draw> draws, std::uint64_t triangles) {
  const std::uint64_t budget = 3 * std::max<std::uint64_t>(triangles, 1);  // indices
  std::vector<std::vector<DrawPiece>> parts(1);
  std::uint64_t used = 0;
  for (std::uint32_t d = 0; d < draws.size(); ++d) {
    for (std::uint32_t done = 0; done < draws[d].indexCount;) {
      if (used == budget) {
        parts.emplace_back();
        used = 0;
      }
      const auto n = static_cast<std::uint32_t>(std::min<std::uint64_t>(budget - used, draws[d].indexCount - done));
      parts.back().push_back({d, draws[d].firstIndex + done, n});
      used += n;
      done += n;
    }
  }
  return parts;
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const Context& context, const SceneGeometry& geometry, std::uint32_t width,
                                     std::uint32_t height, std::uint32_t samples, Posing posing,
                                     std::uint64_t trianglesPerSubmission)
    : context_(&context),
      geometry_(&geometry),
      posing_(posing),
      target_(context, width, height, samples),
      layout_(context),
      rotate_(posing == Posing::Gpu ? std::make_unique<RotatePass>(context) : nullptr),
      frameUniforms_(context, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Staging),
      white_(context, 1, 1, kWhite),
      pool_(makePool(context, 1 + static_cast<std::uint32_t>(geometry.textureBindings().size()))),
      runner_(context),
      parts_(splitIntoParts(geometry.draws(), trianglesPerSubmission)) {
  if (posing == Posing::Cpu) cpuPosed_.resize(geometry.posedVertexCount());
  // One sampler per distinct sampling; [0], the white texture's, the default one.
  const auto samplerFor = [&](const scene::TextureSampling& s) {
    auto it = samplers_.find(s);
    if (it == samplers_.end()) it = samplers_.emplace(s, makeTextureSampler(context, s)).first;
    return it->second.get();
  };
  std::vector<VkImageView> views{white_.view()};
  std::vector<VkSampler> samplers{samplerFor({})};
  for (const TextureBinding& b : geometry.textureBindings()) {
    views.push_back(geometry.textures()[b.texture]->view());
    samplers.push_back(samplerFor(b.sampling));
  }
  std::vector<VkDescriptorSetLayout> layouts(views.size(), layout_.set());
  VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  alloc.descriptorPool = pool_.get();
  alloc.descriptorSetCount = static_cast<std::uint32_t>(layouts.size());
  alloc.pSetLayouts = layouts.data();
  sets_.resize(layouts.size());
  check(vkAllocateDescriptorSets(context.device(), &alloc, sets_.data()), "vkAllocateDescriptorSets");
  for (std::size_t i = 0; i < sets_.size(); ++i) {
    const VkDescriptorBufferInfo uniforms{frameUniforms_.get(), 0, sizeof(FrameUniforms)};
    const VkDescriptorImageInfo texture{samplers[i], views[i], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet writes[2]{};
    writes[0].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
    writes[0].dstSet = sets_[i];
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
}

void OffscreenRenderer::pose(const std::vector<math::AffineTransform>& transforms) {
  const auto objects = geometry_->objects();
  if (transforms.size() != objects.size())
    throw InternalError("a frame needs " + std::to_string(objects.size()) + " object transforms, got " +
                        std::to_string(transforms.size()));
  const auto& posedWith = geometry_->posedWith();
  if (posedWith && *posedWith == transforms) return;
  geometry_->setPosedWith(std::nullopt);  // until the new posing has completed
  if (posing_ == Posing::Gpu) {
    // Transforms in the posing order: each distinct mesh's objects consecutive (scene_geometry.hpp).
    std::vector<GpuTransform> rows(transforms.size());
    for (std::size_t i = 0; i < objects.size(); ++i) rows[objects[i].slot] = toGpu(transforms[i]);
    runner_.run([&](VkCommandBuffer cmd) {
      rotate_->recordInstanced(cmd, geometry_->source(), geometry_->posed(), geometry_->posingBlocks(), rows);
    });
    geometry_->setPosedWith(transforms);
    return;
  }
  const auto in = geometry_->vertices();
  const auto meshes = geometry_->meshes();
  for (std::size_t i = 0; i < objects.size(); ++i)
    math::poseVertices(in.subspan(meshes[objects[i].mesh].firstVertex, objects[i].vertexCount),
                       std::span(cpuPosed_).subspan(objects[i].firstVertex, objects[i].vertexCount), transforms[i]);
  upload(*context_, geometry_->posed(), cpuPosed_.data(), cpuPosed_.size() * sizeof(math::PackedVertex));
  geometry_->setPosedWith(transforms);
}

void OffscreenRenderer::writeFrameUniforms(const FrameParams& frame) {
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

image::Image OffscreenRenderer::render(const FrameParams& frame, FrameTimings* timings) {
  draw(frame, timings);
  const auto start = std::chrono::steady_clock::now();
  runner_.run([&](VkCommandBuffer cmd) {
    target_.recordReadback(cmd);
    if (edgeFilter_) edgeFilter_->record(cmd);
    if (surface_) surface_->recordReadback(cmd);
  });
  image::Image picture = target_.readback();
  if (frame.clear.a < 1.0f) image::unpremultiplyAlpha(picture);
  if (timings) timings->readbackMs = base::millisecondsSince(start);
  return picture;
}

void OffscreenRenderer::draw(const FrameParams& frame, FrameTimings* timings) {
  auto start = std::chrono::steady_clock::now();
  pose(frame.transforms);
  if (timings) timings->poseMs = base::millisecondsSince(start);

  start = std::chrono::steady_clock::now();
  writeFrameUniforms(frame);
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    // A frame of many parts takes seconds: SIGINT and SIGTERM stop it between parts
    // (base/interrupt.hpp), before anything of it is read back or written.
    if (p > 0) base::throwIfInterrupted("; the frame in progress was not finished");
    const PassPart part = parts_.size() == 1 ? PassPart::Whole : p == 0 ? PassPart::First : PassPart::Next;
    runner_.run([&](VkCommandBuffer cmd) {
      recordPart(cmd, part, parts_[p], frame);
      if (surface_) recordSurfacePart(cmd, part, parts_[p]);
    });
  }
  if (timings) timings->drawMs = base::millisecondsSince(start);
}

void OffscreenRenderer::setEdgeFilter(bool on) {
  edgeFilter_ = on ? std::make_unique<EdgeFilterPass>(*context_, target_.colorImage(), target_.colorView(),
                                                      target_.readbackBuffer(), target_.extent())
                   : nullptr;
}

void OffscreenRenderer::setSurfacePass(bool on, bool rayDistance) {
  surface_ = on ? std::make_unique<SurfaceTarget>(*context_, target_.extent().width, target_.extent().height) : nullptr;
  rayDistance_ = rayDistance;
}

image::SurfaceMaps OffscreenRenderer::surface() const { return surface_ ? surface_->readback() : image::SurfaceMaps{}; }

void OffscreenRenderer::preparePipelines(std::uint32_t lights) {
  for (const Draw& draw : geometry_->draws()) {
    for (const VkCullModeFlags cull : {VK_CULL_MODE_BACK_BIT, VK_CULL_MODE_FRONT_BIT}) {
      if (cull == VK_CULL_MODE_FRONT_BIT && draw.cullBackFaces) continue;
      pipeline({cull, lights, draw.texture >= 0, false, false, 0, draw.colored});
      if (surface_) pipeline(surfaceVariant(cull));
    }
  }
}

MeshVariant OffscreenRenderer::surfaceVariant(VkCullModeFlags cull) const {
  return {cull, 0, false, true, rayDistance_};
}

VkPipeline OffscreenRenderer::pipeline(const MeshVariant& variant) {
  auto it = pipelines_.find(variant);
  if (it == pipelines_.end()) {
    const VkRenderPass pass = variant.surface ? surface_->renderPass(PassPart::Whole) : target_.renderPass();
    const VkSampleCountFlagBits samples = variant.surface ? VK_SAMPLE_COUNT_1_BIT : target_.samples();
    it = pipelines_.try_emplace(variant, *context_, layout_, pass, samples, variant).first;
  }
  return it->second.get();
}

void OffscreenRenderer::recordDraw(VkCommandBuffer cmd, const DrawPiece& piece,
                                   std::optional<std::uint32_t>& boundObject, bool objectIds) {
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
  // Every pipeline shares layout_: bound descriptor sets and push constants stay valid.
  // The surface shaders read no texture: the white one's set serves them.
  const VkDescriptorSet set = sets_[objectIds ? 0 : static_cast<std::size_t>(draw.texture + 1)];
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 0, nullptr);
  if (objectIds) {
    const SurfacePush push{glm::uvec4(geometry_->objects()[draw.object].id, 0u, 0u, 0u)};
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
  } else {
    const MaterialPush push{draw.linearColor};
    vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
  }
  vkCmdDrawIndexed(cmd, piece.indexCount, 1, piece.firstIndex, 0, 0);
}

void OffscreenRenderer::beginPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer,
                                  std::span<const VkClearValue> clears) const {
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass;
  begin.framebuffer = framebuffer;
  begin.renderArea = {{0, 0}, target_.extent()};
  begin.clearValueCount = static_cast<std::uint32_t>(clears.size());
  begin.pClearValues = clears.data();
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  const VkExtent2D extent = target_.extent();
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
  vkCmdBindIndexBuffer(cmd, geometry_->indices().get(), 0, VK_INDEX_TYPE_UINT32);
}

void OffscreenRenderer::recordPart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces,
                                   const FrameParams& frame) {
  VkClearValue clears[2]{};
  clears[0].color = {{frame.clear.r, frame.clear.g, frame.clear.b, frame.clear.a}};
  clears[1].depthStencil = {1.0f, 0};
  const VkRenderPass pass = part == PassPart::Whole   ? target_.renderPass()
                            : part == PassPart::First ? target_.firstPartPass()
                                                      : target_.nextPartPass();
  beginPass(cmd, pass, target_.framebuffer(), clears);
  const auto lights = static_cast<std::uint32_t>(frame.lights.size());
  const auto shown = static_cast<std::uint32_t>(frame.shown);
  if (frame.shown == Shown::Lit)
    recordDraws(cmd, pieces, false, [lights](VkCullModeFlags cull, const Draw& draw) {
      return MeshVariant{cull, lights, draw.texture >= 0, false, false, 0, draw.colored};
    });
  else
    recordDraws(cmd, pieces, true, [shown](VkCullModeFlags cull, const Draw&) {
      return MeshVariant{cull, 0, false, false, false, shown};
    });
  vkCmdEndRenderPass(cmd);
}

void OffscreenRenderer::recordDraws(VkCommandBuffer cmd, const std::vector<DrawPiece>& pieces, bool objectIds,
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

void OffscreenRenderer::recordSurfacePart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces) {
  VkClearValue clears[3]{};  // nothing seen: normal 0, depth +inf, id 0; the depth buffer 1
  clears[0].color.float32[3] = image::kBackgroundDepth;
  clears[2].depthStencil = {1.0f, 0};
  beginPass(cmd, surface_->renderPass(part), surface_->framebuffer(), clears);
  recordDraws(cmd, pieces, true, [this](VkCullModeFlags cull, const Draw&) { return surfaceVariant(cull); });
  vkCmdEndRenderPass(cmd);
}

}  // namespace orbit::gpu
