#include <cmath>

#include "scene/gltf_accessors.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/gltf_reading.hpp"

namespace orbit::scene {

void readCameras(const tinygltf::Model& model, GltfAsset& asset) {
  for (const GltfNode& node : asset.nodes) {
    if (node.camera < 0 || asset.cameras.count(node.camera)) continue;
    const tinygltf::Camera& c = model.cameras[std::size_t(node.camera)];
    asset.cameras.emplace(node.camera, GltfCameraModel{.name = c.name,
                                                       .type = c.type,
                                                       .yfov = c.perspective.yfov,
                                                       .aspectRatio = c.perspective.aspectRatio,
                                                       .znear = c.perspective.znear,
                                                       .zfar = c.perspective.zfar});
  }
}

const GltfCameraModel& perspectiveCamera(const GltfAsset& asset, const GltfNode& node) {
  const GltfCameraModel& c = asset.cameras.at(node.camera);
  const std::string cameraPath = "cameras[" + std::to_string(node.camera) + "]";
  if (c.type != "perspective")
    failAt(asset.file, cameraPath,
           (c.type == "orthographic" ? "an " : "a ") + c.type + " camera is not supported: only perspective");
  if (!(c.yfov > 0.0 && c.yfov < M_PI)) failAt(asset.file, cameraPath + ".perspective.yfov", "must be in (0, pi)");
  return c;
}

}  // namespace orbit::scene
