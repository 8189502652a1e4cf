#include "cli/sequence_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "camera/view_sampling.hpp"
#include "cli/progress.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "render/frame_writer.hpp"
#include "render/gltf_camera.hpp"
#include "render/median.hpp"
#include "render/pose_files.hpp"
#include "render/resident_memory.hpp"
#include "render/rotation_spec.hpp"
#include "render/scene_loading.hpp"
#include "render/scene_setup.hpp"
#include "render/sequence_plan.hpp"

namespace orbit::cli {
namespace {

namespace fs = std::filesystem;

/// Checks, before any GPU work, that the output directory exists or can be made: the nearest
/// folder that exists on its path must be a writable folder. Nothing is created yet, so that a
/// run that fails before its first frame (a bad mesh, no device, a target too large) leaves no
/// empty folder.
void checkOutputDirectory(const std::string& dir) {
  if (dir.empty()) throw InputError("-o DIR: an output directory is required");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write frames to " + dir + ": it is not a directory");
  fs::path existing = fs::absolute(dir, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing.has_parent_path() &&
         existing.parent_path() != existing)
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw std::runtime_error("cannot create " + dir + ": " + existing.string() + " is not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;  // before anything else can change it
    throw std::runtime_error((fs::exists(dir, ec) ? "cannot write frames to " : "cannot create ") + dir + ": " +
                             std::strerror(error));
  }
}

/// Makes the output directory (and its parents) when missing, once the first frame can be drawn.
void makeOutputDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
}

/// True when `path` holds a complete file of its kind (by its name: .exr, .mask.png and
/// .depth.png 16-bit grey, other .png 8-bit) of the given size.
bool isWholeFile(const fs::path& path, std::uint32_t width, std::uint32_t height) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const std::string name = path.filename().string();
  const auto endsWith = [&name](const std::string& end) {
    return name.size() >= end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0;
  };
  try {
    if (endsWith(".exr")) {
      const image::ExrImage exr = image::readExr(path.string());
      return exr.width == width && exr.height == height;
    }
    if (endsWith(".mask.png") || endsWith(".depth.png")) {
      const image::Gray16Image gray = image::readGray16Png(path.string());
      return gray.width == width && gray.height == height;
    }
    const image::Image picture = image::readPng(path.string());
    return picture.width == width && picture.height == height;
  } catch (const std::exception&) {
    return false;
  }
}

/// A frame is whole when every one of its files is.
bool isWholeFrame(const std::vector<std::string>& paths, std::uint32_t width, std::uint32_t height) {
  return std::all_of(paths.begin(), paths.end(),
                     [&](const std::string& path) { return isWholeFile(path, width, height); });
}

/// Every file of frame k: its colour PNG and its surface outputs.
std::vector<std::string> framePaths(const fs::path& dir, std::size_t k, const render::SurfaceOptions& surface) {
  return render::framePaths((dir / render::frameFileName(k)).string(), surface);
}

/// The frame a file of a sequence belongs to: "frame_0007.png" or any of its surface files
/// ("frame_0007.depth.exr", ...: render/surface_outputs.hpp), whatever the options of the run
/// that wrote it; nothing for other names.
std::optional<std::size_t> frameOfFile(const std::string& name) {
  static constexpr const char* kSuffixes[] = {".png",        ".depth.exr",  ".depth.png",
                                              ".normal.exr", ".normal.png", ".mask.png"};
  const std::string_view prefix = "frame_";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  std::size_t end = prefix.size();
  while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
  if (end == prefix.size() || end - prefix.size() > 9) return std::nullopt;
  const std::string_view rest = std::string_view(name).substr(end);
  if (std::none_of(std::begin(kSuffixes), std::end(kSuffixes), [rest](const char* s) { return rest == s; }))
    return std::nullopt;
  const std::size_t index = std::stoul(name.substr(prefix.size(), end - prefix.size()));
  return render::frameFileName(index) == name.substr(0, end) + ".png" ? std::optional(index) : std::nullopt;
}

