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
// Cameras: loadGltfCameras() gives each perspective camera's pose (glTF cameras look down -Z
// with +Y up, as Orbit's) and vertical field of view.
//
// Supported: indexed and non-indexed primitives; POSITION, NORMAL (computed, area-weighted, when
// absent), TEXCOORD_0 (float or normalized integers); baseColorFactor, and baseColorTexture
// from a file beside the glTF or an image embedded in it (decoded into LoadedMesh::textures).
// Animations: translation, rotation and scale channels with STEP, LINEAR and CUBICSPLINE samplers
// (morph-target weights are skipped with a warning). COLOR_0 (VEC3 or VEC4; float or normalized
// 8- and 16-bit integers) as vertex colours; a texture's sampler (filters, wrapping).
//
// Errors are InputErrors "<file>: <JSON path>: ..." (gltf_accessors.hpp reads every accessor
// with its own checks): an index out of range, a cycle or a node with two parents, a zero or
// non-finite quaternion, a primitive mode other than TRIANGLES (named), no scene, no triangles.
// A rotation that is not of unit length is normalized with a warning.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "scene/gltf_asset.hpp"
#include "scene/mesh.hpp"
#include "scene/obj_loader.hpp"  // LoadedMesh

namespace orbit::scene {

/// A perspective camera a node of the scene places.
struct GltfCamera {
  std::string name;   ///< the camera's name (may be empty)
  int index = 0;      ///< in the file's cameras
  double yfov = 0;    ///< vertical field of view, radians
  camera::Pose pose;  ///< from its node's world matrix (its scale left out)
};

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

/// The perspective cameras the scene's nodes place, in node order, posed by `worlds`
/// (nodeWorlds()). A camera that is not perspective or a node matrix that mirrors or shears is an
/// InputError.
std::vector<GltfCamera> gltfCameras(const GltfAsset& asset, const std::vector<math::Mat4>& worlds);

/// The pose of the camera node `node` (into asset.nodes) whose world matrix is `world`. Throws
/// InputError for a matrix that mirrors, shears or is singular.
camera::Pose gltfCameraPose(const GltfAsset& asset, std::size_t node, const math::Mat4& world);

/// The perspective cameras the nodes of the scene place, in the order the nodes are met. A
/// camera that is not perspective, or a node matrix that mirrors, is an InputError.
std::vector<GltfCamera> loadGltfCameras(const std::string& path, std::optional<int> scene = std::nullopt);
std::vector<GltfCamera> parseGltfCameras(std::span<const unsigned char> bytes, const std::string& name,
                                         const std::string& folder, std::optional<int> scene = std::nullopt);

/// bakeGltf(parseGltfAsset(...)).
LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene = std::nullopt);

}  // namespace orbit::scene
