#pragma once
// `orbit render [SCENE]`: one picture of a scene, offscreen, to a PNG file (or stdout with -o -).
// Options given on the command line override the scene (DESIGN.md, "The orbit command").

#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace orbit::app {

/// The render and camera options every rendering command shares, as typed; empty when not given.
struct RenderOverrides {
  std::optional<std::string> size;         ///< WxH
  std::optional<std::string> samples;      ///< 1 or 4
  std::optional<std::string> aa;           ///< none, msaa4 or edge
  std::optional<std::string> background;   ///< #rrggbb or "transparent"
  std::optional<std::string> azimuth;      ///< degrees
  std::optional<std::string> elevation;    ///< degrees, -90..90
  std::optional<std::string> distance;     ///< > 0
  std::optional<std::string> orientation;  ///< w,x,y,z: the camera-to-world rotation C
};

/// Applies the overrides to the scene. Throws InputError naming the option and the value.
void applyOverrides(scene::Scene& scene, const RenderOverrides& overrides);

struct RenderArgs {
  std::string scene;   ///< empty: the built-in default scene
  std::string output;  ///< empty: <scene name>.png in the working directory; "-": stdout
  RenderOverrides overrides;
  std::string device;
  std::string posing = "gpu";  ///< "gpu" (the compute shader) or "cpu" (the float reference)
  bool timings = false;        ///< where the time went, on stderr
};

/// The file `orbit render` writes when -o is not given.
std::string defaultOutputPath(const std::string& sceneArgument);

/// Renders and writes the PNG atomically. Warnings (a missing .mtl, an unreadable texture)
/// go to stderr, once each. Throws InputError (bad input) or runtime errors.
void runRender(const RenderArgs& args);

}  // namespace orbit::app
