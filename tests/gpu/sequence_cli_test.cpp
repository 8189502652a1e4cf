// `orbit turntable` and `orbit flythrough` as processes: frame names and counts, exported poses
// that put a known 3D point where the picture shows it, COLMAP reading the model, slices and
// resumed runs equal to one whole run byte for byte (GNU parallel included), and bad input.
// The validation layer is on: stderr holds the summary line and nothing else.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "image/png.hpp"
#include "orbit_process.hpp"
#include "temp_dir.hpp"

namespace sequence_cli_test {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::runProcess;

using orbit::testing::readFile;

/// `orbit ARGS...` with the validation layer on (orbit_process.hpp).
ProcessResult orbit(std::vector<std::string> args) { return orbit::testing::runOrbit(std::move(args)); }

/// Every regular file under `dir` (hidden ones too), by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return files;
}

std::vector<std::string> names(const std::map<std::string, std::string>& files) {
  std::vector<std::string> n;
  for (const auto& [name, bytes] : files) n.push_back(name);
  return n;
}

// Two small spheres, a red one and a green one, at known points; the default headlight. The
// fly-through looks at them from two sides.
constexpr const char* kMarkerScene = R"({
  "meshes": [
    {"mesh": "builtin:sphere", "position": [0.9, 0.45, -0.1], "scale": 0.05, "color": [1, 0, 0]},
    {"mesh": "builtin:sphere", "position": [-0.7, -0.35, 0.5], "scale": 0.05, "color": [0, 1, 0]}
  ],
  "camera": {"azimuth_deg": 20, "elevation_deg": 15},
  "background": [0, 0, 0, 1],
  "render": {"width": 200, "height": 150, "samples": 4},
  "flythrough": {"interp": "squad",
    "keys": [{"t": 0, "position": [0.3, 0.4, 3.2], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 1, "position": [2.6, 1.2, 1.4], "orientation": {"look_at": [0.1, 0, 0]}},
             {"t": 2, "position": [2.4, -0.8, -1.9], "orientation": {"look_at": [0, 0.1, 0]}}]}
})";

const glm::dvec3 kRed{0.9, 0.45, -0.1};
const glm::dvec3 kGreen{-0.7, -0.35, 0.5};

struct ColmapImage {
  glm::dquat q;  // world to camera
  glm::dvec3 t;
};

struct ColmapModel {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
  std::map<std::string, ColmapImage> images;
};

