#include "viewer/viewer_input.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include "math/quaternion.hpp"

namespace orbit::viewer {
namespace {

/// Ease in and out, so a fly-to starts and stops gently: 3s² - 2s³.
double smoothstep(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

std::optional<std::size_t> digit(Key key) {
  if (key < Key::Digit1) return std::nullopt;
  return static_cast<std::size_t>(key) - static_cast<std::size_t>(Key::Digit1);
}

}  // namespace

std::optional<Key> keyFromName(const std::string& name) {
  std::string n;
  for (char c : name) n.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (n == "t") return Key::T;
  if (n == "f") return Key::F;
  if (n == "r") return Key::R;
  if (n == "space") return Key::Space;
  if (n == "e") return Key::E;
  if (n == "h") return Key::H;
  if (n == "p") return Key::P;
  if (n == "v") return Key::V;
  if (n == "n") return Key::N;
  if (n == "escape" || n == "esc") return Key::Escape;
  if (n == "q") return Key::Q;
  if (n.size() == 1 && n[0] >= '1' && n[0] <= '9')
    return static_cast<Key>(static_cast<int>(Key::Digit1) + (n[0] - '1'));
  return std::nullopt;
}

const char* shownName(gpu::Shown shown) {
  switch (shown) {
    case gpu::Shown::Depth:
      return "depth";
    case gpu::Shown::Normal:
      return "normals";
    case gpu::Shown::Mask:
      return "object ids";
    case gpu::Shown::Lit:
      break;
  }
  return "lit";
}

ViewerInput::ViewerInput(const camera::Viewport& viewport, ViewerSettings settings)
    : viewport_(viewport), settings_(std::move(settings)), controller_(viewport, settings_.home, settings_.orbit) {}

void ViewerInput::setViewport(const camera::Viewport& viewport) {
  viewport_ = viewport;
  controller_.setViewport(viewport);
}

void ViewerInput::mouseButton(MouseButton button, bool pressed, Modifiers modifiers) {
  if (!pressed) {
    if (dragging_ == button) {
      if (button == MouseButton::Left) controller_.grabEnd();
      dragging_.reset();
    }
    return;
  }
  if (dragging_) return;  // one drag at a time
  leavePlayback();
  flight_.reset();
  dragging_ = button;
  if (button == MouseButton::Left) {
    controller_.setConstraint(modifiers.shift ? camera::ConstraintAxes::Camera : camera::ConstraintAxes::None);
    controller_.grabBegin(cursorX_, cursorY_);
  }
}

void ViewerInput::cursorMoved(double x, double y) {
  const double dx = x - cursorX_, dy = y - cursorY_;
  cursorX_ = x;
  cursorY_ = y;
  if (!dragging_) return;
  if (*dragging_ == MouseButton::Left) {
    controller_.grabUpdate(x, y);
  } else {
    controller_.pan(dx, dy);
  }
}

void ViewerInput::scroll(double notches) {
  leavePlayback();
  flight_.reset();
  controller_.scroll(notches);
}

void ViewerInput::key(Key key, Modifiers modifiers) {
  if (const auto slot = digit(key)) {
    if (modifiers.control) {
      leavePlayback();  // the view on screen, which may be the fly-through's
      bookmarks_[*slot] = controller_.bookmark();
    } else if (bookmarks_[*slot]) {
      leavePlayback();
      startFlight(*bookmarks_[*slot]);
    }
    return;
  }
  switch (key) {
    case Key::T:
      controller_.setMode(controller_.mode() == camera::OrbitMode::Free ? camera::OrbitMode::Turntable
                                                                        : camera::OrbitMode::Free);
      break;
    case Key::F: {
      leavePlayback();
      camera::OrbitController framed = controller_;
      framed.frameAll(settings_.center, settings_.radius);
      startFlight(framed.bookmark());
      break;
    }
    case Key::R:
      leavePlayback();
      flight_.reset();
      playbackTime_.reset();
      controller_.jumpTo(settings_.home);
      break;
    case Key::Space:
      togglePlayback();
      break;
    case Key::E:
      euler_ = (euler_ + 1) % math::allEulerSequences().size();
      break;
    case Key::H:
      readout_ = !readout_;
      break;
    case Key::P:
      screenshot_ = true;
      break;
    case Key::V:
      shown_ = static_cast<gpu::Shown>((static_cast<std::uint32_t>(shown_) + 1) % 4);
      break;
    case Key::N:
      ++steps_;
      break;
    case Key::Escape:
    case Key::Q:
      quit_ = true;
      break;
    default:
      break;
  }
}

void ViewerInput::togglePlayback() {
  if (!settings_.flythrough) {  // the glTF animation, when there is one
    if (!settings_.animation) return;
    if (!animationTime_) animationTime_ = settings_.animation->first;
    animating_ = !animating_;
    return;
  }
  if (playing_) {
    playing_ = false;  // paused: the camera stays on the path until it is moved
  } else {
    flight_.reset();
    if (!playbackTime_ || *playbackTime_ >= settings_.flythrough->endTime())
      playbackTime_ = settings_.flythrough->startTime();
    playing_ = true;
  }
}

void ViewerInput::startFlight(const camera::Bookmark& to) {
  controller_.grabEnd();
  dragging_.reset();
  flight_ = Flight{controller_.bookmark(), to, 0.0};
}

void ViewerInput::leavePlayback() {
  if (!playbackTime_) return;
  playing_ = false;
  // The orbit camera takes over where the path left the camera, at its current distance.
  const camera::Pose p = settings_.flythrough->at(*playbackTime_);
  camera::Bookmark b = controller_.bookmark();
  b.orientation = p.orientation;
  b.target = p.position + p.forward() * b.distance;
  controller_.jumpTo(b);
  playbackTime_.reset();
}

void ViewerInput::advance(double seconds) {
  if (animating_) {  // in a loop: past the end, from the start again
    const auto [start, end] = *settings_.animation;
    const double t = *animationTime_ + seconds;
    animationTime_ = end > start && t > end ? start + std::fmod(t - start, end - start) : std::min(t, end);
  }
  if (playing_) {
    *playbackTime_ = std::min(*playbackTime_ + seconds, settings_.flythrough->endTime());
    if (*playbackTime_ >= settings_.flythrough->endTime()) playing_ = false;  // stays on the last frame
  }
  if (flight_) {
    flight_->elapsed += seconds;
    const double s = settings_.flyToSeconds > 0.0 ? flight_->elapsed / settings_.flyToSeconds : 1.0;
    controller_.jumpTo(camera::interpolate(flight_->from, flight_->to, smoothstep(s)));
    if (s >= 1.0) flight_.reset();
  }
}

camera::Pose ViewerInput::pose() const {
  if (playbackTime_) return settings_.flythrough->at(*playbackTime_);
  return controller_.pose();
}

const math::EulerSequence& ViewerInput::eulerSequence() const { return math::allEulerSequences()[euler_]; }

int ViewerInput::takeStepRequests() { return std::exchange(steps_, 0); }

bool ViewerInput::takeScreenshotRequest() { return std::exchange(screenshot_, false); }

}  // namespace orbit::viewer
