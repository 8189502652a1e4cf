#include "scene/gltf_loader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <utility>

#include <glm/mat3x3.hpp>

#include "base/error.hpp"
#include "scene/gltf_accessors.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_reading.hpp"
#include "scene/text_file.hpp"

namespace orbit::scene {
namespace {

/// The whole scene as one mesh in world space: every node's mesh transformed by its matrix
/// (positions), its inverse transpose (normals); mirroring nodes place the turned copy already.
LoadedMesh bake(const GltfAsset& asset, const std::vector<math::Mat4>& worlds) {
  LoadedMesh out;
  out.warnings = asset.warnings;
  out.textures = asset.textures;
  std::map<std::pair<int, std::uint32_t>, std::uint32_t> materialOf;  // (mesh, its slot) -> slot
  std::size_t vertices = 0;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const int m = asset.nodes[i].mesh;
    if (m < 0) continue;
    const Mesh& mesh = asset.meshes[std::size_t(m)];
    if (mesh.positions.size() > kMaxGltfVertices - vertices)
      failAt(asset.file, asset.nodes[i].path,
             "the scene's nodes together place more than " + std::to_string(kMaxGltfVertices) + " vertices");
    vertices += mesh.positions.size();
    const glm::dmat3 linear(worlds[i]);
    if (!(std::abs(glm::determinant(linear)) > 0.0)) continue;  // a zero scale: nothing to see
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(linear));
    const auto base = static_cast<std::uint32_t>(out.mesh.positions.size());
    const bool colored = !mesh.colors.empty() || !out.mesh.colors.empty();  // white where a mesh has none
    if (colored && out.mesh.colors.empty()) out.mesh.colors.assign(base, glm::vec4(1.0f));
    if (colored)
      for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        out.mesh.colors.push_back(mesh.colors.empty() ? glm::vec4(1.0f) : mesh.colors[v]);
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      out.mesh.positions.push_back(glm::vec3(worlds[i] * glm::dvec4(glm::dvec3(mesh.positions[v]), 1.0)));
      const glm::dvec3 n = normalMatrix * glm::dvec3(mesh.normals[v]);
      const double len = glm::length(n);
      out.mesh.normals.push_back(len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f, 0.0f, 1.0f));
      out.mesh.uvs.push_back(mesh.uvs[v]);
    }
    for (const std::uint32_t index : mesh.indices) out.mesh.indices.push_back(base + index);
    for (const std::uint32_t slot : mesh.triangleMaterial) {
      const auto [it, fresh] = materialOf.try_emplace({m, slot}, std::uint32_t(out.mesh.materials.size()));
      if (fresh) out.mesh.materials.push_back(mesh.materials[slot]);
      out.mesh.triangleMaterial.push_back(it->second);
    }
  }
  if (out.mesh.indices.empty()) throw InputError(asset.file + ": the scene has no triangles");
  if (out.mesh.materials.empty()) out.mesh.materials.push_back(Material{});
  validate(out.mesh, asset.file);
  return out;
}

}  // namespace

bool isGltfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".gltf" || ext == ".glb";
}

GltfAsset parseGltfAsset(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                         std::optional<int> scene) {
  const tinygltf::Model model = parseModel(bytes, name, folder);
  GltfAsset asset;
  asset.file = name;
  std::vector<int> fileIndex;
  asset.nodes = sceneNodes(model, chosenScene(model, scene, name).nodes, name, fileIndex, asset.warnings);
  std::vector<int> nodeOf(model.nodes.size(), -1);
  for (std::size_t i = 0; i < fileIndex.size(); ++i) nodeOf[std::size_t(fileIndex[i])] = static_cast<int>(i);
  readMeshes(model, folder, asset);
  readAnimations(model, nodeOf, asset);
  readCameras(model, asset);
  warnUnapplied(model, asset.warnings, name);
  return asset;
}

GltfAsset loadGltfAsset(const std::string& path, std::optional<int> scene) {
  const std::string text = readUserText(path, "glTF file", true);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  return parseGltfAsset(std::span(reinterpret_cast<const unsigned char*>(text.data()), text.size()), path,
                        folder.empty() ? "." : folder, scene);
}

LoadedMesh bakeGltf(const GltfAsset& asset, const GltfAnimation* animation, double time) {
  return bake(asset, nodeWorlds(asset, animation, time));
}

LoadedMesh parseGltf(std::span<const unsigned char> bytes, const std::string& name, const std::string& folder,
                     std::optional<int> scene) {
  return bakeGltf(parseGltfAsset(bytes, name, folder, scene));
}

LoadedMesh loadGltf(const std::string& path, std::optional<int> scene) { return bakeGltf(loadGltfAsset(path, scene)); }

}  // namespace orbit::scene