/// Removes temporary files that a killed run left for frames in [range.begin, range.end):
/// ".frame_0007.png.tmp-<pid>-<n>", ".frame_0007.depth.exr.tmp-..." (base/output_file.hpp).
/// Nobody else writes those frames. (The pose files and objects.json, which every slice writes,
/// are left alone: another slice may be writing them now.)
void removeStaleTemporaries(const fs::path& dir, const render::FrameRange& range) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t tmp = name.find(".tmp-");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos) continue;
    const std::optional<std::size_t> frame = frameOfFile(name.substr(1, tmp - 1));
    if (frame && *frame >= range.begin && *frame < range.end) fs::remove(entry.path(), ec);
  }
}

/// The set-up stages, the first frame (it pays the shaders' first use) and the others, then
/// the per-frame medians that the sequence benchmark compares: a frame's wall time against its
/// draw plus readback, with PNG encoding on the second thread.
void printSequenceTimings(render::StageTimings stages, const std::vector<gpu::FrameTimings>& frames,
                          const std::vector<double>& wallMs, const std::vector<double>& encodeMs, double lastWriteMs) {
  if (!frames.empty()) {
    stages.emplace_back("first frame (pose, draw, readback)", wallMs.front());
    double rest = 0.0;
    for (std::size_t i = 1; i < wallMs.size(); ++i) rest += wallMs[i];
    stages.emplace_back("other " + std::to_string(frames.size() - 1) + " frames", rest);
    stages.emplace_back("last frame's encoding and writing", lastWriteMs);
  }
  render::printTimings(stages);
  if (frames.size() < 2) return;
  std::vector<double> pose, draw, readback;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    pose.push_back(frames[i].poseMs);
    draw.push_back(frames[i].drawMs);
    readback.push_back(frames[i].readbackMs);
  }
  const double wall = render::median(std::vector<double>(wallMs.begin() + 1, wallMs.end()));
  const double drawAndReadback = render::median(draw) + render::median(readback);
  std::fprintf(stderr,
               "per frame after the first, medians (ms): pose %.1f, draw %.1f, readback %.1f, encoding and "
               "writing %.1f (second thread); wall %.1f = %.2f x (draw + readback)\n",
               render::median(pose), render::median(draw), render::median(readback), render::median(encodeMs), wall,
               drawAndReadback > 0.0 ? wall / drawAndReadback : 0.0);
}

/// What the frame loop measured, for --timings.
struct FrameRun {
  // Kept only for --timings, so that a long sequence's memory stays flat without it.
  std::vector<gpu::FrameTimings> timings;
  std::vector<double> wallMs;  // each frame's whole turn of the loop
  double lastWriteMs = 0.0;
  render::ResidentSamples resident;
};

/// Renders the frames `todo` of `plan` into `dir`, each written by `writer` while the next one
/// renders. SIGINT and SIGTERM (base/interrupt.hpp) stop it before the next frame (or between
/// a large frame's draw parts), with orbit::Interrupted.
FrameRun renderFrames(const SequenceArgs& args, const scene::Scene& scene, const render::SceneSetup& setup,
                      const render::SequencePlan& plan, gpu::OffscreenRenderer& renderer,
                      const std::vector<std::size_t>& todo, render::FrameWriter& writer, Progress& progress) {
  const fs::path dir(args.output);
  const bool surface = writer.surfaceOptions().outputs.surface();
  const double aspect = double(scene.render.width) / double(scene.render.height);
  FrameRun run;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    base::throwIfInterrupted();
    const auto start = std::chrono::steady_clock::now();
    const render::SequenceFrame& frame = plan.frames[todo[i]];
    const render::CameraView view = render::cameraView(frame.pose, plan.fovY, aspect, setup.swept);
    gpu::FrameTimings timing;
    render::FrameJob job{renderer.render(render::frameParams(scene, setup.posing, view, frame.time), &timing),
                         (dir / render::frameFileName(todo[i])).string(), std::nullopt, frame.pose.orientation};
    if (surface) job.surface = renderer.surface();
    writer.write(std::move(job));
    if (args.timings) {
      run.timings.push_back(timing);
      run.wallMs.push_back(base::millisecondsSince(start));
      run.resident.frameDone(i + 1, todo.size());
    }
    progress.frameDone();
  }
  const auto start = std::chrono::steady_clock::now();
  writer.finish();
  run.lastWriteMs = base::millisecondsSince(start);
  return run;
}

