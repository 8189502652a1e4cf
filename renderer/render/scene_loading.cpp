#include "render/scene_loading.hpp"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/default_scene.hpp"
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
    if (loaded.meshes.count(key)) continue;
    if (instance.source.rfind(scene::kBuiltinPrefix, 0) == 0) {
      loaded.meshes.emplace(instance.source,
                            scene::builtinMesh(std::string_view(instance.source).substr(scene::kBuiltinPrefix.size())));
      continue;
    }
    scene::LoadedMesh obj = scene::isGltfPath(instance.source) ? scene::loadGltf(instance.source, instance.gltfScene)
                                                               : scene::loadObj(instance.source);
    if (use == MeshUse::ManyFrames) scene::optimizeTriangleOrder(obj.mesh);
    warnings.insert(warnings.end(), obj.warnings.begin(), obj.warnings.end());
    for (auto& [name, texture] : obj.textures) loaded.textures.emplace(name, std::move(texture));
    for (const scene::Material& material : obj.mesh.materials) {
      if (material.diffuseTexture.empty() || loaded.textures.count(material.diffuseTexture) ||
          !triedTextures.insert(material.diffuseTexture).second)
        continue;
      if (std::optional<scene::Texture> t = scene::tryLoadTexture(material.diffuseTexture, warnings))
        loaded.textures.emplace(material.diffuseTexture, std::move(*t));
    }
    loaded.meshes.emplace(key, std::move(obj.mesh));
  }
  // tinyobjloader repeats a warning for every face group that names a missing material.
  for (std::string& w : warnings)
    if (warned.insert(w).second) loaded.warnings.push_back(std::move(w));
  return loaded;
}

std::vector<gpu::GeometryObject> geometryObjects(const scene::Scene& scene, const LoadedMeshes& loaded) {
  std::vector<gpu::GeometryObject> objects;
  for (const scene::MeshInstance& instance : scene.meshes) {
    gpu::GeometryObject object;
    object.mesh = &loaded.meshes.at(scene::meshKey(instance));
    object.color = instance.color;
    for (const scene::Material& material : object.mesh->materials) {
      const auto it = loaded.textures.find(material.diffuseTexture);
      object.textures.push_back(it != loaded.textures.end() ? &it->second : nullptr);
    }
    objects.push_back(object);
  }
  return objects;
}

}  // namespace orbit::render
