#include "render/scene_loading.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/default_scene.hpp"
#include "render/scene_posing.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/mesh.hpp"
#include "scene/obj_loader.hpp"
#include "scene/scene_json.hpp"
#include "scene/texture.hpp"

namespace orbit::render {
namespace {

bool endsWithJson(std::string path) {
  std::transform(path.begin(), path.end(), path.begin(), [](unsigned char c) { return std::tolower(c); });
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

/// The image files the mesh's materials name, each tried once; one that cannot be read is a
/// warning (the material's colour is used instead).
void loadTextureFiles(const scene::Mesh& mesh, LoadedMeshes& loaded, std::set<std::string>& tried,
                      std::vector<std::string>& warnings) {
  for (const scene::Material& material : mesh.materials) {
    if (material.diffuseTexture.empty() || loaded.textures.count(material.diffuseTexture) ||
        !tried.insert(material.diffuseTexture).second)
      continue;
    if (std::optional<scene::Texture> t = scene::tryLoadTexture(material.diffuseTexture, warnings))
      loaded.textures.emplace(material.diffuseTexture, std::move(*t));
  }
}

}  // namespace

scene::Scene loadScene(const std::string& sceneArgument) {
  if (sceneArgument.empty()) return scene::defaultScene();
  scene::Scene scene =
      endsWithJson(sceneArgument) ? scene::loadSceneFile(sceneArgument) : scene::sceneForObj(sceneArgument);
  // Noted now, before they are read, so that an output named like one is refused before any
  // work (base/input_files.hpp); textures and .mtl files are noted as they are read.
  for (const scene::MeshInstance& instance : scene.meshes)
    if (instance.source.rfind(scene::kBuiltinPrefix, 0) != 0) base::noteInputFile(instance.source);
  return scene;
}

LoadedMeshes loadMeshes(const scene::Scene& scene, MeshUse use) {
  LoadedMeshes loaded;
  std::set<std::string> warned;
  std::set<std::string> triedTextures;
  std::vector<std::string> warnings;
  for (const scene::MeshInstance& instance : scene.meshes) {
    const std::string key = scene::meshKey(instance);
    if (loaded.meshes.count(key) || loaded.gltf.count(key)) continue;
    if (instance.source.rfind(scene::kBuiltinPrefix, 0) == 0) {
      loaded.meshes.emplace(instance.source,
                            scene::builtinMesh(std::string_view(instance.source).substr(scene::kBuiltinPrefix.size())));
      continue;
    }
    if (scene::isGltfPath(instance.source)) {
      scene::GltfAsset asset = scene::loadGltfAsset(instance.source, instance.gltfScene);
      if (std::none_of(asset.nodes.begin(), asset.nodes.end(), [&asset](const scene::GltfNode& n) {
            return n.mesh >= 0 && !asset.meshes[std::size_t(n.mesh)].indices.empty();
          }))
        throw InputError(instance.source + ": the scene has no triangles");
      if (use == MeshUse::ManyFrames)
        for (scene::Mesh& mesh : asset.meshes) scene::optimizeTriangleOrder(mesh);
      warnings.insert(warnings.end(), asset.warnings.begin(), asset.warnings.end());
      for (auto& [name, texture] : asset.textures) loaded.textures.emplace(name, std::move(texture));
      asset.textures.clear();
      for (const scene::Mesh& mesh : asset.meshes) loadTextureFiles(mesh, loaded, triedTextures, warnings);
      loaded.gltf.emplace(key, std::move(asset));
      continue;
    }
    scene::LoadedMesh obj = scene::loadObj(instance.source);
    if (use == MeshUse::ManyFrames) scene::optimizeTriangleOrder(obj.mesh);
    warnings.insert(warnings.end(), obj.warnings.begin(), obj.warnings.end());
    loadTextureFiles(obj.mesh, loaded, triedTextures, warnings);
    loaded.meshes.emplace(key, std::move(obj.mesh));
  }
  // Each entry's animation exists (on this thread, so that it wins over a missing device).
  for (std::size_t e = 0; e < scene.meshes.size(); ++e)
    if (const auto g = loaded.gltf.find(scene::meshKey(scene.meshes[e])); g != loaded.gltf.end())
      scene::chooseAnimation(g->second, scene.meshes[e].animation, animationOption(e));
  // tinyobjloader repeats a warning for every face group that names a missing material.
  for (std::string& w : warnings)
    if (warned.insert(w).second) loaded.warnings.push_back(std::move(w));
  return loaded;
}

std::vector<ScenePart> sceneParts(const scene::Scene& scene, const LoadedMeshes& loaded) {
  std::vector<ScenePart> parts;
  for (std::size_t e = 0; e < scene.meshes.size(); ++e) {
    const std::string key = scene::meshKey(scene.meshes[e]);
    if (const auto g = loaded.gltf.find(key); g != loaded.gltf.end()) {
      const scene::GltfAsset& asset = g->second;
      for (std::size_t n = 0; n < asset.nodes.size(); ++n)
        if (asset.nodes[n].mesh >= 0) parts.push_back({e, &asset.meshes[std::size_t(asset.nodes[n].mesh)], &asset, n});
      continue;
    }
    parts.push_back({e, &loaded.meshes.at(key), nullptr, 0});
  }
  return parts;
}

std::vector<gpu::GeometryObject> geometryObjects(const scene::Scene& scene, const LoadedMeshes& loaded) {
  std::vector<gpu::GeometryObject> objects;
  for (const ScenePart& part : sceneParts(scene, loaded)) {
    gpu::GeometryObject object;
    object.mesh = part.mesh;
    object.color = scene.meshes[part.entry].color;
    object.id = static_cast<std::uint32_t>(part.entry + 1);
    for (const scene::Material& material : object.mesh->materials) {
      const auto it = loaded.textures.find(material.diffuseTexture);
      object.textures.push_back(it != loaded.textures.end() ? &it->second : nullptr);
    }
    objects.push_back(object);
  }
  return objects;
}

}  // namespace orbit::render
