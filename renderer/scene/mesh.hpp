#pragma once
// Triangle meshes as the renderer consumes them: indexed triangles with a position, a normal
// and a texture coordinate per vertex, and a material per triangle. Units and axes are those of
// the file or generator (right-handed, counter-clockwise front faces, as docs/design.md's world).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace orbit::scene {

/// How a texture is sampled (a glTF sampler; OBJ textures take the defaults). There are no
/// mipmaps: a minifying filter with a mipmap mode samples level 0 with its base filter.
struct TextureSampling {
  enum class Filter : std::uint8_t { Linear, Nearest };
  enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
  Filter magnify = Filter::Linear;
  Filter minify = Filter::Linear;
  Wrap wrapU = Wrap::Repeat;  ///< glTF's wrapS
  Wrap wrapV = Wrap::Repeat;  ///< glTF's wrapT
  auto operator<=>(const TextureSampling&) const = default;
};

struct Material {
  std::string name;
  glm::vec3 diffuse{0.8f, 0.8f, 0.8f};  ///< sRGB, 0..1 (OBJ Kd)
  std::string diffuseTexture;           ///< path of map_Kd, resolved against the .mtl's folder; empty if none
  TextureSampling diffuseSampling;
  /// glTF's material.doubleSided: false culls the material's back faces, true draws both sides
  /// (the back's normal turned to the viewer). Unset for OBJ and built-in meshes, whose back
  /// faces are culled when the mesh is closed (Mesh::closed).
  std::optional<bool> doubleSided;
};

/// A material of `name` and diffuse colour (sRGB) and nothing else: no texture, no side said.
Material colorMaterial(std::string name, glm::vec3 diffuse);
/// The grey of meshes that name no material (an OBJ without a .mtl, the built-in meshes).
Material defaultMaterial();

/// An axis-aligned box; empty (min > max) until a point is added.
struct Bounds {
  glm::vec3 min{1e30f, 1e30f, 1e30f};
  glm::vec3 max{-1e30f, -1e30f, -1e30f};

  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& p);
  void add(const Bounds& b);
  glm::vec3 center() const;
  /// Radius of the sphere around center() that holds the box (half its diagonal).
  float radius() const;
};

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;               ///< unit length, one per position
  std::vector<glm::vec2> uvs;                   ///< one per position (zero where the source has none)
  /// Linear RGBA per position, multiplying the material's colour (glTF's COLOR_0); empty: none.
  std::vector<glm::vec4> colors;
  std::vector<std::uint32_t> indices;           ///< three per triangle
  std::vector<std::uint32_t> triangleMaterial;  ///< index into materials, one per triangle
  std::vector<Material> materials;              ///< at least one
  /// Closed and consistently wound (see isClosed()): from outside, no back face can be seen,
  /// so the renderer may cull them. Open meshes (the bunny has holes) are drawn two-sided.
  /// Materials that say (glTF's doubleSided) decide for themselves; glTF meshes leave it false.
  bool closed = false;

  std::size_t triangleCount() const { return indices.size() / 3; }
  Bounds bounds() const;
};

/// Area-weighted smooth normals: each vertex gets the normalized sum of the (unnormalized,
/// hence area-weighted) face normals of the triangles that use it. Vertices no non-degenerate
/// triangle uses get (0, 0, 1).
std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<std::uint32_t>& indices);

/// Reorders the triangles (never the vertices, nor what any triangle is) for the rasterizer:
/// grouped by material, and within each material in meshoptimizer's vertex-cache order, so that
/// fewer vertices are shaded more than once (what it saves and costs: bench/draw_notes.md).
void optimizeTriangleOrder(Mesh& mesh);

/// True when the triangles, given as three welded vertex ids each (ids below vertexCount; ids
/// equal for vertices at one point), use every edge exactly once in each direction: a closed
/// surface, all triangles wound alike. Degenerate triangles (a repeated id) are ignored.
/// Linear time: each directed edge a->b looks for b->a among b's few outgoing edges.
bool isClosed(std::span<const std::uint32_t> triangles, std::size_t vertexCount);

/// isClosed() of the mesh with its vertices welded where positions are exactly equal (meshes
/// split vertices at seams of normals and texture coordinates).
bool isClosed(const Mesh& mesh);

/// Throws InputError naming `what` when the mesh is not well formed: index out of range, a
/// count that is no multiple of three, attribute arrays of different lengths, a non-finite
/// position, or a material index past the materials.
void validate(const Mesh& mesh, const std::string& what);

}  // namespace orbit::scene