/// renderFrames, with an interruption told as how far it got: the frame in flight is either
/// renamed into place whole or removed, and the pose files (written first, for the whole
/// sequence) stay right.
FrameRun renderFramesOrSayHowFar(const SequenceArgs& args, const scene::Scene& scene, const render::SceneSetup& setup,
                                 const render::SequencePlan& plan, gpu::OffscreenRenderer& renderer,
                                 const std::vector<std::size_t>& todo, render::FrameWriter& writer,
                                 Progress& progress) {
  try {
    return renderFrames(args, scene, setup, plan, renderer, todo, writer, progress);
  } catch (const Interrupted& e) {
    writer.settle();
    throw Interrupted(e.signal(), std::string("interrupted by ") + base::signalName(e.signal()) + "; " +
                                      std::to_string(writer.written()) + " of the " + std::to_string(todo.size()) +
                                      " frames of this run are written, each whole (--resume renders the rest)");
  }
}

/// The largest far plane of the plan's frames: no depth any frame holds reaches it.
double farthestDepth(const scene::Scene& scene, const render::SceneSetup& setup, const render::SequencePlan& plan) {
  const double aspect = double(scene.render.width) / double(scene.render.height);
  double farthest = 0.0;
  for (const render::SequenceFrame& frame : plan.frames)
    farthest = std::max(farthest, render::cameraView(frame.pose, plan.fovY, aspect, setup.swept).depth.far);
  return farthest;
}

/// The pose files of the whole sequence (naming each frame's depth and mask files when they are
/// written) and, with masks, objects.json: the same bytes from every slice.
void writeSequencePoses(const std::string& dir, const render::PoseFormats& formats, const scene::Scene& scene,
                        const render::SequencePlan& plan, const render::SurfaceOptions& surface) {
  std::vector<camera::PosedImage> images;
  for (std::size_t k = 0; k < plan.frames.size(); ++k) {
    const std::string name = render::frameFileName(k);
    images.push_back(
        {name, plan.frames[k].pose, render::depthFileFor(name, surface), render::maskFileFor(name, surface)});
  }
  const std::optional<double> depthUnit =
      surface.depthPngScale ? std::optional<double>(1.0 / *surface.depthPngScale) : std::nullopt;
  const camera::Intrinsics intrinsics = camera::pinholeIntrinsics(scene.render.width, scene.render.height, plan.fovY);
  render::writePoseFiles(dir, formats, intrinsics, images, depthUnit);
  if (surface.outputs.mask)
    base::writeTextOutput((fs::path(dir) / "objects.json").string(), render::objectsJson(scene));
}

using Planner = std::function<render::SequencePlan(const scene::Scene&, const render::SceneSetup&)>;

