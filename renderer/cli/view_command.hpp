#pragma once
// `orbit view [SCENE] [--script FILE] [--align SOURCE TARGET]`: the viewer's options as typed,
// checked here, then viewer/view_command.hpp opens the window.

#include <optional>
#include <string>
#include <vector>

#include "cli/render_overrides.hpp"

namespace orbit::cli {

struct ViewArgs {
  std::string scene;  ///< empty: the built-in default scene
  std::optional<std::string> script;
  RenderOverrides overrides;
  std::string device;
  bool timings = false;  ///< frames drawn and frames/s on stderr at the end
  /// --align SOURCE TARGET (two OBJ files): the viewer shows both, N steps ICP.
  std::vector<std::string> align;
  std::string alignMethod = "icp";  ///< icp or icp-plane
};

/// The scene (SCENE, or the two files of --align) with the overrides, in the viewer.
void runView(const ViewArgs& args);

}  // namespace orbit::cli