ColmapModel readColmap(const fs::path& dir) {
  ColmapModel m;
  std::istringstream cameras(readFile(dir / "cameras.txt"));
  std::string line;
  while (std::getline(cameras, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    int id = 0;
    std::string model;
    in >> id >> model >> m.width >> m.height >> m.fx >> m.fy >> m.cx >> m.cy;
    EXPECT_EQ(model, "PINHOLE");
  }
  std::istringstream images(readFile(dir / "images.txt"));
  while (std::getline(images, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    int id = 0, camera = 0;
    ColmapImage image;
    std::string name;
    in >> id >> image.q.w >> image.q.x >> image.q.y >> image.q.z >> image.t.x >> image.t.y >> image.t.z >> camera >>
        name;
    m.images[name] = image;
    std::getline(images, line);  // the image's (empty) 2D points
  }
  return m;
}

/// Pixel (u, v) of a world point in COLMAP's convention (top-left corner of the image at 0, 0).
glm::dvec2 project(const ColmapModel& m, const ColmapImage& image, const glm::dvec3& world) {
  const glm::dvec3 c = glm::mat3_cast(image.q) * world + image.t;
  EXPECT_GT(c.z, 0.0) << "the point is behind the camera";
  return {m.fx * c.x / c.z + m.cx, m.fy * c.y / c.z + m.cy};
}

/// The centroid of the pixels (their centres, x + 0.5) where one channel clearly dominates.
std::optional<glm::dvec2> centroid(const orbit::image::Image& picture, int channel) {
  double sx = 0, sy = 0, n = 0;
  for (std::uint32_t y = 0; y < picture.height; ++y)
    for (std::uint32_t x = 0; x < picture.width; ++x) {
      const std::uint8_t* p = picture.rgba.data() + (std::size_t(y) * picture.width + x) * 4;
      const int other = channel == 0 ? p[1] : p[0];
      if (p[channel] > 60 && p[channel] > 3 * other) {
        sx += x + 0.5;
        sy += y + 0.5;
        n += 1;
      }
    }
  if (n == 0) return std::nullopt;
  return glm::dvec2(sx / n, sy / n);
}

class SequenceCli : public ::testing::Test {
 protected:
  fs::path scene() const { return temp_.write("markers.json", kMarkerScene); }
  orbit::testing::TempDir temp_{"orbit-sequence-cli"};
  const fs::path& dir_ = temp_.path();
};

TEST_F(SequenceCli, TurntableWritesNumberedFramesPosesAndOneSummaryLine) {
  const fs::path out = dir_ / "turn";
  const ProcessResult r = orbit({"turntable", scene().string(), "-o", out.string(), "--frames", "5"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.out, "");
  // Not a terminal: one summary line, nothing from the validation layer.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("5 frames rendered"), std::string::npos) << r.err;
  EXPECT_EQ(names(tree(out)),
            (std::vector<std::string>{"colmap/cameras.txt", "colmap/images.txt", "colmap/points3D.txt",
                                      "frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png",
                                      "frame_0004.png", "transforms.json"}));
  const orbit::image::Image first = orbit::image::readPng((out / "frame_0000.png").string());
  EXPECT_EQ(first.width, 200u);
  EXPECT_EQ(first.height, 150u);
}

TEST_F(SequenceCli, OnATerminalAProgressLineIsRedrawnInPlace) {
  if (!fs::exists("/usr/bin/script")) GTEST_SKIP() << "util-linux's script (for a pseudo-terminal) is not installed";
  // script(1) runs the command on a pseudo-terminal and copies what it writes to our stdout.
  const std::string command = std::string("'") + ORBIT_EXECUTABLE + "' turntable '" + scene().string() + "' -o '" +
                              (dir_ / "tty").string() + "' --frames 4 --size 64x48 --poses none";
  const ProcessResult r =
      runProcess({"/usr/bin/script", "-qec", command, "/dev/null"}, std::nullopt, orbit::testing::kOrbitEnvironment);
  ASSERT_EQ(r.exitStatus, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("\r[", 0), 0u) << r.out;  // drawn from the start, before the first frame
  EXPECT_NE(r.out.find("0/4 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("] 4/4 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("frames/s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("s left"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("rendered to"), std::string::npos) << "no summary line on a terminal: " << r.out;
  EXPECT_EQ(r.out.back(), '\n');  // the line is ended once done
}

TEST_F(SequenceCli, QuietSaysNothing) {
  const ProcessResult r =
      orbit({"turntable", scene().string(), "-o", (dir_ / "q").string(), "--frames", "2", "-q", "--poses", "none"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(names(tree(dir_ / "q")), (std::vector<std::string>{"frame_0000.png", "frame_0001.png"}));
}

TEST_F(SequenceCli, FlythroughFrameCountFollowsFpsFromFirstToLastKey) {
  // Keys at t = 0..2: at 4 frames/s, t = 0, 0.25, ..., 2 is 9 frames; at 2.5, t = 0, 0.4, ..., 2
  // is 6; at 1.25, t = 0, 0.8, 1.6 is 3 (the next, 2.4, is past the last key).
  for (const auto& [fps, count] : {std::pair<std::string, std::size_t>{"4", 9}, {"2.5", 6}, {"1.25", 3}}) {
    const fs::path out = dir_ / ("fly-" + fps);
    const ProcessResult r =
        orbit({"flythrough", scene().string(), "-o", out.string(), "--fps", fps, "-q", "--poses", "nerf"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const auto files = tree(out);
    EXPECT_EQ(files.size(), count + 1) << fps;  // the frames and transforms.json
    EXPECT_TRUE(files.count("frame_000" + std::to_string(count - 1) + ".png")) << fps;
    EXPECT_FALSE(files.count("frame_000" + std::to_string(count) + ".png")) << fps;
    EXPECT_EQ(nlohmann::json::parse(files.at("transforms.json"))["frames"].size(), count);
  }
}

// The heart of pose export: the exported pose and intrinsics put each marker's 3D point within a
// pixel of the marker's centroid in the picture, in every frame of a turntable and a fly-through
// (squad-interpolated); the NeRF matrix is the COLMAP pose inverted, with the axis change.
TEST_F(SequenceCli, ExportedPosesProjectMarkersOntoTheirPixels) {
  for (const std::string command : {"turntable", "flythrough"}) {
    const fs::path out = dir_ / command;
    const bool turntable = command == "turntable";
    const ProcessResult r = orbit(
        {command, scene().string(), "-o", out.string(), turntable ? "--frames" : "--fps", turntable ? "6" : "2", "-q"});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    const ColmapModel model = readColmap(out / "colmap");
    EXPECT_EQ(model.width, 200);
    EXPECT_EQ(model.height, 150);
    const nlohmann::json nerf = nlohmann::json::parse(readFile(out / "transforms.json"));
    ASSERT_EQ(nerf["frames"].size(), model.images.size());
    EXPECT_EQ(model.images.size(), turntable ? 6u : 5u);
    double worst = 0.0;
    for (const auto& frame : nerf["frames"]) {
      const std::string name = frame["file_path"];
      ASSERT_TRUE(model.images.count(name)) << name;
      const ColmapImage& image = model.images.at(name);
      const orbit::image::Image picture = orbit::image::readPng((out / name).string());
      for (const auto& [point, channel] : {std::pair{kRed, 0}, std::pair{kGreen, 1}}) {
        const auto seen = centroid(picture, channel);
        ASSERT_TRUE(seen.has_value()) << command << " " << name << ": marker " << channel << " not in view";
        const double error = glm::length(project(model, image, point) - *seen);
        worst = std::max(worst, error);
        EXPECT_LT(error, 1.0) << command << " " << name << " marker " << channel;
      }
      // transform_matrix = inverse([R | t]) · diag(1, -1, -1, 1), row by row.
      glm::dmat4 worldToCamera(glm::mat3_cast(image.q));
      worldToCamera[3] = glm::dvec4(image.t, 1.0);
      glm::dmat4 flipYZ(1.0);
      flipYZ[1][1] = flipYZ[2][2] = -1.0;
      const glm::dmat4 expected = glm::inverse(worldToCamera) * flipYZ;
      for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
          EXPECT_NEAR(frame["transform_matrix"][row][col].get<double>(), expected[col][row], 1e-12);
    }
    std::printf("%s: largest marker reprojection error %.3f px\n", command.c_str(), worst);
  }
}

TEST_F(SequenceCli, ColmapReadsTheExportedModel) {
  if (!fs::exists("/usr/bin/colmap")) GTEST_SKIP() << "Debian's colmap is not installed (scripts/setup.sh installs it)";
  const fs::path out = dir_ / "turn";
  ASSERT_EQ(orbit({"turntable", scene().string(), "-o", out.string(), "--frames", "4", "-q"}).exitStatus, 0);
  const fs::path bin = dir_ / "bin", txt = dir_ / "txt";
  fs::create_directories(bin);
  fs::create_directories(txt);
  const std::vector<std::string> env = {"QT_QPA_PLATFORM=offscreen"};
  const ProcessResult toBin =
      runProcess({"/usr/bin/colmap", "model_converter", "--input_path", (out / "colmap").string(), "--output_path",
                  bin.string(), "--output_type", "BIN"},
                 std::nullopt, env);
  ASSERT_EQ(toBin.exitStatus, 0) << toBin.err;
  for (const char* f : {"cameras.bin", "images.bin", "points3D.bin"}) EXPECT_TRUE(fs::exists(bin / f)) << f;
  // And back to text: COLMAP kept every camera and image, with the same numbers.
  const ProcessResult toTxt = runProcess({"/usr/bin/colmap", "model_converter", "--input_path", bin.string(),
                                          "--output_path", txt.string(), "--output_type", "TXT"},
                                         std::nullopt, env);
  ASSERT_EQ(toTxt.exitStatus, 0) << toTxt.err;
  const ColmapModel ours = readColmap(out / "colmap"), theirs = readColmap(txt);
  EXPECT_EQ(theirs.fx, ours.fx);
  EXPECT_EQ(theirs.cx, ours.cx);
  ASSERT_EQ(theirs.images.size(), 4u);
  for (const auto& [name, image] : ours.images) {
    ASSERT_TRUE(theirs.images.count(name)) << name;
    EXPECT_EQ(theirs.images.at(name).q, image.q) << name;
    EXPECT_EQ(theirs.images.at(name).t, image.t) << name;
  }
}

TEST_F(SequenceCli, SlicesTogetherEqualTheWholeRun) {
  const fs::path whole = dir_ / "whole", sliced = dir_ / "sliced";
  const std::vector<std::string> common = {scene().string(), "--frames", "7", "-q"};
  auto run = [&](const fs::path& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"turntable"};
    args.insert(args.end(), common.begin(), common.end());
    args.insert(args.end(), {"-o", out.string()});
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, 0) << r.err;
  };
  run(whole, {});
  run(sliced, {"--frames-range", "4:"});
  run(sliced, {"--frames-range", ":2"});
  run(sliced, {"--frames-range", "2:4"});
  EXPECT_EQ(tree(sliced), tree(whole));
  // A slice alone already carries the whole sequence's poses.
  run(dir_ / "one", {"--frames-range", "5:99"});
  const auto one = tree(dir_ / "one");
  EXPECT_EQ(one.at("colmap/images.txt"), tree(whole).at("colmap/images.txt"));
  EXPECT_EQ(names(one), (std::vector<std::string>{"colmap/cameras.txt", "colmap/images.txt", "colmap/points3D.txt",
                                                  "frame_0005.png", "frame_0006.png", "transforms.json"}));
}

TEST_F(SequenceCli, ViewsAreTheSameForASeedAndTheirSlicesEqualTheWholeRun) {
  // Random views (uniform, jittered): the same seed gives the same bytes, slices of a run the
  // whole run, and the poses written are the views' (each camera looks at the jittered target
  // from within the distance shell and the elevation band).
  const std::string target = temp_.write("target.json", R"({"meshes": [{"mesh": "builtin:cube"}],
                                                              "camera": {"target": [0, 0, 0]}})").string();
  const std::vector<std::string> common = {"views", target, "--count", "5", "--sampling", "uniform",
                                           "--elevation", "10:80", "--distance", "3:4",
                                           "--roll-jitter", "20", "--size", "48x32", "--samples", "1", "-q"};
  auto run = [&](const fs::path& out, std::vector<std::string> extra, const char* seed = "9") {
    std::vector<std::string> args = common;
    args.insert(args.end(), {"-o", out.string(), "--seed", seed});
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, 0) << r.err;
  };
  run(dir_ / "a", {});
  run(dir_ / "b", {});
  run(dir_ / "sliced", {"--frames-range", "3:"});
  run(dir_ / "sliced", {"--frames-range", ":3"});
  const auto a = tree(dir_ / "a");
  EXPECT_EQ(a.size(), 5u + 4u);  // 5 frames, 3 COLMAP files, transforms.json
  EXPECT_EQ(tree(dir_ / "b"), a);
  EXPECT_EQ(tree(dir_ / "sliced"), a);
  run(dir_ / "other-seed", {}, "10");
  EXPECT_NE(tree(dir_ / "other-seed").at("transforms.json"), a.at("transforms.json"));
  const nlohmann::json nerf = nlohmann::json::parse(a.at("transforms.json"));
  ASSERT_EQ(nerf["frames"].size(), 5u);
  for (const nlohmann::json& frame : nerf["frames"]) {
    const nlohmann::json& m = frame["transform_matrix"];  // camera-to-world, OpenGL camera axes
    const glm::dvec3 eye(m[0][3].get<double>(), m[1][3].get<double>(), m[2][3].get<double>());
    const glm::dvec3 back(m[0][2].get<double>(), m[1][2].get<double>(), m[2][2].get<double>());
    const double distance = glm::length(eye);  // the target is the origin
    EXPECT_GE(distance, 3.0 - 1e-6);
    EXPECT_LE(distance, 4.0 + 1e-6);
    const double elevation = glm::degrees(std::asin(eye.y / distance));
    EXPECT_GE(elevation, 10.0 - 1e-6);
    EXPECT_LE(elevation, 80.0 + 1e-6);
    EXPECT_LT(glm::length(glm::normalize(eye) - back), 1e-6) << "the camera looks at the target";
  }
}

TEST_F(SequenceCli, GnuParallelSplitsTheSequenceOverTwoJobs) {
  if (!fs::exists("/usr/bin/parallel")) GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh installs it)";
  const fs::path whole = dir_ / "whole", parallel = dir_ / "parallel";
  ASSERT_EQ(orbit({"flythrough", scene().string(), "-o", whole.string(), "--fps", "3", "-q"}).exitStatus, 0);
  // docs/poses-and-sequences.md's command, with two local jobs.
  const ProcessResult r = runProcess(
      {"/usr/bin/parallel", "--will-cite", "--halt", "now,fail=1", "-j2", ORBIT_EXECUTABLE, "flythrough",
       scene().string(), "-o", parallel.string(), "--fps", "3", "-q", "--frames-range", "{}", ":::", "0:4", "4:"},
      std::nullopt, orbit::testing::kOrbitEnvironment);
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(tree(parallel), tree(whole));
  EXPECT_EQ(tree(whole).size(), 7u + 4u);  // 7 frames, 3 COLMAP files, transforms.json
}

TEST_F(SequenceCli, ResumeAfterAKilledOrInterruptedRunFinishesTheSameOutput) {
  // SIGKILL allows nothing: temporary files may be left, and --resume removes them. SIGINT and
  // SIGTERM stop the run at a frame boundary (base/interrupt.hpp): exit 128 + signal, one line,
  // whole frames only and no temporary file. Either way --resume makes the same bytes.
  const fs::path whole = dir_ / "whole";
  const std::vector<std::string> args = {"turntable", scene().string(), "--frames", "60", "--size", "320x240", "-q"};
  auto withOutput = [&](const fs::path& out) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"-o", out.string()});
    return a;
  };
  ASSERT_EQ(orbit(withOutput(whole)).exitStatus, 0);
  const std::map<std::string, std::string> wholeTree = tree(whole);

  for (const int sig : {SIGKILL, SIGINT, SIGTERM}) {
    SCOPED_TRACE(strsignal(sig));
    const fs::path resumed = dir_ / ("resumed-" + std::to_string(sig));
    const fs::path errors = dir_ / ("stderr-" + std::to_string(sig));
    std::vector<std::string> killed = withOutput(resumed);
    killed.insert(killed.begin(), ORBIT_EXECUTABLE);
    const pid_t pid = orbit::testing::spawnInBackground(killed, orbit::testing::kOrbitEnvironment, errors.string());
    // Signal it once a few frames are out, well before the end.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::size_t frames = 0;
    while (frames < 5 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      frames = 0;
      std::error_code ec;  // the directory appears once the process is under way
      for (const auto& e : fs::directory_iterator(resumed, ec)) frames += e.path().extension() == ".png";
    }
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    const std::map<std::string, std::string> before = tree(resumed);
    ASSERT_LT(before.size(), wholeTree.size()) << "the run finished before the signal";
    if (sig == SIGKILL) {
      ASSERT_TRUE(WIFSIGNALED(status));
    } else {
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
      const std::string err = orbit::testing::readFile(errors);
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      // "orbit: interrupted by SIGINT; 7 of the 60 frames of this run are written, each whole
      // (--resume renders the rest)": the count is what is on disk.
      const std::size_t frameFiles = static_cast<std::size_t>(std::count_if(
          before.begin(), before.end(), [](const auto& entry) { return entry.first.rfind("frame_", 0) == 0; }));
      EXPECT_EQ(err, std::string("orbit: interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM") + "; " +
                         std::to_string(frameFiles) +
                         " of the 60 frames of this run are written, each whole (--resume renders the rest)\n");
      for (const auto& [name, bytes] : before) {
        EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name << " was left behind";
        if (name.rfind("frame_", 0) == 0) {
          EXPECT_EQ(bytes, wholeTree.at(name)) << name << " is not whole";
        }
      }
      EXPECT_EQ(before.at("transforms.json"), wholeTree.at("transforms.json"));
    }

    std::vector<std::string> resume = withOutput(resumed);
    resume.erase(std::find(resume.begin(), resume.end(), "-q"));
    resume.push_back("--resume");
    const ProcessResult r = orbit(resume);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_NE(r.err.find("already there"), std::string::npos) << r.err;
    EXPECT_EQ(tree(resumed), wholeTree);  // hidden temporary files of the killed run included
  }
}

TEST_F(SequenceCli, AFrameThatCannotBeWrittenIsOneLineAndExitStatus1) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "frame_0001.png");  // a directory where frame 1 should go
  const ProcessResult r =
      orbit({"turntable", scene().string(), "-o", out.string(), "--frames", "3", "--size", "32x24"});
  EXPECT_EQ(r.exitStatus, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("frame_0001.png"), std::string::npos) << r.err;
  // Every frame's path is checked before the first is drawn: nothing was rendered or written.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"frame_0001.png"});
}