/// The frames `planner` plans once the scene is loaded (its extent and its animations known).
/// Everything that can be checked without the meshes (options, the output directory) is checked
/// first; the frame range once the plan says how many frames there are.
void runSequence(const SequenceArgs& args, const scene::Scene& scene, const Planner& planner) {
  const render::PoseFormats formats = render::parsePoseFormats(args.poses);
  const render::SurfaceOptions surface = surfaceOptions(args.surface);
  if (args.framesRange) render::parseFrameRange(*args.framesRange, 1'000'000);  // its form, before any work
  checkOutputDirectory(args.output);
  render::StageTimings stages;
  const render::SceneSetup setup = render::setUpScene(scene, gpu::contextOptionsFromEnvironment(args.device), &stages,
                                                      render::MeshUse::ManyFrames, surface.outputs.surface());
  const render::SequencePlan plan = planner(scene, setup);
  const std::size_t count = plan.frames.size();
  const render::FrameRange range =
      args.framesRange ? render::parseFrameRange(*args.framesRange, count) : render::FrameRange{0, count};
  const std::uint32_t width = scene.render.width, height = scene.render.height;
  render::checkSurfaceLimits(surface, farthestDepth(scene, setup, plan),
                             camera::pinholeIntrinsics(width, height, plan.fovY), scene.meshes.size());
  // The targets before the folder: a size the device cannot hold leaves nothing behind.
  auto start = std::chrono::steady_clock::now();
  gpu::OffscreenRenderer renderer(*setup.context, *setup.geometry, width, height, scene.render.samples,
                                  gpu::Posing::Gpu);
  renderer.setEdgeFilter(scene.render.edgeFilter);
  renderer.setSurfacePass(surface.outputs.surface(), surface.rayDepth);
  renderer.preparePipelines(render::frameLightCount(scene));
  stages.emplace_back("target, pipelines, shader compile", base::millisecondsSince(start));
  base::throwIfInterrupted("; nothing was written");
  makeOutputDirectory(args.output);
  const fs::path dir(args.output);

  std::vector<std::size_t> todo;
  if (args.resume) removeStaleTemporaries(dir, range);
  for (std::size_t k = range.begin; k < range.end; ++k)
    if (!args.resume || !isWholeFrame(framePaths(dir, k, surface), width, height)) todo.push_back(k);
  // Every frame's paths before the first is drawn (a folder, a block device or an input where a
  // frame should go fails now, not after hours of frames; base/output_file.hpp).
  for (const std::size_t k : todo)
    for (const std::string& path : framePaths(dir, k, surface)) base::resolveOutput(path);
  if (surface.outputs.mask) base::resolveOutput((dir / "objects.json").string());

  writeSequencePoses(args.output, formats, scene, plan, surface);
  image::PngOptions png;
  png.alpha = scene.background.a < 1.0f;
  render::FrameWriter writer(png, surface);
  Progress progress(Progress::styleFor(args.quiet), todo.size(), (range.end - range.begin) - todo.size(), args.output);
  const FrameRun run = renderFramesOrSayHowFar(args, scene, setup, plan, renderer, todo, writer, progress);
  progress.finish();
  if (args.timings) {
    printSequenceTimings(stages, run.timings, run.wallMs, writer.frameMs(), run.lastWriteMs);
    run.resident.print();
    std::fprintf(stderr, "%s\n", render::describeMemory(setup.memory, true).c_str());
  }
  render::printWarnings(setup);
}

/// The frame times of the scene's glTF animations played through at `fps`; empty when nothing
/// is animated.
std::vector<double> animationClock(const render::SceneSetup& setup, double fps) {
  const std::optional<render::AnimationSpan> span = setup.posing.animationSpan();
  return span ? render::clockTimes(span->start, span->end, fps, "animation") : std::vector<double>{};
}

}  // namespace

void runTurntable(const SequenceArgs& args) {
  scene::Scene scene = render::loadScene(args.scene);
  render::applyOverrides(scene, args.overrides);
  const std::optional<std::size_t> frames =
      args.frames ? std::optional<std::size_t>(render::parseWholeNumber(*args.frames, "--frames", 1, 1'000'000))
                  : std::nullopt;
  const double fps = render::parseNumber(args.fps, "--fps");
  if (!(fps > 0.0)) throw InputError("--fps must be a positive number");
  // 36 frames, or as many as the animation's clock gives when the scene plays one.
  runSequence(args, scene, [frames, fps](const scene::Scene& s, const render::SceneSetup& setup) {
    const std::vector<double> times = animationClock(setup, fps);
    return render::turntablePlan(s, setup.extent, frames.value_or(times.empty() ? 36 : times.size()), times);
  });
}

