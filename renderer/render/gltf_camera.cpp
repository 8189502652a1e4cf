#include "render/gltf_camera.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "base/error.hpp"
#include "camera/node_pose.hpp"
#include "math/quaternion.hpp"
#include "render/frame_setup.hpp"
#include "render/option_error.hpp"
#include "render/scene_posing.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"

namespace orbit::render {
namespace {

bool isIndex(const std::string& text) {
  return !text.empty() && text.size() < 10 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

std::string listed(const std::vector<GltfCamera>& cameras) {
  if (cameras.empty()) return "it places none";
  std::string text = "it has";
  for (const GltfCamera& c : cameras)
    text += " " + std::to_string(c.index) + (c.name.empty() ? "" : " '" + c.name + "'");
  return text;
}

}  // namespace

std::vector<GltfCamera> gltfCameras(const scene::GltfAsset& asset, const std::vector<math::Mat4>& worlds) {
  std::vector<GltfCamera> cameras;
  for (std::size_t i = 0; i < asset.nodes.size(); ++i) {
    const scene::GltfNode& node = asset.nodes[i];
    if (node.camera < 0) continue;
    const scene::GltfCameraModel& c = scene::perspectiveCamera(asset, node);
    cameras.push_back({c.name, node.camera, c.yfov, camera::nodeCameraPose(worlds[i], asset.file + ": " + node.path)});
  }
  return cameras;
}

GltfCameraPath::GltfCameraPath(const scene::Scene& scene, const std::string& choice) {
  const auto entry = std::find_if(scene.meshes.begin(), scene.meshes.end(),
                                  [](const scene::MeshInstance& m) { return scene::isGltfPath(m.source); });
  if (entry == scene.meshes.end()) throw OptionError(Option::GltfCamera, "the scene has no glTF mesh");
  entry_ = *entry;
  asset_ = std::make_shared<const scene::GltfAsset>(scene::loadGltfAsset(entry->source, entry->gltfScene));
  animation_ =
      scene::chooseAnimation(*asset_, entry->animation, animationOption(std::size_t(entry - scene.meshes.begin())));
  // Checked at rest: every camera the scene places is perspective and placeable.
  const std::vector<GltfCamera> cameras = gltfCameras(*asset_, scene::nodeWorlds(*asset_, nullptr, 0.0));
  const auto found = std::find_if(cameras.begin(), cameras.end(), [&choice](const GltfCamera& c) {
    return isIndex(choice) ? c.index == std::stoi(choice) : c.name == choice;
  });
  if (found == cameras.end())
    throw OptionError(Option::GltfCamera,
                      entry->source + " has no camera of that name or number (" + listed(cameras) + ")");
  fovY_ = found->yfov;
  for (std::size_t n = 0; n < asset_->nodes.size(); ++n)
    if (asset_->nodes[n].camera == found->index) {
      node_ = n;
      break;
    }
}

camera::Pose GltfCameraPath::at(double time) const {
  // The camera's pose in the file's world, then the file's world into the scene's: p' = s·R·p + t
  // for positions, R·C for the orientation.
  const std::vector<math::Mat4> worlds = scene::nodeWorlds(*asset_, animation_, time);
  const camera::Pose local = camera::nodeCameraPose(worlds[node_], asset_->file + ": " + asset_->nodes[node_].path);
  const math::RigidTransform place = instanceTransform(entry_, time);
  const math::Quat r = math::normalize(place.rotation);
  camera::Pose pose;
  pose.orientation = math::normalize(r * local.orientation);
  pose.position = place.scale * math::rotate(r, local.position) + place.translation;
  return pose;
}

void useGltfCamera(scene::Scene& scene, const std::string& choice, double time) {
  const GltfCameraPath path(scene, choice);
  const camera::Pose pose = path.at(time);
  scene.camera.orientation = pose.orientation;
  scene.camera.distance = 1.0;  // the orbit camera sits `distance` behind its target: at the eye
  scene.camera.target = pose.position + math::rotate(pose.orientation, math::Vec3(0.0, 0.0, -1.0));
  scene.camera.fovDeg = glm::degrees(path.fovY());
}

}  // namespace orbit::render
