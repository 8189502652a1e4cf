#pragma once
// `orbit turntable`, `orbit flythrough` and `orbit views`: their options as typed, parsed and
// checked here (the flag named in each message), then run by render/sequence_runner.hpp, which
// says what a sequence writes.

#include <optional>
#include <string>

#include "cli/output_options.hpp"
#include "cli/render_overrides.hpp"

namespace orbit::cli {

/// `orbit views`: the camera sampling's options, as typed (camera/view_sampling.hpp).
struct ViewsArgs {
  std::string count;
  std::string sampling = "fibonacci";
  std::string elevation = "-90:90";
  std::optional<std::string> distance;  ///< D or MIN:MAX; default: the scene camera's distance
  std::string rollJitter = "0";
  std::string targetJitter = "0";
  std::string seed = "0";
};

struct SequenceArgs {
  std::string scene;   ///< empty: the built-in default scene
  std::string output;  ///< the directory (created when missing)
  RenderOverrides overrides;
  SurfaceArgs surface;
  std::string device;
  std::string poses = "colmap,nerf";
  std::optional<std::string> framesRange;
  bool resume = false;
  bool quiet = false;
  bool timings = false;               ///< where the time went, on stderr
  std::optional<std::string> frames;  ///< turntable: frame count (default 36, or the animation's)
  std::string fps = "30";             ///< fly-through, and turntable of an animation: frames per second
  std::optional<std::string> camera;  ///< fly-through: a glTF camera to follow (render/gltf_camera.hpp)
  std::optional<std::string> interp;  ///< fly-through: overrides the scene's interpolation
  ViewsArgs views;                    ///< views: the camera sampling
};

void runTurntable(const SequenceArgs& args);
void runFlythrough(const SequenceArgs& args);
void runViews(const SequenceArgs& args);

}  // namespace orbit::cli
