#pragma once
// What the viewer does with input, without a window: mouse buttons, cursor motion, scroll and
// keys arrive as plain events (from GLFW callbacks in window.cpp, or from a --script file, both
// through the same functions), and the result is the camera to draw from and a few requests
// (screenshot, quit). Every camera motion goes through the camera library (camera/).
//
// Bindings: left drag = arcball (Shift: constrained to the nearest camera axis); right or
// middle drag = pan; scroll = zoom; T = turntable or arcball; F = frame all; R = reset to the
// scene's camera; Space = play or pause the scene's fly-through; 1-9 = fly to a bookmark;
// Ctrl+1-9 = save one; E = next Euler sequence in the readout; H = show or hide the readout;
// V = what the picture shows (lit, depth, normals, object ids); P = screenshot; Esc or Q = quit.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "gpu/shown.hpp"
#include "camera/flythrough_path.hpp"
#include "camera/orbit_controller.hpp"
#include "math/euler.hpp"

namespace orbit::viewer {

enum class MouseButton { Left, Right, Middle };

/// What the picture shows (gpu/shown.hpp), V cycling through them: the lit scene, then what
/// `--outputs depth`, `normal` and `mask` write (the depth as grey, the normal PNG's colours, a
/// colour an id). Its name in the readout: "lit", "depth", "normals", "object ids".
const char* shownName(gpu::Shown shown);

enum class Key {
  T,
  F,
  R,
  Space,
  E,
  H,
  P,
  V,
  N,
  Escape,
  Q,
  Digit1,
  Digit2,
  Digit3,
  Digit4,
  Digit5,
  Digit6,
  Digit7,
  Digit8,
  Digit9
};

/// "t", "space", "escape", "1" ... (any case); std::nullopt for a name that is not bound.
std::optional<Key> keyFromName(const std::string& name);

struct Modifiers {
  bool shift = false;
  bool control = false;
};

struct ViewerSettings {
  camera::Bookmark home;  ///< the scene's camera: start and R
  camera::OrbitSettings orbit;
  math::Vec3 center{0.0};  ///< the scene's bounding sphere, for F
  double radius = 1.0;
  std::optional<camera::FlythroughPath> flythrough;  ///< the scene's, for Space
  /// The scene's glTF animation span, for Space when there is no fly-through: it plays in a loop
  /// while the camera stays free.
  std::optional<std::pair<double, double>> animation;
  double flyToSeconds = 0.5;                         ///< how long a fly-to-bookmark takes
};

class ViewerInput {
 public:
  ViewerInput(const camera::Viewport& viewport, ViewerSettings settings);

  void setViewport(const camera::Viewport& viewport);
  void mouseButton(MouseButton button, bool pressed, Modifiers modifiers);
  void cursorMoved(double x, double y);
  void scroll(double notches);
  void key(Key key, Modifiers modifiers);
  /// Moves time on by `seconds`: fly-to transitions and fly-through playback.
  void advance(double seconds);

  /// The camera to draw from now.
  camera::Pose pose() const;
  /// The scene time to draw: the fly-through's time while it plays or is paused on it, else the
  /// animation's (0 until Space starts it).
  double sceneTime() const { return playbackTime_ ? *playbackTime_ : animationTime_.value_or(0.0); }
  const camera::OrbitController& controller() const { return controller_; }
  bool playing() const { return playing_ || animating_; }
  const math::EulerSequence& eulerSequence() const;
  bool readoutVisible() const { return readout_; }
  gpu::Shown shown() const { return shown_; }
  /// True once after P: the caller writes a screenshot.
  bool takeScreenshotRequest();
  /// How many times N was pressed since the last call: the caller runs as many registration
  /// steps (orbit view --align).
  int takeStepRequests();
  bool quitRequested() const { return quit_; }

 private:
  /// Space: plays or pauses the fly-through, or else the glTF animation.
  void togglePlayback();
  void startFlight(const camera::Bookmark& to);
  /// Leaves the fly-through where it is: the orbit controller takes over from the path's camera
  /// (any camera input does this; Space only pauses).
  void leavePlayback();

  camera::Viewport viewport_;
  ViewerSettings settings_;
  camera::OrbitController controller_;
  double cursorX_ = 0.0, cursorY_ = 0.0;
  std::optional<MouseButton> dragging_;
  std::array<std::optional<camera::Bookmark>, 9> bookmarks_{};
  struct Flight {
    camera::Bookmark from, to;
    double elapsed = 0.0;
  };
  std::optional<Flight> flight_;
  std::optional<double> playbackTime_;  ///< set while the fly-through drives the camera
  bool playing_ = false;
  std::optional<double> animationTime_;  ///< the animation's clock once Space started it
  bool animating_ = false;
  std::size_t euler_ = 0;  ///< index into math::allEulerSequences()
  bool readout_ = true;
  gpu::Shown shown_ = gpu::Shown::Lit;
  bool screenshot_ = false;
  int steps_ = 0;
  bool quit_ = false;
};

}  // namespace orbit::viewer
