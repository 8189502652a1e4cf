#pragma once
// A camera of the scene's glTF file (its node places it: gltfCameras below), placed in the world
// as the scene places the file: the camera node's world pose at a scene time (its entry's
// animation moves it), then the mesh entry's scale, rotation (and spin) and position. Its
// vertical field of view is kept; its aspectRatio, znear and zfar are not (the picture's size
// sets the aspect, and the depth range is framed around the scene as for any camera).
//   - `orbit render --camera NAME|INDEX [--time T]`: the picture from it (useGltfCamera).
//   - `orbit flythrough --camera NAME|INDEX`: the camera follows its node over the animation's
//     clock; the exported poses are its poses (GltfCameraPath).

#include <memory>
#include <string>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "scene/gltf_asset.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// A perspective camera a node of the scene places.
struct GltfCamera {
  std::string name;   ///< the camera's name (may be empty)
  int index = 0;      ///< in the file's cameras
  double yfov = 0;    ///< vertical field of view, radians
  camera::Pose pose;  ///< from its node's world matrix (its scale left out)
};

/// The perspective cameras the scene's nodes place, in node order, posed by `worlds`
/// (scene::nodeWorlds()). A camera that is not perspective (scene::perspectiveCamera()) or a node
/// matrix that mirrors or shears (camera::nodeCameraPose()) is an InputError.
std::vector<GltfCamera> gltfCameras(const scene::GltfAsset& asset, const std::vector<math::Mat4>& worlds);

/// The camera `choice` names (its name, or its index in the file's cameras) of the scene's first
/// glTF mesh entry, read once and posed at any time. Throws OptionError (Option::GltfCamera) when
/// the scene has no glTF mesh or the file no such camera (the message lists the cameras it has),
/// InputError when a camera is not a perspective one.
class GltfCameraPath {
 public:
  GltfCameraPath(const scene::Scene& scene, const std::string& choice);

  /// The camera's world pose at scene time `time`.
  camera::Pose at(double time) const;
  double fovY() const { return fovY_; }  ///< radians

 private:
  scene::MeshInstance entry_;
  std::shared_ptr<const scene::GltfAsset> asset_;
  const scene::GltfAnimation* animation_ = nullptr;  // into asset_
  std::size_t node_ = 0;                             // the camera's node, in asset_->nodes
  double fovY_ = 0.0;
};

/// Sets the scene's camera to GltfCameraPath(scene, choice).at(time) and its field of view.
void useGltfCamera(scene::Scene& scene, const std::string& choice, double time = 0.0);

}  // namespace orbit::render
