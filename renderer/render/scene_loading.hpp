#pragma once
// What `orbit render` and its siblings load before any GPU work: the scene (a JSON file, an OBJ
// wrapped in the default scene, or the built-in default scene), then each distinct mesh once
// (built-in or OBJ) and each distinct texture once.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpu/scene_geometry.hpp"
#include "scene/gltf_asset.hpp"
#include "scene/mesh.hpp"
#include "scene/scene.hpp"
#include "scene/texture.hpp"

namespace orbit::render {

/// SCENE as the command line gives it: empty for the built-in default scene; a path ending in
/// .json (any case) for a scene file; any other path for an OBJ mesh. Throws InputError.
scene::Scene loadScene(const std::string& sceneArgument);

struct LoadedMeshes {
  std::map<std::string, scene::Mesh> meshes;       ///< built-in and OBJ meshes, by scene::meshKey
  std::map<std::string, scene::GltfAsset> gltf;    ///< glTF files, by scene::meshKey (their
                                                   ///< embedded images moved into `textures`)
  std::map<std::string, scene::Texture> textures;  ///< by resolved path; unreadable ones left out
  std::vector<std::string> warnings;               ///< each once, for the caller to print
};

/// Loads what the scene's instances name. A texture that cannot be read is a warning (the
/// material's colour is used instead), as a missing .mtl is.
/// How many frames the meshes will be drawn for. For many (sequences, the viewer) the OBJ files'
/// triangles are put in vertex-cache order (scene::optimizeTriangleOrder), which costs more
/// time to load than one frame's draw gains.
enum class MeshUse { OneFrame, ManyFrames };

LoadedMeshes loadMeshes(const scene::Scene& scene, MeshUse use = MeshUse::OneFrame);

/// One object of the scene: a mesh entry's mesh, or for a glTF entry one node that places a mesh.
struct ScenePart {
  std::size_t entry = 0;                  ///< index into scene.meshes
  const scene::Mesh* mesh = nullptr;      ///< into `loaded`
  const scene::GltfAsset* asset = nullptr;  ///< a glTF entry's file, else null
  std::size_t node = 0;                   ///< a glTF entry's node (into asset->nodes)
};

/// The scene's objects in order: entries in scene order, a glTF entry's nodes in node order.
std::vector<ScenePart> sceneParts(const scene::Scene& scene, const LoadedMeshes& loaded);

/// The objects to draw, one per scene part, pointing into `loaded`; the parts of one entry
/// share its mask id (the entry's index plus 1).
std::vector<gpu::GeometryObject> geometryObjects(const scene::Scene& scene, const LoadedMeshes& loaded);

}  // namespace orbit::render
