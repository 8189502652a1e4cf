#pragma once
// `orbit view [SCENE] [--script FILE]`: the orbit-camera viewer. A resizable GLFW window on
// Vulkan: each frame the compute pass poses the meshes and the raster pass draws them offscreen
// (exactly as `orbit render` does), the presenter blits the picture into the swapchain and the
// readout is drawn on top. Input goes through ViewerInput (viewer_input.hpp), from the window or
// from a script (view_script.hpp). Screenshots (P, or `screenshot PATH`) are the offscreen
// picture at the framebuffer's size, without the readout: P writes orbit-view-0001.png, or the
// first such name not taken, in the working directory.

#include <optional>
#include <vector>
#include <string>

#include "cli/render_command.hpp"

namespace orbit::viewer {

struct ViewArgs {
  std::string scene;  ///< empty: the built-in default scene
  std::optional<std::string> script;
  render::RenderOverrides overrides;
  std::string device;
  bool timings = false;  ///< frames drawn and frames/s on stderr at the end
  /// --align SOURCE TARGET (two OBJ files): the viewer shows both, N steps ICP.
  std::vector<std::string> align;
  std::string alignMethod = "icp";  ///< icp or icp-plane
};

void runView(const ViewArgs& args);

}  // namespace orbit::viewer