TEST_F(SequenceCli, BadInputIsOneLineAndExitStatus2) {
  const std::string s = scene().string();
  const std::string out = (dir_ / "out").string();
  const std::vector<std::vector<std::string>> cases = {
      {"turntable", s, "-o", out, "--frames", "0"},
      {"turntable", s, "-o", out, "--frames", "2.5"},
      {"turntable", s, "-o", out, "--poses", "colmap,ply"},
      {"turntable", s, "-o", out, "--frames", "4", "--frames-range", "3:2"},
      {"turntable", s, "-o", out, "--frames", "4", "--frames-range", "4:"},
      {"turntable", s, "-o", out, "--frames-range", "a:b"},
      {"turntable", s},  // no -o
      {"flythrough", s, "-o", out, "--fps", "0"},
      {"flythrough", s, "-o", out, "--interp", "euler:xyy"},
      {"flythrough", s, "-o", out, "--interp", "nlerp"},
      {"flythrough", "builtin-free.obj", "-o", out},  // a missing OBJ
  };
  for (const auto& c : cases) {
    const ProcessResult r = orbit(c);
    std::string joined;
    for (const auto& a : c) joined += a + " ";
    EXPECT_EQ(r.exitStatus, 2) << joined << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << joined;
  }
  // An OBJ has no fly-through to follow.
  const fs::path obj = temp_.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const ProcessResult noPath = orbit({"flythrough", obj.string(), "-o", out});
  EXPECT_EQ(noPath.exitStatus, 2);
  EXPECT_NE(noPath.err.find("flythrough"), std::string::npos) << noPath.err;
  // A file where the directory should be is a runtime failure, and the file stays as it was.
  const fs::path file = temp_.write("taken", "keep me");
  const ProcessResult taken = orbit({"turntable", s, "-o", file.string(), "--frames", "2"});
  EXPECT_EQ(taken.exitStatus, 1) << taken.err;
  EXPECT_EQ(readFile(file), "keep me");
}

}  // namespace sequence_cli_test
