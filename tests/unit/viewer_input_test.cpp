// The viewer's input handling, scripts and readout without a window: each binding does what
// ViewerInput's header says, through the camera library; scripts parse, name bad lines and play
// one frame per drag step or wait; the readout warns near gimbal lock and not elsewhere.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "base/error.hpp"
#include "camera/camera_geometry.hpp"
#include "math/quaternion.hpp"
#include "viewer/readout.hpp"
#include "viewer/view_script.hpp"
#include "viewer/viewer_input.hpp"

namespace orbit::viewer {
namespace viewer_input_test {

using math::Quat;
using math::Vec3;

const camera::Viewport kViewport{400.0, 300.0};

ViewerSettings settings(bool withPath = true) {
  ViewerSettings s;
  s.home = camera::Bookmark{{0.0, 0.0, 0.0}, 5.0, camera::orbitOrientation(0.5, 0.3)};
  s.center = {1.0, 2.0, 3.0};
  s.radius = 2.0;
  if (withPath) {
    s.flythrough = camera::FlythroughPath({camera::Keyframe{0.0, {0, 0, 5}, Quat(1, 0, 0, 0)},
                                           camera::Keyframe{2.0, {5, 0, 0}, camera::orbitOrientation(1.5, 0.0)}});
  }
  return s;
}

void drag(ViewerInput& in, double x0, double y0, double x1, double y1, MouseButton b = MouseButton::Left,
          Modifiers m = {}) {
  in.cursorMoved(x0, y0);
  in.mouseButton(b, true, m);
  for (int i = 1; i <= 5; ++i) in.cursorMoved(x0 + (x1 - x0) * i / 5.0, y0 + (y1 - y0) * i / 5.0);
  in.mouseButton(b, false, m);
}

double angle(const Quat& a, const Quat& b) { return math::angleBetween(a, b); }

TEST(ViewerInput, LeftDragIsTheArcballRule) {
  ViewerInput in(kViewport, settings());
  drag(in, 200, 150, 300, 150);
  // Ball radius 150: p1 = (100/150, 0, sqrt(1 - (2/3)²)); q = (p0·p1, p0×p1); C' = C0 · q*.
  const double x = 100.0 / 150.0, z = std::sqrt(1.0 - x * x);
  const Quat q(z, 0.0, x, 0.0);  // (0,0,1) × (x,0,z) = (0, x, 0)
  EXPECT_LT(angle(in.pose().orientation, settings().home.orientation * glm::conjugate(q)), 1e-12);
  EXPECT_NEAR(glm::length(in.controller().bookmark().target), 0.0, 1e-15);
}

TEST(ViewerInput, ShiftDragTurnsAboutOneCameraAxis) {
  ViewerInput in(kViewport, settings());
  const Quat c0 = in.pose().orientation;
  drag(in, 210, 140, 320, 190, MouseButton::Left, Modifiers{true, false});
  const Quat turn = math::multiply(math::conjugate(c0), in.pose().orientation);  // in camera space
  const Vec3 axis = glm::normalize(Vec3(turn.x, turn.y, turn.z));
  const double best = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  EXPECT_NEAR(best, 1.0, 1e-12) << "axis " << axis.x << " " << axis.y << " " << axis.z;
}

TEST(ViewerInput, RightAndMiddleDragsPanWithoutTurning) {
  for (MouseButton b : {MouseButton::Right, MouseButton::Middle}) {
    ViewerInput in(kViewport, settings());
    const Quat c0 = in.pose().orientation;
    drag(in, 100, 100, 150, 80, b);
    EXPECT_LT(angle(in.pose().orientation, c0), 1e-15);
    EXPECT_GT(glm::length(in.controller().bookmark().target), 0.01);
  }
}

TEST(ViewerInput, ScrollZoomsAndTTogglesTheTurntable) {
  ViewerInput in(kViewport, settings());
  in.scroll(2.0);
  EXPECT_NEAR(in.controller().bookmark().distance, 5.0 * std::exp(-0.2), 1e-12);
  EXPECT_EQ(in.controller().mode(), camera::OrbitMode::Free);
  in.key(Key::T, {});
  EXPECT_EQ(in.controller().mode(), camera::OrbitMode::Turntable);
  in.key(Key::T, {});
  EXPECT_EQ(in.controller().mode(), camera::OrbitMode::Free);
}

TEST(ViewerInput, FramesAllAndFliesToBookmarksSmoothly) {
  ViewerSettings s = settings();
  ViewerInput in(kViewport, s);
  in.key(Key::Digit3, Modifiers{false, true});  // save the start in slot 3
  in.key(Key::F, {});
  in.advance(s.flyToSeconds / 2);
  const camera::Bookmark halfway = in.controller().bookmark();
  EXPECT_GT(glm::length(halfway.target), 0.1);
  EXPECT_LT(glm::length(halfway.target - s.center), glm::length(s.center) - 0.1);
  in.advance(s.flyToSeconds);
  EXPECT_NEAR(glm::length(in.controller().bookmark().target - s.center), 0.0, 1e-12);
  EXPECT_NEAR(in.controller().bookmark().distance, camera::fitDistance(2.0, s.orbit.fovY, 400.0 / 300.0), 1e-12);
  in.key(Key::Digit3, {});  // fly back
  in.advance(s.flyToSeconds * 2);
  EXPECT_NEAR(glm::length(in.controller().bookmark().target - s.home.target), 0.0, 1e-12);
  EXPECT_LT(angle(in.pose().orientation, s.home.orientation), 1e-12);
  in.key(Key::Digit4, {});  // an empty slot does nothing
  in.advance(1.0);
  EXPECT_LT(angle(in.pose().orientation, s.home.orientation), 1e-12);
}

TEST(ViewerInput, ResetReturnsHome) {
  ViewerInput in(kViewport, settings());
  drag(in, 200, 150, 100, 50);
  in.scroll(-3.0);
  in.key(Key::R, {});
  EXPECT_LT(angle(in.pose().orientation, settings().home.orientation), 1e-12);
  EXPECT_DOUBLE_EQ(in.controller().bookmark().distance, 5.0);
}

TEST(ViewerInput, SpacePlaysAndPausesTheFlythroughAndInputTakesOver) {
  ViewerInput in(kViewport, settings());
  in.key(Key::Space, {});
  EXPECT_TRUE(in.playing());
  in.advance(0.5);
  EXPECT_DOUBLE_EQ(in.sceneTime(), 0.5);
  const camera::Pose atHalf = settings().flythrough->at(0.5);
  EXPECT_LT(angle(in.pose().orientation, atHalf.orientation), 1e-15);
  EXPECT_EQ(in.pose().position, atHalf.position);
  in.key(Key::Space, {});  // pause: time and camera hold
  in.advance(1.0);
  EXPECT_FALSE(in.playing());
  EXPECT_DOUBLE_EQ(in.sceneTime(), 0.5);
  in.key(Key::Space, {});  // resume
  in.advance(5.0);         // past the end: stops on the last key
  EXPECT_FALSE(in.playing());
  EXPECT_DOUBLE_EQ(in.sceneTime(), 2.0);
  // A drag hands the camera to the orbit controller, from where the path left it.
  const Quat end = in.pose().orientation;
  in.cursorMoved(200, 150);
  in.mouseButton(MouseButton::Left, true, {});
  EXPECT_EQ(in.sceneTime(), 0.0);
  EXPECT_LT(angle(in.pose().orientation, end), 1e-12);
  in.mouseButton(MouseButton::Left, false, {});
  // Ctrl+digit while on the path saves the view on screen: the path's.
  ViewerInput saving(kViewport, settings());
  saving.key(Key::Space, {});
  saving.advance(1.0);
  const Quat onPath = saving.pose().orientation;
  saving.key(Key::Digit2, Modifiers{false, true});
  saving.key(Key::R, {});
  saving.key(Key::Digit2, {});
  saving.advance(10.0);
  EXPECT_LT(angle(saving.pose().orientation, onPath), 1e-12);
  // Without a fly-through, Space does nothing.
  ViewerInput none(kViewport, settings(false));
  none.key(Key::Space, {});
  EXPECT_FALSE(none.playing());
}

TEST(ViewerInput, ReadoutScreenshotAndQuitKeys) {
  ViewerInput in(kViewport, settings());
  const std::string first = in.eulerSequence().name();
  in.key(Key::E, {});
  EXPECT_NE(in.eulerSequence().name(), first);
  for (std::size_t i = 1; i < math::allEulerSequences().size(); ++i) in.key(Key::E, {});
  EXPECT_EQ(in.eulerSequence().name(), first);  // all 24, then round again
  EXPECT_TRUE(in.readoutVisible());
  in.key(Key::H, {});
  EXPECT_FALSE(in.readoutVisible());
  EXPECT_FALSE(in.takeScreenshotRequest());
  in.key(Key::P, {});
  EXPECT_TRUE(in.takeScreenshotRequest());
  EXPECT_FALSE(in.takeScreenshotRequest());  // once
  EXPECT_FALSE(in.quitRequested());
  in.key(Key::Escape, {});
  EXPECT_TRUE(in.quitRequested());
  ViewerInput q(kViewport, settings());
  q.key(Key::Q, {});
  EXPECT_TRUE(q.quitRequested());
}

TEST(KeyNames, MapToKeys) {
  EXPECT_EQ(keyFromName("space"), Key::Space);
  EXPECT_EQ(keyFromName("Esc"), Key::Escape);
  EXPECT_EQ(keyFromName("7"), Key::Digit7);
  EXPECT_EQ(keyFromName("T"), Key::T);
  EXPECT_FALSE(keyFromName("0").has_value());
  EXPECT_FALSE(keyFromName("f1").has_value());
}

TEST(ViewScript, ParsesEveryCommand) {
  const auto c = parseScript(
      "# comment\n\ndrag 1 2 3.5 4 right steps 3 shift  # a trailing comment\nscroll -2\nkey ctrl+4\nwait 7\n"
      "screenshot out/b.png\nquit\n",
      "s");
  ASSERT_EQ(c.size(), 6u);
  EXPECT_EQ(c[0].kind, ScriptCommand::Kind::Drag);
  EXPECT_EQ(c[0].line, 3u);
  EXPECT_EQ(c[0].x1, 3.5);
  EXPECT_EQ(c[0].button, MouseButton::Right);
  EXPECT_EQ(c[0].steps, 3u);
  EXPECT_TRUE(c[0].modifiers.shift);
  EXPECT_EQ(c[1].amount, -2.0);
  EXPECT_EQ(c[2].key, Key::Digit4);
  EXPECT_TRUE(c[2].modifiers.control);
  EXPECT_EQ(c[3].frames, 7u);
  EXPECT_EQ(c[4].path, "out/b.png");
  EXPECT_EQ(c[5].kind, ScriptCommand::Kind::Quit);
  EXPECT_THROW(parseScript("screenshot a b.png\n", "s"), InputError);  // a path with a space is two words
}

TEST(ViewScript, ErrorsNameTheFileAndLine) {
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {"wait 1\nfly 2\n", "s.txt:2: unknown command 'fly'"},
           {"drag 1 2 3 4 sideways\n", "s.txt:1: unexpected 'sideways' in a drag"},
           {"\n\nwait 1.5\n", "s.txt:3: FRAMES must be a whole number"},
           {"key\n", "s.txt:1: expected 'key NAME'"},
           {"quit now\n", "s.txt:1: expected 'quit'"},
           {"scroll nan\n", "s.txt:1:"},
           {"drag 1e308 10 20 30\n", "s.txt:1: X0 '1e308' is not a pixel position"},
       }) {
    try {
      parseScript(text, "s.txt");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

TEST(ViewScript, PlaysOneFramePerDragStepOrWaitAndQuitsAtTheEnd) {
  ViewerInput in(kViewport, settings());
  std::vector<std::string> shots;
  ScriptPlayer player(parseScript("drag 200 150 300 150 steps 4\nscreenshot x.png\nwait 2\nkey h\n", "s"));
  const auto shoot = [&](const std::string& p) { shots.push_back(p); };
  int frames = 0;
  while (!in.quitRequested()) {
    player.step(in, shoot);
    if (!in.quitRequested()) ++frames;
  }
  EXPECT_EQ(frames, 4 + 2);  // four drag steps, two waits; the rest takes no frame
  EXPECT_EQ(shots, std::vector<std::string>{"x.png"});
  EXPECT_FALSE(in.readoutVisible());
  EXPECT_GT(angle(in.pose().orientation, settings().home.orientation), 0.1);
}

TEST(Readout, ShowsEveryFormAndWarnsOnlyNearGimbalLock) {
  ReadoutState s;
  s.sequence = math::EulerSequence::parse("XYZ");
  const double pi = math::kPi;
  s.orientation = math::toQuat(math::EulerAngles{s.sequence, {0.3, 88.0 * pi / 180.0, 0.2}});
  std::string text;
  for (const std::string& l : readoutLines(s)) text += l + "\n";
  EXPECT_NE(text.find("quat w x y z"), std::string::npos);
  EXPECT_NE(text.find("axis/angle"), std::string::npos);
  EXPECT_NE(text.find("euler XYZ"), std::string::npos);
  EXPECT_NE(text.find("+88.00"), std::string::npos) << text;
  EXPECT_NE(text.find("gimbal lock"), std::string::npos) << text;
  s.orientation = math::toQuat(math::EulerAngles{s.sequence, {0.3, 45.0 * pi / 180.0, 0.2}});
  text.clear();
  for (const std::string& l : readoutLines(s)) text += l + "\n";
  EXPECT_EQ(text.find("gimbal lock"), std::string::npos) << text;
  // Proper Euler sequences lock at 0° and 180° of their middle angle.
  const math::EulerSequence zxz = math::EulerSequence::parse("ZXZ");
  EXPECT_TRUE(nearGimbalLock(math::toQuat(math::EulerAngles{zxz, {0.3, 2.0 * pi / 180.0, 0.2}}), zxz, 5.0));
  EXPECT_TRUE(nearGimbalLock(math::toQuat(math::EulerAngles{zxz, {0.3, 177.0 * pi / 180.0, 0.2}}), zxz, 5.0));
  EXPECT_FALSE(nearGimbalLock(math::toQuat(math::EulerAngles{zxz, {0.3, 90.0 * pi / 180.0, 0.2}}), zxz, 5.0));
}

}  // namespace viewer_input_test
}  // namespace orbit::viewer
