#pragma once
// What a mesh file's loader gives (obj_loader.hpp, gltf_loader.hpp): the mesh, the textures it
// decoded already, and its warnings.

#include <map>
#include <string>
#include <vector>

#include "scene/mesh.hpp"
#include "scene/texture.hpp"

namespace orbit::scene {

struct LoadedMesh {
  Mesh mesh;
  /// Textures decoded already (a glTF file's embedded images), by the materials' diffuseTexture
  /// names ("model.glb#images[0]"); others are files, read by the caller.
  std::map<std::string, Texture> textures;
  /// The loader's warnings, one line each (a missing .mtl is one), for the caller to print.
  std::vector<std::string> warnings;
};

}  // namespace orbit::scene
