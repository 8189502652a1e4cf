#pragma once
// `orbit turntable` and `orbit flythrough`: image sequences, DIR/frame_0000.png onward, with the
// camera pose of every frame (pose_files.hpp). The device, geometry, pipelines and buffers are
// made once per command; each frame's PNG is encoded while the next one renders.
//   --frames-range A:B renders frames A..B-1 only, with the names and poses of the whole run, so
//   a job array can split one sequence over many processes or machines.
//   --resume skips frames already written whole (a complete PNG of the right size). Frames are
//   written atomically, so a killed run leaves whole frames or none; a kill that allows no
//   clean-up (SIGKILL) can leave a hidden temporary file, which --resume removes for the frames
//   of its own range.

#include <optional>
#include <string>

#include "cli/render_command.hpp"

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
  render::RenderOverrides overrides;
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
