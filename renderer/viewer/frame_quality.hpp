#pragma once
// What the viewer draws next: nothing while what it shows stays the same, a cheap
// frame (one sample) while the view moves (the camera, the scene's time or the window's size
// changes: a drag, a fly-to, playback, a resize), and the full-quality frame as soon as it
// settles, one frame after the last move. Other changes (the readout, its Euler sequence, the
// mode) are drawn at full quality at once: nothing moves. Pure logic: view_command.cpp gives it
// what the next frame would show.

#include <optional>

#include <vulkan/vulkan.h>

#include "camera/camera_geometry.hpp"
#include "gpu/shown.hpp"
#include "math/euler.hpp"

namespace orbit::viewer {

/// What a drawn frame shows.
struct ShownState {
  camera::Pose pose;
  double sceneTime = 0.0;
  bool readout = true, turntable = false, playing = false;
  math::EulerSequence sequence{};
  VkExtent2D extent{};
  gpu::Shown shown = gpu::Shown::Lit;  ///< what the picture shows
  bool operator==(const ShownState& o) const;
  /// The camera, the scene's time and the size are the same: nothing moved.
  bool sameView(const ShownState& o) const;
};

enum class FrameDraw { Nothing, Cheap, Full };

class FrameQuality {
 public:
  /// `cheapAvailable`: a cheaper renderer exists (the scene draws with more than one sample).
  explicit FrameQuality(bool cheapAvailable) : cheapAvailable_(cheapAvailable) {}

  /// What to draw for `next`. `mustDraw`: draw even when nothing changed (a script's frame, an
  /// expose, a new swapchain); a settled frame is then full quality.
  FrameDraw next(const ShownState& next, bool mustDraw);

 private:
  bool cheapAvailable_;
  std::optional<ShownState> shown_;
  bool lastCheap_ = false;
};

}  // namespace orbit::viewer
