// Fuzz target: the viewer's --script files (viewer/view_script.hpp), parsed and then played through
// the viewer's input handling (arcball, pan, zoom, keys, bookmarks) as the viewer plays them,
// without a window. Any text either is refused with an InputError naming a line, or plays to
// the end with the camera finite and unit after every frame.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "viewer/view_script.hpp"

namespace {

using orbit::fuzz::finite;
using orbit::fuzz::require;
using orbit::fuzz::requireUnit;

/// Enough frames for a few drags; `wait 1000000` is cut short here, not in the viewer.
constexpr std::size_t kMaxFrames = 2000;

orbit::viewer::ViewerSettings settings() {
  orbit::viewer::ViewerSettings s;
  s.home = orbit::camera::Bookmark{orbit::math::Vec3(0.0), 3.0, orbit::math::Quat(1.0, 0.0, 0.0, 0.0)};
  s.radius = 1.0;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    orbit::viewer::ScriptPlayer player(orbit::viewer::parseScript(text, "fuzz.script"));
    orbit::viewer::ViewerInput input(orbit::camera::Viewport{640.0, 480.0}, settings());
    for (std::size_t frame = 0; frame < kMaxFrames && !player.finished() && !input.quitRequested(); ++frame) {
      player.step(input, [](const std::string& path) { require(!path.empty(), "a screenshot without a path"); });
      input.advance(orbit::viewer::kScriptFrameSeconds);
      const orbit::camera::Pose pose = input.pose();
      requireUnit(pose.orientation, "a non-unit camera orientation");
      require(finite(pose.position), "a non-finite camera position");
    }
  } catch (const orbit::InputError& e) {
    require(std::string(e.what()).rfind("fuzz.script:", 0) == 0, "a script error that does not name the script");
  }
  return 0;
}
