#pragma once
// The graphics pipeline of shaders/mesh.vert and mesh.frag and its layout. Vertex input:
// binding 0 the posed vertices (math::PackedVertex, world space), binding 1 the texture
// coordinates (vec2), binding 2 the vertex colours (vec4, colored variants only); triangles,
// counter-clockwise front faces, depth test and write (less), no blending; back faces culled
// for closed meshes only (open ones show their insides). Viewport and scissor are dynamic.

#include <compare>
#include <cstdint>

#include <vulkan/vulkan.h>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "gpu/context.hpp"
#include "gpu/shown.hpp"
#include "gpu/unique_handle.hpp"
#include "scene/scene.hpp"

namespace orbit::gpu {

inline constexpr std::uint32_t kMaxLights = scene::kMaxLights;  // what scene files may ask for

/// std140 block `Frame` of shaders/mesh_interface.glsl.
struct FrameUniforms {
  glm::mat4 viewProjection;
  glm::vec4 eye;
  glm::vec4 ambient;
  glm::vec4 toLight[kMaxLights];  ///< unit, toward the light (the shader does not normalize)
  glm::vec4 lightColor[kMaxLights];
  glm::uvec4 counts;
  glm::vec4 viewAxis;    ///< unit, where the camera looks (the surface pass's axis depth)
  glm::vec4 depthRange;  ///< x near, y far (the viewer's depth view)
};
static_assert(sizeof(FrameUniforms) == 64 + 16 + 16 + 64 + 64 + 16 + 16 + 16);

/// Push constants `Material` of shaders/mesh_interface.glsl.
struct MaterialPush {
  glm::vec4 color;
};
static_assert(sizeof(MaterialPush) == 16);

/// Push constants `Surface` of shaders/surface.frag, in the same range: x = 1 + the object's index.
struct SurfacePush {
  glm::uvec4 object;
};
static_assert(sizeof(SurfacePush) == sizeof(MaterialPush));

/// What a mesh pipeline is specialized for (shaders/mesh.frag and mesh.vert).
struct MeshVariant {
  VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
  std::uint32_t lights = 1;  ///< 0 to kMaxLights: the light loop's fixed count
  bool textured = false;     ///< multiply by the texture of binding 1, and pass coordinates on
  /// The surface pass (shaders/surface.frag, gpu/surface_target.hpp) instead of the picture: two
  /// colour attachments, one sample; lights and texture unused.
  bool surface = false;
  bool rayDistance = false;  ///< surface pass: depth along the ray, not the optical axis
  /// Not Lit: the picture's pass shows the surface instead of lighting it
  /// (shaders/surface_view.frag): depth, normals or object ids.
  Shown shown = Shown::Lit;
  bool colored = false;  ///< multiply by the vertex colours of binding 2 (the picture's pass only)
  auto operator<=>(const MeshVariant&) const = default;
};

/// What the mesh shaders bind: set 0 (binding 0 the Frame uniform buffer, binding 1 the
/// material's texture) and the Material push constants. One layout serves every mesh pipeline,
/// so descriptor sets and push constants stay valid when a draw switches pipelines.
class MeshLayout {
 public:
  explicit MeshLayout(const Context& context);

  VkPipelineLayout get() const { return layout_.get(); }
  VkDescriptorSetLayout set() const { return set_.get(); }

 private:
  UniqueDescriptorSetLayout set_;
  UniquePipelineLayout layout_;  // destroyed before the set layout it names
};

class MeshPipeline {
 public:
  MeshPipeline(const Context& context, const MeshLayout& layout, VkRenderPass renderPass, VkSampleCountFlagBits samples,
               const MeshVariant& variant);

  VkPipeline get() const { return pipeline_.get(); }

 private:
  UniquePipeline pipeline_;
};

}  // namespace orbit::gpu
