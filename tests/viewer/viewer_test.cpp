// `orbit view` under a private Xvfb: a scripted arcball drag gives the picture `orbit render`
// gives for the orientation docs/design.md's arcball rule predicts (worked out here, independently of
// the camera library); the same drag as real X events (xdotool) does the same; a resize storm,
// unmapping and mapping the window and quitting in the middle of a fly-through neither crash
// nor wake the validation layer; fly-through screenshots at known times equal `orbit flythrough`
// frames; bad scripts and a missing display are one-line errors.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "golden.hpp"
#include "image/compare.hpp"
#include "image/png.hpp"
#include "orbit_process.hpp"
#include "temp_dir.hpp"
#include "xvfb.hpp"

namespace viewer_test {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::runProcess;

constexpr int kWidth = 320, kHeight = 240;
const std::string kSize = std::to_string(kWidth) + "x" + std::to_string(kHeight);

class Viewer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!orbit::testing::Xvfb::installed()) GTEST_SKIP() << "Xvfb is not installed (scripts/setup.sh installs it)";
    xvfb_ = std::make_unique<orbit::testing::Xvfb>();
    env_ = orbit::testing::kOrbitEnvironment;
    env_.push_back("DISPLAY=" + xvfb_->display());
    env_.push_back("XDG_RUNTIME_DIR=" + dir_.string());
  }

  ProcessResult orbit(std::vector<std::string> args) const {
    args.insert(args.begin(), ORBIT_EXECUTABLE);
    return runProcess(args, std::nullopt, env_);
  }

  fs::path script(const std::string& text) const { return temp_.write("script.txt", text); }

  /// `orbit render` of the default scene at the viewer's size from camera orientation `c`.
  orbit::image::Image expectedRender(const glm::dquat& c) const {
    const fs::path out = dir_ / "expected.png";
    char orientation[160];
    std::snprintf(orientation, sizeof orientation, "%.17g,%.17g,%.17g,%.17g", c.w, c.x, c.y, c.z);
    const ProcessResult r = orbit({"render", "--size", kSize, "--orientation", orientation, "-o", out.string()});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    return orbit::image::readPng(out.string());
  }

  void expectSame(const orbit::image::Image& actual, const fs::path& expectedPath, const std::string& what) const {
    const auto result = orbit::testing::checkAgainstGolden(actual, expectedPath.string(), 8, 0.005,
                                                           (fs::path(ORBIT_TEST_OUTPUT_DIR) / "viewer").string());
    EXPECT_TRUE(result.passed) << what << ": " << result.message;
  }

  orbit::testing::TempDir temp_{"orbit-viewer"};
  const fs::path& dir_ = temp_.path();
  std::unique_ptr<orbit::testing::Xvfb> xvfb_;
  std::vector<std::string> env_;
};

/// docs/design.md's arcball rule for a drag from the viewport's centre a quarter of its width to the
/// right, on the default scene's camera (azimuth 30°, elevation 20°, +Y up: C0 = Ry(30°)·Rx(-20°)):
/// ball radius min(w, h)/2, p0 = (0, 0, 1), p1 = (dx / r, 0, sqrt(1 - (dx / r)²)),
/// q = (p0·p1, p0×p1), and the camera turns to C0 · q*.
glm::dquat predictedAfterQuarterDrag() {
  const double pi = 3.14159265358979323846;
  const glm::dquat c0 =
      glm::angleAxis(30.0 * pi / 180.0, glm::dvec3(0, 1, 0)) * glm::angleAxis(-20.0 * pi / 180.0, glm::dvec3(1, 0, 0));
  const double r = std::min(kWidth, kHeight) / 2.0;
  const glm::dvec3 p0(0, 0, 1);
  const double x = (kWidth / 4.0) / r;
  const glm::dvec3 p1(x, 0, std::sqrt(1 - x * x));
  const glm::dvec3 axis = glm::cross(p0, p1);
  const glm::dquat q(glm::dot(p0, p1), axis.x, axis.y, axis.z);
  return glm::normalize(c0 * glm::conjugate(q));
}

