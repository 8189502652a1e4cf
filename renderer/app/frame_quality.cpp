#include "app/frame_quality.hpp"

namespace orbit::app {

bool ShownState::operator==(const ShownState& o) const {
  return pose.position == o.pose.position && pose.orientation == o.pose.orientation && sceneTime == o.sceneTime &&
         readout == o.readout && turntable == o.turntable && playing == o.playing && sequence == o.sequence &&
         extent.width == o.extent.width && extent.height == o.extent.height;
}

FrameDraw FrameQuality::next(const ShownState& next, bool mustDraw) {
  const bool changed = !shown_ || !(*shown_ == next);
  shown_ = next;
  if (changed && cheapAvailable_) {
    lastCheap_ = true;
    return FrameDraw::Cheap;
  }
  if (changed || lastCheap_ || mustDraw) {
    lastCheap_ = false;
    return FrameDraw::Full;
  }
  return FrameDraw::Nothing;
}

}  // namespace orbit::app
