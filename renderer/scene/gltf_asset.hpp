#pragma once
// A glTF 2.0 scene as plain data, read once by the loader (scene/gltf_loader.hpp) and posed at
// any time by the animator (scene/gltf_animation.hpp), as Filament's gltfio separates them: the
// nodes of one scene with their local transforms, the meshes they place (in the node's own
// space), the cameras as the file gives them (their nodes place them: camera/node_pose.hpp turns
// a node's matrix into a camera pose) and the animations. Nothing here knows tinygltf or Vulkan.
//
// Conventions: rotations are the project's (w, x, y, z); glTF's [x, y, z, w] was converted by
// the loader. A node's local transform is T·R·S, or its `matrix` (a node with a matrix is never
// animated: the specification forbids it and the loader refuses a channel that targets one).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "math/keyframes.hpp"
#include "math/types.hpp"
#include "scene/mesh.hpp"
#include "scene/texture.hpp"

namespace orbit::scene {

struct GltfNode {
  std::string path;  ///< "nodes[3]", for messages
  int parent = -1;   ///< index into GltfAsset::nodes (a parent comes before its children), -1: a root
  math::Vec3 translation{0.0};
  math::Quat rotation{1.0, 0.0, 0.0, 0.0};  ///< unit
  math::Vec3 scale{1.0};
  std::optional<math::Mat4> matrix;  ///< the node's `matrix`, when it has one instead of T, R, S
  int mesh = -1;                     ///< index into GltfAsset::meshes, or -1
  int camera = -1;                   ///< index into the file's cameras, or -1
};

enum class GltfPath { Translation, Rotation, Scale };

/// One animated property of one node.
struct GltfChannel {
  std::size_t node = 0;  ///< into GltfAsset::nodes
  GltfPath path = GltfPath::Translation;
  math::Vec3Track vectors;    ///< translation or scale
  math::QuatTrack rotations;  ///< rotation
};

struct GltfAnimation {
  std::string name;
  int index = 0;  ///< in the file's animations
  std::vector<GltfChannel> channels;
  double start = 0.0;  ///< the earliest first key of its channels
  double end = 0.0;    ///< the latest last key
};

/// A camera of the file, as it gives it (checked when a camera is asked for: a file with an
/// orthographic camera still loads as a mesh).
struct GltfCameraModel {
  std::string name;
  std::string type;          ///< "perspective" or "orthographic"
  double yfov = 0.0;         ///< vertical field of view, radians (perspective)
  double aspectRatio = 0.0;  ///< width / height, 0 when the file leaves it to the viewport
  double znear = 0.0;        ///< distance to the near plane
  double zfar = 0.0;         ///< distance to the far plane, 0 for none (an infinite projection)
};

struct GltfAsset {
  std::string file;              ///< names it in messages
  std::vector<GltfNode> nodes;   ///< the scene's nodes, parents first
  std::vector<Mesh> meshes;      ///< each glTF mesh once in its nodes' space (twice when a
                                 ///< mirroring node places it: a copy with its triangles turned)
  std::map<int, GltfCameraModel> cameras;      ///< by index in the file's cameras
  std::vector<GltfAnimation> animations;       ///< every animation of the file, in file order
  std::map<std::string, Texture> textures;     ///< embedded images, by the name materials give
  std::vector<std::string> warnings;
};

}  // namespace orbit::scene
