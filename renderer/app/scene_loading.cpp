#include "app/scene_loading.hpp"

#include <algorithm>
#include <cctype>

#include "math/error.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/default_scene.hpp"
#include "scene/obj_loader.hpp"
#include "scene/scene_json.hpp"
#include "scene/texture.hpp"

namespace orbit::app {
namespace {

constexpr std::string_view kBuiltinPrefix = "builtin:";

bool endsWithJson(std::string path) {
  std::transform(path.begin(), path.end(), path.begin(), [](unsigned char c) { return std::tolower(c); });
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}

}  // namespace

scene::Scene loadScene(const std::string& sceneArgument) {
  if (sceneArgument.empty()) return scene::defaultScene();
  if (endsWithJson(sceneArgument)) return scene::loadSceneFile(sceneArgument);
  return scene::sceneForObj(sceneArgument);
}

LoadedMeshes loadMeshes(const scene::Scene& scene) {
  LoadedMeshes loaded;
  for (const scene::MeshInstance& instance : scene.meshes) {
    if (loaded.meshes.count(instance.source)) continue;
    if (instance.source.rfind(kBuiltinPrefix, 0) == 0) {
      loaded.meshes.emplace(instance.source, scene::builtinMesh(std::string_view(instance.source).substr(kBuiltinPrefix.size())));
      continue;
    }
    scene::LoadedMesh obj = scene::loadObj(instance.source);
    for (std::string& w : obj.warnings) loaded.warnings.push_back(std::move(w));
    for (const scene::Material& material : obj.mesh.materials) {
      if (material.diffuseTexture.empty() || loaded.textures.count(material.diffuseTexture)) continue;
      try {
        scene::Texture t = scene::loadTexture(material.diffuseTexture);
        loaded.textures.emplace(material.diffuseTexture, gpu::TextureSource{t.width, t.height, std::move(t.rgba)});
      } catch (const InputError& e) {
        loaded.warnings.push_back(std::string(e.what()) + " (using the material's colour)");
        loaded.textures.emplace(material.diffuseTexture, gpu::TextureSource{});
      }
    }
    loaded.meshes.emplace(instance.source, std::move(obj.mesh));
  }
  return loaded;
}

std::vector<gpu::GeometryObject> geometryObjects(const scene::Scene& scene, const LoadedMeshes& loaded) {
  std::vector<gpu::GeometryObject> objects;
  for (const scene::MeshInstance& instance : scene.meshes) {
    gpu::GeometryObject object;
    object.mesh = &loaded.meshes.at(instance.source);
    object.color = instance.color;
    for (const scene::Material& material : object.mesh->materials) {
      const auto it = loaded.textures.find(material.diffuseTexture);
      const bool usable = it != loaded.textures.end() && it->second.width > 0;
      object.textures.push_back(usable ? &it->second : nullptr);
    }
    objects.push_back(object);
  }
  return objects;
}

}  // namespace orbit::app
