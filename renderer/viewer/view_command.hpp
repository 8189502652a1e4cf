#pragma once
// `orbit view [SCENE] [--script FILE]`: the orbit-camera viewer. A resizable GLFW window on
// Vulkan: each frame the compute pass poses the meshes and the raster pass draws them offscreen
// (exactly as `orbit render` does), the presenter blits the picture into the swapchain and the
// readout is drawn on top. Input goes through ViewerInput (viewer_input.hpp), from the window or
// from a script (view_script.hpp). Screenshots (P, or `screenshot PATH`) are the offscreen
// picture at the framebuffer's size, without the readout: P writes orbit-view-0001.png, or the
// first such name not taken, in the working directory.

#include <optional>
#include <string>
#include <vector>

#include "align/estimation.hpp"
#include "scene/scene.hpp"

namespace orbit::viewer {

struct ViewOptions {
  std::string title;                  ///< what the window's title names: the scene's file, or "default scene"
  std::optional<std::string> script;  ///< a script to play instead of the window's input (view_script.hpp)
  std::string device;                 ///< the device to pick (gpu::contextOptionsFromEnvironment)
  bool timings = false;               ///< frames drawn and frames/s on stderr at the end
  /// SOURCE and TARGET of the registration the viewer steps (align_mode.hpp), when the scene is
  /// alignmentScene()'s: N steps ICP.
  std::vector<std::string> align;
  align::Method alignMethod = align::Method::PointToPoint;
};

/// Opens the window on `scene` (overrides applied) and runs it until it is closed.
void runView(const scene::Scene& scene, const ViewOptions& options);

}  // namespace orbit::viewer
