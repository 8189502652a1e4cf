// The viewer's choice of what to draw (viewer/frame_quality.hpp): nothing while the view stays,
// cheap frames while it changes, the full-quality frame right after it settles.

#include <gtest/gtest.h>

#include "viewer/frame_quality.hpp"

namespace frame_quality_test {

using orbit::viewer::FrameDraw;
using orbit::viewer::FrameQuality;
using orbit::viewer::ShownState;

ShownState at(double x) {
  ShownState s;
  s.pose.position = orbit::math::Vec3(x, 0.0, 5.0);
  s.extent = {640, 480};
  return s;
}

TEST(FrameQuality, CheapWhileMovingFullOnceSettledNothingWhileIdle) {
  FrameQuality q(true);
  EXPECT_EQ(q.next(at(0), false), FrameDraw::Full);  // the first frame: nothing moved yet
  EXPECT_EQ(q.next(at(0), false), FrameDraw::Nothing);
  EXPECT_EQ(q.next(at(0), false), FrameDraw::Nothing);
  EXPECT_EQ(q.next(at(0), true), FrameDraw::Full);  // an expose, or a script's frame
  for (double x : {0.1, 0.2, 0.3}) EXPECT_EQ(q.next(at(x), false), FrameDraw::Cheap) << x;  // a drag
  EXPECT_EQ(q.next(at(0.3), false), FrameDraw::Full);  // settled: full quality, one frame later
  EXPECT_EQ(q.next(at(0.3), false), FrameDraw::Nothing);
  ShownState resized = at(0.3);
  resized.extent = {800, 600};
  EXPECT_EQ(q.next(resized, false), FrameDraw::Cheap);  // a resize moves the view too
  EXPECT_EQ(q.next(resized, true), FrameDraw::Full);
  ShownState readoutOff = resized;
  readoutOff.readout = false;
  EXPECT_EQ(q.next(readoutOff, false), FrameDraw::Full);  // drawn again, but nothing moved
  EXPECT_EQ(q.next(readoutOff, false), FrameDraw::Nothing);
  ShownState later = readoutOff;
  later.sceneTime = 0.5;  // playback
  EXPECT_EQ(q.next(later, false), FrameDraw::Cheap);
  EXPECT_EQ(q.next(later, true), FrameDraw::Full);  // a new swapchain of the same size: drawn again
}

TEST(FrameQuality, WithoutACheaperRendererEveryChangeIsFull) {
  FrameQuality q(false);
  EXPECT_EQ(q.next(at(0), false), FrameDraw::Full);
  EXPECT_EQ(q.next(at(1), false), FrameDraw::Full);  // moved, but there is nothing cheaper
  EXPECT_EQ(q.next(at(1), false), FrameDraw::Nothing);
  EXPECT_EQ(q.next(at(1), true), FrameDraw::Full);
}

}  // namespace frame_quality_test
