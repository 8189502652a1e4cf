#include "viewer/frame_quality.hpp"

namespace orbit::viewer {

bool ShownState::sameView(const ShownState& o) const {
  return pose.position == o.pose.position && pose.orientation == o.pose.orientation && sceneTime == o.sceneTime &&
         extent.width == o.extent.width && extent.height == o.extent.height;
}

bool ShownState::operator==(const ShownState& o) const {
  return sameView(o) && readout == o.readout && turntable == o.turntable && playing == o.playing &&
         sequence == o.sequence && shown == o.shown;
}

FrameDraw FrameQuality::next(const ShownState& next, bool mustDraw) {
  const bool changed = !shown_ || !(*shown_ == next);
  const bool moved = shown_ && !shown_->sameView(next);  // the first frame moves nothing
  shown_ = next;
  if (moved && cheapAvailable_) {
    lastCheap_ = true;
    return FrameDraw::Cheap;
  }
  if (changed || lastCheap_ || mustDraw) {
    lastCheap_ = false;
    return FrameDraw::Full;
  }
  return FrameDraw::Nothing;
}

}  // namespace orbit::viewer
