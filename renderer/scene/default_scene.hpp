#pragma once
// The built-in default scene: what every command uses when it is given no scene, so that the
// project runs with no files at all (docs/design.md, "The orbit command"). It is a scene file
// compiled into the binary and parsed like any other (scene_json.hpp), using only built-in
// meshes: the teapot in the middle, a tilted torus, a turned cube and a small sphere around it,
// each in its own colour and each posed with a different rotation form, under a key and a fill
// light; camera at azimuth 30, elevation 20; 1024x768 with 4 samples; a fly-through around it.

#include <string_view>

#include "scene/scene.hpp"

namespace orbit::scene {

/// The JSON text of the default scene, a valid scene file ( paths in it
/// are built-in meshes only, so it reads the same from any folder).
std::string_view defaultSceneJson();

/// defaultSceneJson() parsed by parseScene() with an empty base folder.
Scene defaultScene();

}  // namespace orbit::scene
