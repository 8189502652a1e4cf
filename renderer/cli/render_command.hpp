#pragma once
// `orbit render [SCENE]`: one picture of a scene, offscreen, to a PNG file (or stdout with -o -).
// Options given on the command line override the scene (docs/design.md, "The orbit command").

#include <optional>
#include <string>

#include "render/overrides.hpp"
#include "render/surface_outputs.hpp"

namespace orbit::cli {

/// The outputs beside the colour picture, as typed (render/surface_outputs.hpp).
struct SurfaceArgs {
  std::string outputs = "color";
  render::Choice depth, normals, depthPngScale, exrCompression;  ///< empty when not given
};

/// Checks and converts them. Throws InputError.
render::SurfaceOptions surfaceOptions(const SurfaceArgs& args);

struct RenderArgs {
  std::string scene;   ///< empty: the built-in default scene
  std::string output;  ///< empty: <scene name>.png in the working directory; "-": stdout
  render::RenderOverrides overrides;
  SurfaceArgs surface;
  std::string device;
  std::string posing = "gpu";  ///< "gpu" (the compute shader) or "cpu" (the float reference)
  std::optional<std::string> camera;  ///< a glTF camera's name or index (render/gltf_camera.hpp)
  std::string time = "0";             ///< scene time, seconds: spins and glTF animations
  bool timings = false;        ///< where the time went, on stderr
};

/// --camera (a glTF camera) with an option that places the camera otherwise: InputError.
void refuseCameraOverrides(const render::RenderOverrides& overrides, const std::string& camera);

/// The file `orbit render` writes when -o is not given.
std::string defaultOutputPath(const std::string& sceneArgument);

/// Renders and writes the PNG atomically. Warnings (a missing .mtl, an unreadable texture)
/// go to stderr, once each. Throws InputError (bad input) or runtime errors.
void runRender(const RenderArgs& args);

}  // namespace orbit::cli
