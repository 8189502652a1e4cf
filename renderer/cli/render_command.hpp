#pragma once
// `orbit render [SCENE]`: one picture of a scene, offscreen, to a PNG file (or stdout with -o -).
// Options given on the command line override the scene (docs/design.md, "The orbit command").

#include <optional>
#include <string>

#include "cli/output_options.hpp"
#include "cli/render_overrides.hpp"

namespace orbit::cli {

struct RenderArgs {
  std::string scene;   ///< empty: the built-in default scene
  std::string output;  ///< empty: <scene name>.png in the working directory; "-": stdout
  RenderOverrides overrides;
  SurfaceArgs surface;
  std::string device;
  std::string posing = "gpu";  ///< "gpu" (the compute shader) or "cpu" (the float reference)
  std::optional<std::string> camera;  ///< a glTF camera's name or index (render/gltf_camera.hpp)
  std::string time = "0";             ///< scene time, seconds: spins and glTF animations
  bool timings = false;        ///< where the time went, on stderr
};

/// The file `orbit render` writes when -o is not given.
std::string defaultOutputPath(const std::string& sceneArgument);

/// Checks the options, loads the scene and places its camera, then render::renderStill
/// (render/still_render.hpp) renders and writes. Throws InputError (bad input) or runtime errors.
void runRender(const RenderArgs& args);

}  // namespace orbit::cli