TEST_F(Viewer, ScriptedDragGivesTheArcballRulesPicture) {
  const fs::path shot = dir_ / "drag.png";
  const std::string cx = std::to_string(kWidth / 2), cy = std::to_string(kHeight / 2);
  const std::string to = std::to_string(kWidth / 2 + kWidth / 4);
  const fs::path s = script("# a quarter-width drag to the right\nwait 2\ndrag " + cx + " " + cy + " " + to + " " + cy +
                            " steps 8\nwait 1\nscreenshot " + shot.string() + "\nquit\n");
  const ProcessResult r = orbit({"view", "--size", kSize, "--script", s.string(), "--timings"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  // Only the two --timings lines: the validation layer is on and says nothing. The drag's steps
  // were drawn cheaply (one sample), the screenshot after it at full quality (below).
  unsigned frames = 0, cheap = 0;
  double seconds = 0.0;
  ASSERT_EQ(std::sscanf(r.err.c_str(), "orbit: %u frames in %lf s (%*f frames/s), %u of them cheap", &frames, &seconds,
                        &cheap),
            3)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
  EXPECT_GE(cheap, 8u) << r.err;  // the eight drag steps (and the first frame)
  EXPECT_LT(cheap, frames) << r.err;
  EXPECT_NE(r.err.find("last frame drawn with 4 samples"), std::string::npos) << "it did not settle: " << r.err;
  const orbit::image::Image actual = orbit::image::readPng(shot.string());
  EXPECT_EQ(actual.width, unsigned(kWidth));
  expectedRender(predictedAfterQuarterDrag());
  expectSame(actual, dir_ / "expected.png", "scripted drag");
  // And the drag did turn the view: the unturned camera gives another picture.
  const ProcessResult still = orbit({"render", "--size", kSize, "-o", (dir_ / "still.png").string()});
  ASSERT_EQ(still.exitStatus, 0);
  const auto d = orbit::image::compareImages(actual, orbit::image::readPng((dir_ / "still.png").string()), 8);
  EXPECT_GT(d.differingFraction, 0.05);
}

/// Runs xdotool with `args`; returns its stdout.
std::string xdotool(const std::vector<std::string>& env, std::vector<std::string> args) {
  args.insert(args.begin(), "/usr/bin/xdotool");
  const ProcessResult r = runProcess(args, std::nullopt, env);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  return r.out;
}

/// Q to the viewer's window. The viewer closes the window on the key's press, so xdotool's
/// release then meets no window (BadWindow, exit 1) whenever the viewer is quick: its status is
/// not the viewer's, and the caller checks the viewer's exit instead.
void pressQ(const std::vector<std::string>& env, const std::string& window) {
  runProcess({"/usr/bin/xdotool", "key", "--window", window, "q"}, std::nullopt, env);
}

/// Waits up to `seconds` for the process to exit; returns its exit status (-1: killed by us).
int waitForExit(pid_t pid, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

TEST_F(Viewer, RealXEventsDragTheSameWay) {
  if (!fs::exists("/usr/bin/xdotool")) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
  // P writes orbit-view-0001.png into the working directory: run the viewer in ours.
  const std::string command = "cd '" + dir_.string() + "' && exec '" + ORBIT_EXECUTABLE + "' view --size " + kSize +
                              " 2> '" + (dir_ / "stderr.txt").string() + "'";
  const pid_t pid = orbit::testing::spawnInBackground({"/bin/sh", "-c", command}, env_);
  const std::string id = xdotool(env_, {"search", "--sync", "--onlyvisible", "--name", "orbit view"});
  const std::string window = id.substr(0, id.find('\n'));
  ASSERT_FALSE(window.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // first frames drawn
  xdotool(env_, {"windowfocus", window});
  xdotool(env_, {"mousemove", "--window", window, std::to_string(kWidth / 2), std::to_string(kHeight / 2)});
  xdotool(env_, {"mousedown", "1"});
  for (int step = 1; step <= 8; ++step)
    xdotool(env_, {"mousemove", "--window", window, std::to_string(kWidth / 2 + kWidth / 4 * step / 8),
                   std::to_string(kHeight / 2)});
  xdotool(env_, {"mouseup", "1"});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  xdotool(env_, {"key", "--window", window, "p"});
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  pressQ(env_, window);
  ASSERT_EQ(waitForExit(pid, 30.0), 0) << orbit::testing::readFile(dir_ / "stderr.txt");
  EXPECT_EQ(orbit::testing::readFile(dir_ / "stderr.txt"), "");
  ASSERT_TRUE(fs::exists(dir_ / "orbit-view-0001.png"));
  expectedRender(predictedAfterQuarterDrag());
  expectSame(orbit::image::readPng((dir_ / "orbit-view-0001.png").string()), dir_ / "expected.png", "xdotool drag");
}

TEST_F(Viewer, SurvivesAResizeStormUnmappingAndQuittingMidFlythrough) {
  if (!fs::exists("/usr/bin/xdotool")) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
  const std::string command = "exec '" + std::string(ORBIT_EXECUTABLE) + "' view --size " + kSize + " 2> '" +
                              (dir_ / "stderr.txt").string() + "'";
  const pid_t pid = orbit::testing::spawnInBackground({"/bin/sh", "-c", command}, env_);
  const std::string id = xdotool(env_, {"search", "--sync", "--onlyvisible", "--name", "orbit view"});
  const std::string window = id.substr(0, id.find('\n'));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  xdotool(env_, {"windowfocus", window});
  xdotool(env_, {"key", "--window", window, "space"});  // the default scene's 6 s fly-through
  for (int i = 0; i < 50; ++i)
    xdotool(env_, {"windowsize", window, std::to_string(120 + (i * 37) % 500), std::to_string(90 + (i * 53) % 400)});
  xdotool(env_, {"windowunmap", window});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  xdotool(env_, {"windowmap", window});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  pressQ(env_, window);
  EXPECT_EQ(waitForExit(pid, 30.0), 0) << orbit::testing::readFile(dir_ / "stderr.txt");
  EXPECT_EQ(orbit::testing::readFile(dir_ / "stderr.txt"), "");
}

TEST_F(Viewer, AnIdleWindowDrawsNothing) {
  // Issue 13: draw only when something changed. Shown, left alone for 2 s, then quit:
  // --timings counts the frames drawn, and the one shown was the full-quality frame. The
  // viewer's clock starts with its loop, after the renderers are set up, which the window's
  // appearance precedes (0.65 s of it once under the sanitizers): at least 1 s of the loop is
  // asked for, so that the frame count covers a real idle stretch.
  if (!fs::exists("/usr/bin/xdotool")) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
  const fs::path err = dir_ / "stderr.txt";
  const std::string command =
      "exec '" + std::string(ORBIT_EXECUTABLE) + "' view --timings --size " + kSize + " 2> '" + err.string() + "'";
  const pid_t pid = orbit::testing::spawnInBackground({"/bin/sh", "-c", command}, env_);
  const std::string id = xdotool(env_, {"search", "--sync", "--onlyvisible", "--name", "orbit view"});
  const std::string window = id.substr(0, id.find('\n'));
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  pressQ(env_, window);
  ASSERT_EQ(waitForExit(pid, 30.0), 0) << orbit::testing::readFile(err);
  const std::string text = orbit::testing::readFile(err);
  unsigned frames = 0;
  double seconds = 0.0;
  ASSERT_EQ(std::sscanf(text.c_str(), "orbit: %u frames in %lf s", &frames, &seconds), 2) << text;
  EXPECT_GE(seconds, 1.0) << text;
  EXPECT_GE(frames, 1u) << text;
  EXPECT_LE(frames, 3u) << "an idle window kept drawing: " << text;  // the first frame, and an expose or two
  EXPECT_NE(text.find("last frame drawn with 4 samples"), std::string::npos) << text;
}

TEST_F(Viewer, SigintAndSigtermCloseTheViewerWithOneLine) {
  if (!fs::exists("/usr/bin/xdotool")) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh installs it)";
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path err = dir_ / "stderr.txt";
    const std::string command =
        "exec '" + std::string(ORBIT_EXECUTABLE) + "' view --size " + kSize + " 2> '" + err.string() + "'";
    const pid_t pid = orbit::testing::spawnInBackground({"/bin/sh", "-c", command}, env_);
    xdotool(env_, {"search", "--sync", "--onlyvisible", "--name", "orbit view"});
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // drawing
    kill(pid, sig);
    EXPECT_EQ(waitForExit(pid, 30.0), 128 + sig) << orbit::testing::readFile(err);
    EXPECT_EQ(orbit::testing::readFile(err),
              std::string("orbit: interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + "; the viewer closed\n");
  }
}

TEST_F(Viewer, FlythroughScreenshotsEqualOrbitFlythroughFrames) {
  const fs::path a = dir_ / "t0.5.png", b = dir_ / "t1.png";
  // Each frame of a script is 1/30 s: after 15 and 30 frames the fly-through is at 0.5 and 1 s.
  const fs::path s = script("key space\nwait 15\nscreenshot " + a.string() + "\nwait 15\nscreenshot " + b.string() +
                            "\nwait 5\nquit\n");
  const ProcessResult r = orbit({"view", "--size", kSize, "--script", s.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const fs::path frames = dir_ / "frames";
  const ProcessResult f = orbit({"flythrough", "--size", kSize, "--fps", "30", "-o", frames.string(), "--frames-range",
                                 "15:31", "--poses", "none", "-q"});
  ASSERT_EQ(f.exitStatus, 0) << f.err;
  expectSame(orbit::image::readPng(a.string()), frames / "frame_0015.png", "t = 0.5 s");
  expectSame(orbit::image::readPng(b.string()), frames / "frame_0030.png", "t = 1 s");
  // The two moments differ: the camera did move along the path.
  const auto d = orbit::image::compareImages(orbit::image::readPng(a.string()), orbit::image::readPng(b.string()), 8);
  EXPECT_GT(d.differingFraction, 0.05);
}

TEST_F(Viewer, TheVKeyShowsTheNormalsAndIdsThatRenderWrites) {
  // V: lit, depth, normals, object ids, lit again. The normals view holds the normal PNG's
  // colours and the ids view one colour an id, everywhere inside a surface (at edges the
  // viewer's 4x MSAA blends, where the written maps never do).
  const fs::path depth = dir_ / "depth.png", normals = dir_ / "normals.png", ids = dir_ / "ids.png",
                 lit = dir_ / "lit.png";
  const fs::path s = script("key v\nscreenshot " + depth.string() + "\nkey v\nscreenshot " + normals.string() +
                            "\nkey v\nscreenshot " + ids.string() + "\nkey v\nscreenshot " + lit.string() + "\n");
  const ProcessResult r = orbit({"view", "--size", kSize, "--script", s.string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const fs::path out = dir_ / "out.png";
  const ProcessResult w = orbit({"render", "--size", kSize, "--outputs", "normal,mask", "-o", out.string()});
  ASSERT_EQ(w.exitStatus, 0) << w.err;
  const orbit::image::Image written = orbit::image::readPng((dir_ / "out.normal.png").string());
  const orbit::image::Gray16Image mask = orbit::image::readGray16Png((dir_ / "out.mask.png").string());
  const orbit::image::Image shownNormals = orbit::image::readPng(normals.string());
  const orbit::image::Image shownIds = orbit::image::readPng(ids.string());
  const auto id = [&](int x, int y) { return mask.values[std::size_t(y) * kWidth + x]; };
  std::map<int, std::array<std::uint8_t, 3>> colorOf;
  std::size_t inside = 0, worst = 0;
  for (int y = 1; y + 1 < kHeight; ++y)
    for (int x = 1; x + 1 < kWidth; ++x) {
      // Inside an object: the same id all around. Smooth: no crease of one object's surface (the
      // teapot's lid) either, the written normals of the neighbours within 8 levels of the pixel's.
      bool sameId = true, smooth = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          sameId = sameId && id(x + dx, y + dy) == id(x, y);
          for (int c = 0; c < 3; ++c)
            smooth = smooth && std::abs(int(written.pixel(x + dx, y + dy)[c]) - int(written.pixel(x, y)[c])) <= 8;
        }
      if (!sameId) continue;
      if (smooth) {
        ++inside;
        const std::uint8_t* a = shownNormals.pixel(x, y);
        const std::uint8_t* b = written.pixel(x, y);
        for (int c = 0; c < 3; ++c) worst = std::max<std::size_t>(worst, std::abs(int(a[c]) - int(b[c])));
      }
      const std::uint8_t* p = shownIds.pixel(x, y);
      const std::array<std::uint8_t, 3> rgb{p[0], p[1], p[2]};
      const auto [it, added] = colorOf.try_emplace(id(x, y), rgb);
      EXPECT_EQ(it->second, rgb) << "id " << id(x, y) << " has one colour, at (" << x << ", " << y << ")";
      if (!added) continue;
      for (const auto& [other, color] : colorOf)
        if (other != id(x, y)) {
          EXPECT_NE(color, rgb) << "ids " << other << " and " << id(x, y);
        }
    }
  EXPECT_GT(inside, std::size_t(kWidth * kHeight / 2));
  EXPECT_LE(worst, 1u) << "the normals view against the written normal PNG";
  EXPECT_EQ(colorOf.size(), 5u) << "the background and the default scene's four meshes";
  // Depth is grey; the fourth V press is back to the lit picture, as `orbit render` draws it.
  const orbit::image::Image shownDepth = orbit::image::readPng(depth.string());
  const std::uint8_t* g = shownDepth.pixel(kWidth / 2, kHeight / 2);
  EXPECT_TRUE(g[0] == g[1] && g[1] == g[2]);
  expectSame(orbit::image::readPng(lit.string()), out, "lit after four presses");
}

TEST_F(Viewer, AlignStepsIcpWithNUntilTheSourceLiesOnTheTarget) {
  // --align SOURCE TARGET: the target (a lopsided octahedron the test writes, grey) and the
  // source (the same mesh turned 20° and moved, orange). Each N is one ICP iteration: the pictures change while it runs and stop changing once it has
  // converged, and by then the source covers the target (the two silhouettes are one).
  std::string target = "# a lopsided octahedron\n", source = "# the same, moved\n";
  const glm::dvec3 v[6] = {{1.2, 0, 0}, {-0.8, 0, 0}, {0, 1.5, 0.3}, {0, -0.6, 0}, {0, 0, 0.9}, {0, 0, -1.1}};
  const glm::dquat turn = glm::angleAxis(0.35, glm::normalize(glm::dvec3(1, 2, 0.5)));
  char line[128];
  for (const glm::dvec3& p : v) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    target += line;
    const glm::dvec3 q = turn * p + glm::dvec3(0.3, -0.1, 0.2);
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", q.x, q.y, q.z);
    source += line;
  }
  const std::string faces = "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n";
  temp_.write("target.obj", target + faces);
  temp_.write("source.obj", source + faces);
  // A script runs its keys and screenshots up to the next wait in one frame: a wait after the
  // keys lets the frame's steps happen before the screenshot.
  std::string text = "screenshot " + (dir_ / "start.png").string() + "\n";
  for (int k = 0; k < 40; ++k) text += "key n\n";
  text += "wait 1\nscreenshot " + (dir_ / "forty.png").string() + "\n";
  for (int k = 0; k < 20; ++k) text += "key n\n";
  text += "wait 1\nscreenshot " + (dir_ / "sixty.png").string() + "\nquit\n";
  const ProcessResult r = orbit({"view", "--align", (dir_ / "source.obj").string(), (dir_ / "target.obj").string(),
                                 "--size", kSize, "--script", script(text).string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const orbit::image::Image start = orbit::image::readPng((dir_ / "start.png").string());
  const orbit::image::Image forty = orbit::image::readPng((dir_ / "forty.png").string());
  const orbit::image::Image sixty = orbit::image::readPng((dir_ / "sixty.png").string());
  EXPECT_NE(start, forty);
  EXPECT_EQ(forty, sixty) << "ICP still moved the source after 40 iterations";
  // Pixels that are not the background, and of those the orange ones (red well above blue).
  const auto count = [](const orbit::image::Image& im, bool orangeOnly) {
    std::size_t n = 0;
    const std::uint8_t* bg = im.pixel(0, 0);
    for (std::uint32_t y = 0; y < im.height; ++y)
      for (std::uint32_t x = 0; x < im.width; ++x) {
        const std::uint8_t* p = im.pixel(x, y);
        const bool background = p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2];
        if (!background && (!orangeOnly || p[0] > p[2] + 60)) ++n;
      }
    return n;
  };
  // Apart, the two shapes cover more of the picture than together.
  EXPECT_LT(count(forty, false), count(start, false) * 9 / 10);
  EXPECT_GT(count(forty, true), 0u);  // the source is still drawn (it z-fights with the target)
  // Bad use: SCENE with --align, a file that is not an OBJ.
  const ProcessResult both = orbit({"view", "scene.json", "--align", "a.obj", "b.obj"});
  EXPECT_EQ(both.exitStatus, 2);
  EXPECT_NE(both.err.find("--align SOURCE TARGET makes the scene: leave out SCENE"), std::string::npos) << both.err;
  const ProcessResult points = orbit({"view", "--align", "a.xyz", (dir_ / "target.obj").string()});
  EXPECT_EQ(points.exitStatus, 2);
  EXPECT_NE(points.err.find("--align 'a.xyz': the viewer shows OBJ meshes (.obj)"), std::string::npos) << points.err;
  const ProcessResult method = orbit({"view", "--align", "a.obj", "b.obj", "--align-method", "icp-sphere"});
  EXPECT_EQ(method.exitStatus, 2);
  EXPECT_NE(method.err.find("--align-method 'icp-sphere': expected icp or icp-plane"), std::string::npos)
      << method.err;
}

TEST_F(Viewer, BadScriptLinesAreNamedBeforeAnyWindowOpens) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"wait 1\n\njump 3\n", ":3: unknown command 'jump'"},
      {"drag 1 2 3\n", ":1: expected 'drag X0 Y0 X1 Y1"},
      {"drag 1 2 3 4 steps 0\n", ":1: steps must be a whole number"},
      {"# fine\nkey f13\n", ":2: unknown key 'f13'"},
      {"scroll many\n", ":1: DY"},
      {"wait -1\n", ":1: FRAMES"},
  };
  std::vector<std::string> noDisplay = orbit::testing::kOrbitEnvironment;
  noDisplay.push_back("DISPLAY=");
  for (const auto& [text, expected] : cases) {
    const fs::path s = script(text);
    const ProcessResult r = runProcess({ORBIT_EXECUTABLE, "view", "--script", s.string()}, std::nullopt, noDisplay);
    EXPECT_EQ(r.exitStatus, 2) << text << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(s.string() + expected), std::string::npos) << r.err;
  }
  const ProcessResult missing =
      runProcess({ORBIT_EXECUTABLE, "view", "--script", (dir_ / "none.txt").string()}, std::nullopt, noDisplay);
  EXPECT_EQ(missing.exitStatus, 2);
}

TEST_F(Viewer, NoDisplayIsAOneLineRuntimeError) {
  std::vector<std::string> noDisplay = orbit::testing::kOrbitEnvironment;
  noDisplay.push_back("DISPLAY=");
  noDisplay.push_back("WAYLAND_DISPLAY=");
  const ProcessResult r = runProcess({ORBIT_EXECUTABLE, "view"}, std::nullopt, noDisplay);
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("cannot open a window"), std::string::npos) << r.err;
}

}  // namespace viewer_test
