#pragma once
// A scene's meshes as GPU buffers, ready for the compute pass to pose and the raster pass to
// draw. Each distinct mesh is stored and uploaded once, however many objects use it (a scene of
// 2,000 teapots holds one teapot): its vertices (math::PackedVertex) in source(), its texture
// coordinates in uvs(), its triangles in indices() (regrouped by material so that each material
// is one contiguous range, numbered from the mesh's own first vertex). What every object needs
// for itself is its posed copy of the vertices in posed(): the objects of one mesh are
// consecutive there and in the posing order, so that one instanced dispatch poses them all
// (gpu/rotate_pass.hpp). A draw per object and material names the object (whose posed vertices
// and whose mesh's coordinates it binds) and the mesh's index range.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gpu/buffer.hpp"
#include "gpu/context.hpp"
#include "gpu/device_texture.hpp"
#include "gpu/rotate_pass.hpp"
#include "math/vertex_transform.hpp"
#include "scene/mesh.hpp"
#include "scene/texture.hpp"

namespace orbit::gpu {

struct GeometryObject {
  const scene::Mesh* mesh = nullptr;  ///< objects with the same pointer share one stored mesh
  /// Replaces every material's diffuse colour (sRGB) when set; textures still apply.
  std::optional<glm::vec3> color;
  /// One entry per mesh material: its diffuse texture, or nullptr. Empty: no textures.
  std::vector<const scene::Texture*> textures;
  /// The id the surface pass writes for it (mask.png): several objects (the nodes of one glTF
  /// entry) may share one. 0: its index in the objects plus 1.
  std::uint32_t id = 0;
};

struct Draw {
  std::uint32_t object = 0;      ///< whose posed vertices (index into objects())
  std::uint32_t firstIndex = 0;  ///< into indices(), numbered from the mesh's first vertex
  std::uint32_t indexCount = 0;
  glm::vec4 linearColor{1.0f};
  int texture = -1;            ///< index into SceneGeometry::textureBindings(), -1 for none
  bool cullBackFaces = false;  ///< the material is one-sided, or says nothing and the mesh is closed
  bool colored = false;        ///< the mesh has vertex colours (in colors())
};

/// A texture as a draw samples it: which of the geometry's textures, with which sampling.
struct TextureBinding {
  std::uint32_t texture = 0;  ///< index into SceneGeometry::textures()
  scene::TextureSampling sampling;
};

/// A distinct mesh, stored once: its vertices in source() and uvs().
struct MeshRange {
  std::uint32_t firstVertex = 0;
  std::uint32_t vertexCount = 0;
  std::uint32_t firstColor = 0;  ///< into colors(), when the mesh has vertex colours
};

/// An object of the scene, in scene order.
struct ObjectRange {
  std::uint32_t firstVertex = 0;  ///< in posed()
  std::uint32_t vertexCount = 0;
  std::uint32_t mesh = 0;  ///< index into meshes()
  std::uint32_t slot = 0;  ///< its transform's place in the posing order (posingBlocks())
  std::uint32_t id = 0;    ///< GeometryObject::id, resolved (never 0)
};

/// Bytes of GPU memory the geometry of a scene takes, by what they hold (estimateGeometry).
struct GeometryBytes {
  std::uint64_t meshVertices = 0;   ///< source(), uvs() and colors(): each distinct mesh once
  std::uint64_t indices = 0;        ///< indices(): each distinct mesh once
  std::uint64_t posedVertices = 0;  ///< posed(): every object's own
  std::uint64_t textures = 0;
  std::uint64_t total() const { return meshVertices + indices + posedVertices + textures; }
};

/// What SceneGeometry(objects) will allocate, from the meshes alone: cheap, so that a scene
/// too large for the device is refused before anything is gathered or allocated.
GeometryBytes estimateGeometry(std::span<const GeometryObject> objects);

class SceneGeometry {
 public:
  /// Throws InputError when the scene has no triangles or more than 2^32 - 1 posed vertices.
  SceneGeometry(const Context& context, std::span<const GeometryObject> objects);

  std::span<const math::PackedVertex> vertices() const { return vertices_; }  ///< each mesh once, unposed
  std::span<const MeshRange> meshes() const { return meshes_; }
  std::span<const ObjectRange> objects() const { return objects_; }
  std::span<const Draw> draws() const { return draws_; }
  std::span<const std::unique_ptr<DeviceTexture>> textures() const { return textures_; }  ///< each image once
  std::span<const TextureBinding> textureBindings() const { return bindings_; }
  /// The instanced posing of every object (rotate_pass.hpp): one block per distinct mesh, object
  /// transforms in slot order.
  std::span<const InstanceBlock> posingBlocks() const { return blocks_; }
  std::uint64_t posedVertexCount() const { return posedCount_; }

  /// The transforms posed() was last written with, or nothing (being written, or never). Kept
  /// here, not by each renderer, because the posed buffer is one for every renderer that draws
  /// this geometry (the viewer has two): a renderer skips posing only when the buffer holds its
  /// frame's transforms, whoever wrote them.
  const std::optional<std::vector<math::AffineTransform>>& posedWith() const { return posedWith_; }
  void setPosedWith(std::optional<std::vector<math::AffineTransform>> transforms) const {
    posedWith_ = std::move(transforms);
  }

  const Buffer& source() const { return source_; }  ///< the unposed vertices, each mesh once
  const Buffer& posed() const { return posed_; }    ///< written by posing, read by drawing
  const Buffer& uvs() const { return uvs_; }
  /// The vertex colours (vec4, linear) of the meshes that have them, each mesh's from its
  /// MeshRange::firstColor; one white colour when none has.
  const Buffer& colors() const { return colors_; }
  const Buffer& indices() const { return indices_; }

  /// The host-side arrays before upload; defined (and only usable) in scene_geometry.cpp.
  struct Gathered;

 private:
  static Gathered gather(std::span<const GeometryObject> objects);
  SceneGeometry(const Context& context, Gathered&& gathered);

  std::vector<math::PackedVertex> vertices_;
  std::vector<MeshRange> meshes_;
  std::vector<ObjectRange> objects_;
  std::vector<Draw> draws_;
  std::vector<InstanceBlock> blocks_;
  std::uint64_t posedCount_ = 0;
  mutable std::optional<std::vector<math::AffineTransform>> posedWith_;  // see posedWith()
  std::vector<std::unique_ptr<DeviceTexture>> textures_;
  std::vector<TextureBinding> bindings_;
  Buffer source_;
  Buffer posed_;
  Buffer uvs_;
  Buffer colors_;
  Buffer indices_;
};

}  // namespace orbit::gpu
