#pragma once
// glTF 2.0 files (Debian's libtinygltf-dev: .gltf with external or data-URI buffers, and .glb)
// as one mesh in the pose their default scene (or `scene`) gives them: every node of the scene,
// its local transform T·R·S (or its `matrix`) composed down the hierarchy in double precision,
// every TRIANGLES primitive of its mesh transformed by the node's world matrix (normals by its
// inverse transpose; a mirroring matrix turns the triangles round so that they still face out).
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
// Not yet (issue 16's later parts): animations, a texture's own sampler, vertex colours, posing
// each node on the GPU.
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

/// Loads the glTF file at `path`: its scene `scene` (default: the file's default scene, else
/// its first). Throws InputError as above.
LoadedMesh loadGltf(const std::string& path, std::optional<int> scene = std::nullopt);

/// The perspective cameras the nodes of the scene place, in the order the nodes are met. A
/// camera that is not perspective, or a node matrix that mirrors, is an InputError.
std::vector<GltfCamera> loadGltfCameras(const std::string& path, std::optional<int> scene = std::nullopt);
std::vector<GltfCamera> parseGltfCameras(std::span<const unsigned char> bytes, const std::string& name,
                                         const std::string& folder, std::optional<int> scene = std::nullopt);

/// The same for a file held in memory (.glb when it starts with the binary magic "glTF", JSON
/// otherwise); external buffers and images are looked for in `folder`. `name` names it in
/// messages.
LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene = std::nullopt);

}  // namespace orbit::scene
