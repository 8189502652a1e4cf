#pragma once
// Where a frame's draws are recorded: for each part of the submission plan, the picture's pass
// into the offscreen target and, with the surface pass on, the same draws at one sample into a
// SurfaceTarget (depth, normals, object ids). Owns what the draws bind: the frame's uniforms,
// the material bindings and the pipeline cache.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/frame_params.hpp"
#include "gpu/material_bindings.hpp"
#include "gpu/mesh_pipeline.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/pipeline_cache.hpp"
#include "gpu/render_pass.hpp"
#include "gpu/scene_geometry.hpp"
#include "gpu/submission_plan.hpp"
#include "gpu/surface_target.hpp"

namespace orbit::gpu {

class DrawRecorder {
 public:
  /// Draws `geometry` into `target`; both must outlive it.
  DrawRecorder(const Context& context, const SceneGeometry& geometry, const OffscreenTarget& target);
  DrawRecorder(const DrawRecorder&) = delete;
  DrawRecorder& operator=(const DrawRecorder&) = delete;

  /// Writes the frame's uniforms (camera, lights, ambient, depth range), which every set binds;
  /// before any part of the frame is recorded. Throws InternalError for more than kMaxLights.
  void writeFrameUniforms(const FrameParams& frame);
  /// Records one part of the frame: the picture's render pass of `part` and, with the surface
  /// pass on, the surface pass's.
  void recordPart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces, const FrameParams& frame);

  /// See OffscreenRenderer::setSurfacePass.
  void setSurfacePass(bool on, bool rayDistance);
  /// The surface pass's target, or nullptr when it is off.
  const SurfaceTarget* surfaceTarget() const { return surface_.get(); }
  /// Makes the pipelines of frames lit by `lights` lights (and of the surface pass, when on).
  void preparePipelines(std::uint32_t lights);

 private:
  void recordPicture(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces,
                     const FrameParams& frame);
  void recordSurface(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces);
  /// Records the pieces' draws in the passes' shared order, each with the pipeline of
  /// `variantOf(cull, draw)`; `objectIds`: push each draw's object id, not its material.
  void recordDraws(VkCommandBuffer cmd, const std::vector<DrawPiece>& pieces, bool objectIds,
                   const std::function<MeshVariant(VkCullModeFlags, const Draw&)>& variantOf);
  void recordDraw(VkCommandBuffer cmd, const DrawPiece& piece, std::optional<std::uint32_t>& boundObject,
                  bool objectIds);
  void beginPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer,
                 std::span<const VkClearValue> clears) const;
  VkPipeline pipeline(const MeshVariant& variant);
  MeshVariant surfaceVariant(VkCullModeFlags cull) const;

  const Context* context_;
  const SceneGeometry* geometry_;
  const OffscreenTarget* target_;
  PipelineCache pipelines_;
  Buffer frameUniforms_;
  MaterialBindings materials_;              // point at frameUniforms_
  std::unique_ptr<SurfaceTarget> surface_;  // when the surface pass is on
  bool rayDistance_ = false;
};

}  // namespace orbit::gpu