void runFlythrough(const SequenceArgs& args) {
  scene::Scene scene = render::loadScene(args.scene);
  render::applyOverrides(scene, args.overrides);
  const double fps = render::parseNumber(args.fps, "--fps");
  if (args.camera) {
    // The glTF camera's node over the animation's clock: it replaces the scene's fly-through.
    refuseCameraOverrides(args.overrides, *args.camera);
    if (args.interp) throw InputError("--interp: a glTF camera (--camera) moves as its animation says");
    if (!(fps > 0.0)) throw InputError("--fps must be a positive number");
    const render::GltfCameraPath path(scene, *args.camera);
    runSequence(args, scene, [&](const scene::Scene&, const render::SceneSetup& setup) {
      const std::vector<double> times = animationClock(setup, fps);
      render::SequencePlan plan;
      plan.fovY = path.fovY();
      for (const double t : times.empty() ? std::vector<double>{0.0} : times) plan.frames.push_back({t, path.at(t)});
      return plan;
    });
    return;
  }
  // A fly-through does not depend on the meshes: checked before any GPU work.
  if (scene.flythrough) render::flythroughPlan(scene, fps, args.interp);
  runSequence(args, scene, [&](const scene::Scene& s, const render::SceneSetup& setup) {
    if (s.flythrough) return render::flythroughPlan(s, fps, args.interp);
    const std::vector<double> times = animationClock(setup, fps);
    if (times.empty())
      throw InputError("the scene has no \"flythrough\" section to follow and plays no glTF animation");
    return render::stillCameraPlan(s, setup.extent, times);
  });
}

namespace {

/// "A:B" into two finite numbers, or "D" into D twice when `single` allows it.
std::pair<double, double> parseRange(const std::string& text, const std::string& option, bool single) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    if (!single) throw InputError(option + " '" + text + "': expected MIN:MAX");
    const double v = render::parseNumber(text, option);
    return {v, v};
  }
  return {render::parseNumber(text.substr(0, colon), option), render::parseNumber(text.substr(colon + 1), option)};
}

camera::ViewSamplingOptions viewSamplingOptions(const ViewsArgs& v) {
  camera::ViewSamplingOptions o;
  o.method = camera::parseViewSampling(v.sampling);
  o.count = static_cast<std::size_t>(render::parseWholeNumber(v.count, "--count", 1, 1'000'000));
  const auto [e0, e1] = parseRange(v.elevation, "--elevation", false);
  if (e0 < -90.0 || e1 > 90.0) throw InputError("--elevation '" + v.elevation + "': from -90 to 90 degrees");
  if (e0 > e1) throw InputError("--elevation '" + v.elevation + "': MIN is above MAX");
  o.minElevation = math::radians(e0);
  o.maxElevation = math::radians(e1);
  o.minDistance = o.maxDistance = 0.0;  // the scene camera's (render::viewsPlan)
  if (v.distance) {
    std::tie(o.minDistance, o.maxDistance) = parseRange(*v.distance, "--distance", true);
    if (!(o.minDistance > 0.0)) throw InputError("--distance '" + *v.distance + "': must be positive");
    if (o.minDistance > o.maxDistance) throw InputError("--distance '" + *v.distance + "': MIN is above MAX");
  }
  const double roll = render::parseNumber(v.rollJitter, "--roll-jitter");
  const double shift = render::parseNumber(v.targetJitter, "--target-jitter");
  if (roll < 0.0 || roll > 180.0) throw InputError("--roll-jitter '" + v.rollJitter + "': from 0 to 180 degrees");
  if (shift < 0.0) throw InputError("--target-jitter '" + v.targetJitter + "': must be zero or positive");
  o.rollJitter = math::radians(roll);
  o.targetJitter = shift;
  o.seed = render::parseWholeNumber(v.seed, "--seed", 0, std::uint64_t{1} << 53);
  return o;
}

}  // namespace

void runViews(const SequenceArgs& args) {
  const camera::ViewSamplingOptions options = viewSamplingOptions(args.views);  // bad options before any file
  scene::Scene scene = render::loadScene(args.scene);
  render::applyOverrides(scene, args.overrides);
  runSequence(args, scene, [&options](const scene::Scene& s, const render::SceneSetup& setup) {
    return render::viewsPlan(s, setup.extent, options);
  });
}

}  // namespace orbit::cli
