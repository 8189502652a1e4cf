#include "render/gltf_camera.hpp"

#include <algorithm>
#include <cctype>

#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "math/quaternion.hpp"
#include "render/frame_setup.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"

namespace orbit::render {
namespace {

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 10 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string listed(const std::vector<scene::GltfCamera>& cameras) {
  if (cameras.empty()) return "it places none";
  std::string text = "it has";
  for (const scene::GltfCamera& c : cameras)
    text += " " + std::to_string(c.index) + (c.name.empty() ? "" : " '" + c.name + "'");
  return text;
}

}  // namespace

void useGltfCamera(scene::Scene& scene, const std::string& choice, double time) {
  const auto entry = std::find_if(scene.meshes.begin(), scene.meshes.end(),
                                  [](const scene::MeshInstance& m) { return scene::isGltfPath(m.source); });
  if (entry == scene.meshes.end()) throw InputError("--camera '" + choice + "': the scene has no glTF mesh");
  const scene::GltfAsset asset = scene::loadGltfAsset(entry->source, entry->gltfScene);
  const scene::GltfAnimation* animation = scene::chooseAnimation(asset, entry->animation, "animation");
  const std::vector<scene::GltfCamera> cameras = scene::gltfCameras(asset, scene::nodeWorlds(asset, animation, time));
  const auto found = std::find_if(cameras.begin(), cameras.end(), [&choice](const scene::GltfCamera& c) {
    return isIndex(choice) ? c.index == std::stoi(choice) : c.name == choice;
  });
  if (found == cameras.end())
    throw InputError("--camera '" + choice + "': " + entry->source + " has no camera of that name or number (" +
                     listed(cameras) + ")");
  // The file's world into the scene's: p' = s·R·p + t for positions, R·C for the orientation.
  const math::RigidTransform place = instanceTransform(*entry, time);
  const math::Quat r = math::normalize(place.rotation);
  const math::Quat c = math::normalize(r * found->pose.orientation);
  const math::Vec3 eye = place.scale * math::rotate(r, found->pose.position) + place.translation;
  scene.camera.orientation = c;
  scene.camera.distance = 1.0;  // the orbit camera sits `distance` behind its target: at the eye
  scene.camera.target = eye + math::rotate(c, math::Vec3(0.0, 0.0, -1.0));
  scene.camera.fovDeg = glm::degrees(found->yfov);
}

}  // namespace orbit::render
