#pragma once
// `orbit view --script FILE`: input replayed from a file, one command a line, through the same
// ViewerInput functions as real input, so every interaction can be tested without a person.
//   drag X0 Y0 X1 Y1 [left|right|middle] [steps N] [shift]   press at (X0, Y0), move to (X1, Y1)
//                                                             in N equal steps (default 10), one
//                                                             frame each, release
//   scroll DY                                                 DY notches (positive zooms in)
//   key NAME                                                  t f r space e h p escape q 1-9, with
//                                                             ctrl+ or shift+ in front if wanted
//   wait FRAMES                                               draw FRAMES frames
//   screenshot PATH                                           the rendered view, as `P` writes it
//   quit
// Blank lines are skipped and # starts a comment (so a screenshot PATH can hold neither a space
// nor a #). Positions are framebuffer pixels, x right, y down (on X11 the same as window
// coordinates), at most 1000000 in size. While a script runs, each frame advances time by exactly 1/30 s, so that
// fly-through playback and fly-to transitions land on known times.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "viewer/viewer_input.hpp"

namespace orbit::viewer {

inline constexpr double kScriptFrameSeconds = 1.0 / 30.0;

struct ScriptCommand {
  enum class Kind { Drag, Scroll, Key, Wait, Screenshot, Quit };
  Kind kind = Kind::Wait;
  std::size_t line = 0;  ///< 1-based, for messages
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  MouseButton button = MouseButton::Left;
  std::size_t steps = 10;
  Modifiers modifiers;
  double amount = 0.0;     ///< scroll
  Key key = Key::Escape;   ///< key
  std::size_t frames = 0;  ///< wait
  std::string path;        ///< screenshot
};

/// Parses a script; `name` goes in front of every error: "NAME:LINE: what is wrong" (InputError).
std::vector<ScriptCommand> parseScript(const std::string& text, const std::string& name);
/// Reads and parses the file. Throws InputError when it cannot be read or has a bad line.
std::vector<ScriptCommand> loadScript(const std::string& path);

/// Plays a script one frame at a time.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::vector<ScriptCommand> commands) : commands_(std::move(commands)) {}

  /// Runs commands until one that takes a frame (a drag step, a wait frame) has taken it, or
  /// the script ends (which quits, as `quit` does). `screenshot` writes the current view.
  void step(ViewerInput& input, const std::function<void(const std::string&)>& screenshot);
  bool finished() const { return next_ >= commands_.size(); }

 private:
  std::vector<ScriptCommand> commands_;
  std::size_t next_ = 0;
  std::size_t progress_ = 0;  ///< frames done of the current drag or wait
};

}  // namespace orbit::viewer
