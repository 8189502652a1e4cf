#pragma once
// A scene's meshes as GPU buffers, ready for the compute pass to pose and the raster pass to
// draw: every object's vertices in one stream (math::PackedVertex, object index in position.w
// as the batched rotate pass reads it), its texture coordinates, one index buffer (indices
// already offset to the shared stream), and a draw per object and material (triangles
// regrouped so that each is one contiguous range), with the textures those draws sample.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/texture.hpp"
#include "math/vertex_transform.hpp"
#include "scene/mesh.hpp"
#include "scene/texture.hpp"

namespace orbit::gpu {

struct GeometryObject {
  const scene::Mesh* mesh = nullptr;
  /// Replaces every material's diffuse colour (sRGB) when set; textures still apply.
  std::optional<glm::vec3> color;
  /// One entry per mesh material: its diffuse texture, or nullptr. Empty: no textures.
  std::vector<const scene::Texture*> textures;
};

struct Draw {
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  glm::vec4 linearColor{1.0f};
  int texture = -1;  ///< index into SceneGeometry::textures(), -1 for none
  bool cullBackFaces = false;  ///< the mesh is closed (scene::Mesh::closed)
};

struct ObjectRange {
  std::uint32_t firstVertex = 0;
  std::uint32_t vertexCount = 0;
};

class SceneGeometry {
 public:
  /// Throws InputError when the scene has no triangles or more than 2^32 - 1 vertices.
  SceneGeometry(const Context& context, std::span<const GeometryObject> objects);

  std::span<const math::PackedVertex> vertices() const { return vertices_; }
  std::span<const ObjectRange> objects() const { return objects_; }
  std::span<const Draw> draws() const { return draws_; }
  std::span<const std::unique_ptr<Texture>> textures() const { return textures_; }

  const Buffer& source() const { return source_; }  ///< the unposed vertices
  const Buffer& posed() const { return posed_; }    ///< written by posing, read by drawing
  const Buffer& uvs() const { return uvs_; }
  const Buffer& indices() const { return indices_; }

 private:
  struct Gathered;
  static Gathered gather(std::span<const GeometryObject> objects);
  SceneGeometry(const Context& context, Gathered&& gathered);

  std::vector<math::PackedVertex> vertices_;
  std::vector<ObjectRange> objects_;
  std::vector<Draw> draws_;
  std::vector<std::unique_ptr<Texture>> textures_;
  Buffer source_;
  Buffer posed_;
  Buffer uvs_;
  Buffer indices_;
};

}  // namespace orbit::gpu
