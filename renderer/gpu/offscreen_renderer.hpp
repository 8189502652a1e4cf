#pragma once
// Renders frames of a SceneGeometry offscreen: poses every object's vertices for the frame (on
// the GPU with the batched compute pass, or on the CPU with the float reference path, to prove
// they agree), draws them with the mesh pipeline into the offscreen target, and reads the
// picture back. Three submissions per frame (pose, draw, read back), each waited for, so that
// the time of each is known.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/edge_filter_pass.hpp"
#include "gpu/mesh_pipeline.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/rotate_pass.hpp"
#include "gpu/scene_geometry.hpp"
#include "gpu/surface_target.hpp"
#include "gpu/texture.hpp"
#include "image/image.hpp"
#include "image/surface_maps.hpp"
#include "math/types.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

enum class Posing {
  Gpu,  ///< shaders/rotate.comp, batched: one transform per object
  Cpu,  ///< math::poseVertices, then uploaded
};

/// A directional light in linear colour (intensity folded in); light travels along direction.
struct FrameLight {
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  glm::vec3 color{1.0f};
};

/// What the picture shows: the lit scene, or (the viewer's look at the surface outputs) the
/// depth, normals or object ids that the surface pass writes, in colour (shaders/surface_view.frag).
enum class Shown : std::uint32_t { Lit = 0, Depth = 1, Normal = 2, Mask = 3 };

struct FrameParams {
  math::Mat4 viewProjection{1.0};  ///< world -> Vulkan clip space
  math::Vec3 eye{0.0};
  math::Vec3 viewAxis{0.0, 0.0, -1.0};  ///< unit, where the camera looks (the surface pass's depth)
  glm::vec2 depthRange{0.1f, 100.0f};   ///< near and far planes (Shown::Depth's grey scale)
  Shown shown = Shown::Lit;
  std::vector<FrameLight> lights;  ///< at most kMaxLights
  glm::vec3 ambient{0.03f};        ///< linear
  /// Linear rgb and alpha. With alpha < 1 give it premultiplied (rgb·alpha): the picture is
  /// converted to straight alpha after readback (image/alpha.hpp).
  glm::vec4 clear{0.0f, 0.0f, 0.0f, 1.0f};
  std::vector<math::AffineTransform> transforms;  ///< one per object of the geometry
};

struct FrameTimings {
  double poseMs = 0.0;
  double drawMs = 0.0;
  double readbackMs = 0.0;
};

/// Triangles drawn per submission. Lavapipe (Mesa 22.3) keeps about 160 bytes per triangle of
/// a multisampled submission until it completes (1.1 GB for 100 bunnies' 6.9 million): a frame
/// with more is drawn in parts (bench/memory_notes.md).
inline constexpr std::uint64_t kTrianglesPerSubmission = std::uint64_t{1} << 20;

/// Part of a frame's drawing: a range of the indices of one of the geometry's draws.
struct DrawPiece {
  std::uint32_t draw, firstIndex, indexCount;
};

class OffscreenRenderer {
 public:
  /// Throws InputError for a bad size or sample count (see OffscreenTarget). A frame of more
  /// than `trianglesPerSubmission` triangles is drawn in several submissions, each as many whole
  /// draws (or pieces of one) as fit; the picture is the same bit for bit.
  OffscreenRenderer(const Context& context, const SceneGeometry& geometry, std::uint32_t width, std::uint32_t height,
                    std::uint32_t samples, Posing posing = Posing::Gpu,
                    std::uint64_t trianglesPerSubmission = kTrianglesPerSubmission);
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Throws InputError when a transform is bad (see math::checked), InternalError when the
  /// transforms do not match the objects or there are more than kMaxLights lights.
  image::Image render(const FrameParams& frame, FrameTimings* timings = nullptr);

  /// Poses and draws the frame without reading it back: the picture stays in colorImage() (in
  /// TRANSFER_SRC_OPTIMAL layout), for the viewer to present.
  void draw(const FrameParams& frame, FrameTimings* timings = nullptr);
  /// The resolved colour image the last draw() or render() left, and its size.
  VkImage colorImage() const { return target_.colorImage(); }
  VkExtent2D extent() const { return target_.extent(); }
  /// With `on`, render() runs the post-process edge filter (edge_filter_pass.hpp) on the picture
  /// it reads back (meant for one sample: `--aa edge`); draw() and the viewer are not affected.
  void setEdgeFilter(bool on);
  /// With `on`, every frame is drawn a second time, at one sample, into a SurfaceTarget: depth
  /// (along the optical axis, or with `rayDistance` along each pixel's ray), normals and object
  /// ids, read back by render() beside the picture and returned by surface().
  void setSurfacePass(bool on, bool rayDistance = false);
  /// The maps of the last render(); empty when the surface pass is off.
  image::SurfaceMaps surface() const;
  /// Makes now the pipelines frames with `lights` lights will use (otherwise the first frame
  /// makes them, paying their shader compile inside its draw).
  void preparePipelines(std::uint32_t lights);
  /// How many submissions draw one frame (trianglesPerSubmission).
  std::size_t submissionsPerFrame() const { return parts_.size(); }

 private:
  void pose(const std::vector<math::AffineTransform>& transforms);
  void writeFrameUniforms(const FrameParams& frame);
  void recordPart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces, const FrameParams& frame);
  void recordSurfacePart(VkCommandBuffer cmd, PassPart part, const std::vector<DrawPiece>& pieces);
  /// Records the pieces' draws in the passes' shared order, each with the pipeline of
  /// `variantOf(cull, draw)`; `objectIds`: push each draw's object id, not its material.
  void recordDraws(VkCommandBuffer cmd, const std::vector<DrawPiece>& pieces, bool objectIds,
                   const std::function<MeshVariant(VkCullModeFlags, const Draw&)>& variantOf);
  void beginPass(VkCommandBuffer cmd, VkRenderPass pass, VkFramebuffer framebuffer,
                 std::span<const VkClearValue> clears) const;
  void recordDraw(VkCommandBuffer cmd, const DrawPiece& piece, std::optional<std::uint32_t>& boundObject,
                  bool objectIds);
  VkPipeline pipeline(const MeshVariant& variant);
  MeshVariant surfaceVariant(VkCullModeFlags cull) const;

  const Context* context_;
  const SceneGeometry* geometry_;
  Posing posing_;
  OffscreenTarget target_;
  MeshLayout layout_;
  // By variant, made at first use (each costs a shader compile): back faces culled for every
  // mesh's front faces, first; front faces culled for open meshes' back faces, after them.
  std::map<MeshVariant, MeshPipeline> pipelines_;
  std::unique_ptr<RotatePass> rotate_;  // Posing::Gpu only
  Buffer frameUniforms_;
  std::vector<math::PackedVertex> cpuPosed_;  // Posing::Cpu only
  Texture white_;                             // bound where a draw has no texture
  std::map<scene::TextureSampling, UniqueSampler> samplers_;  // one per distinct sampling
  UniqueDescriptorPool pool_;                   // frees sets_ with it
  std::vector<VkDescriptorSet> sets_;           // [0]: white; [1 + i]: the geometry's texture binding i
  std::unique_ptr<EdgeFilterPass> edgeFilter_;  // render() only, when set
  std::unique_ptr<SurfaceTarget> surface_;      // when the surface pass is on
  bool rayDistance_ = false;
  CommandRunner runner_;
  std::vector<std::vector<DrawPiece>> parts_;  // one submission each
};

}  // namespace orbit::gpu
