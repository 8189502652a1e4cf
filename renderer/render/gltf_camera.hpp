#pragma once
// `orbit render --camera NAME|INDEX`: the picture from a camera of the scene's glTF file
// (scene/gltf_loader.hpp's loadGltfCameras), placed in the world as the scene places the file:
// the camera node's world pose, then the mesh entry's scale, rotation and position. Its vertical
// field of view is kept; its aspectRatio, znear and zfar are not (the picture's size sets the
// aspect, and the depth range is framed around the scene as for any camera).

#include <string>

#include "scene/scene.hpp"

namespace orbit::render {

/// Sets the scene's camera to the camera of its first glTF mesh entry named `choice`, or whose
/// index in the file's cameras `choice` is, where the entry's animation has its node at scene
/// time `time`. Throws InputError when the scene has no glTF mesh or the file no such camera
/// (the message lists the cameras it has).
void useGltfCamera(scene::Scene& scene, const std::string& choice, double time = 0.0);

}  // namespace orbit::render
