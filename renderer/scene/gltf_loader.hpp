#pragma once
// glTF 2.0 files (Debian's libtinygltf-dev: .gltf with external or data-URI buffers, and .glb)
// read into a GltfAsset (scene/gltf_asset.hpp): the nodes of the default scene (or `scene`) with
// their local transforms T·R·S (or `matrix`), each mesh once in its nodes' space (a mirroring
// node gets a copy with its triangles turned round, so that they still face out once placed),
// the cameras and the animations (every channel's keys checked here). The animator
// (scene/gltf_animation.hpp) poses it at a time; bakeGltf() gives the whole scene as one mesh in
// world space (each node's mesh by its world matrix, normals by the inverse transpose).
//
// Conventions at this boundary: glTF stores a rotation as [x, y, z, w]; it is turned here, once,
// into the project's (w, x, y, z). glTF's colours are linear; the mesh's materials hold sRGB (as
// OBJ's Kd), so baseColorFactor is encoded here. glTF's texture coordinates have v = 0 at the
// top of the image, OBJ's at the bottom: v is flipped here, so that the renderer's OBJ rule holds.
//
// Cameras are kept as the file gives them (GltfAsset::cameras, placed by their nodes);
// perspectiveCamera() checks one, and camera/node_pose.hpp turns its node's world matrix into a
// camera pose.
//
// Supported: indexed and non-indexed primitives; POSITION, NORMAL (computed, area-weighted, when
// absent), the TEXCOORD_n that the base colour texture's texCoord names (TEXCOORD_0 by default;
// float or normalized integers); baseColorFactor, and baseColorTexture from a file beside the
// glTF or an image embedded in it (decoded into LoadedMesh::textures).
// Animations: translation, rotation and scale channels with STEP, LINEAR and CUBICSPLINE samplers
// (morph-target weights are skipped with a warning). COLOR_0 (VEC3 or VEC4; float or normalized
// 8- and 16-bit integers) as vertex colours; a texture's sampler (filters, wrapping); a
// material's doubleSided. What a file uses beyond that is one warning naming it
// (scene/gltf_reading.hpp, warnUnapplied); rotations within kUnitTolerance of unit length are
// normalized silently.
//
// The reading is split by concern (scene/gltf_reading.hpp lists the steps). Errors are
// InputErrors "<file>: <JSON path>: ..." (gltf_accessors.hpp reads every accessor with its own
// checks): an index out of range, a cycle or a node with two parents, a zero or
// non-finite quaternion, a primitive mode other than TRIANGLES (named), no scene, no triangles.
// A rotation that is not of unit length is normalized with a warning.

#include <optional>
#include <span>
#include <string>

#include "scene/gltf_asset.hpp"
#include "scene/loaded_mesh.hpp"

namespace orbit::scene {

/// True for a path ending in .gltf or .glb (any case).
bool isGltfPath(const std::string& path);

/// Reads the glTF file at `path`: its scene `scene` (default: the file's default scene, else its
/// first). Throws InputError as above.
GltfAsset loadGltfAsset(const std::string& path, std::optional<int> scene = std::nullopt);
/// The same for a file held in memory (.glb when it starts with the binary magic "glTF", JSON
/// otherwise); external buffers and images are looked for in `folder`. `name` names it in
/// messages.
GltfAsset parseGltfAsset(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                         std::optional<int> scene = std::nullopt);

/// The scene as one mesh in world space, posed at `time` of `animation` (null: at rest).
/// Throws InputError when nothing is left to draw.
LoadedMesh bakeGltf(const GltfAsset& asset, const GltfAnimation* animation = nullptr, double time = 0.0);

/// bakeGltf(loadGltfAsset(path, scene)): the scene at rest.
LoadedMesh loadGltf(const std::string& path, std::optional<int> scene = std::nullopt);

/// The camera that `node` (a node of asset.nodes with a camera) places, checked: one that is not
/// perspective, or whose yfov is not in (0, pi), is an InputError naming cameras[N].
const GltfCameraModel& perspectiveCamera(const GltfAsset& asset, const GltfNode& node);

/// bakeGltf(parseGltfAsset(...)).
LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene = std::nullopt);

}  // namespace orbit::scene
