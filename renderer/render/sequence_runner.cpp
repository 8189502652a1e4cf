#include "render/sequence_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "gpu/context.hpp"
#include "image/png.hpp"
#include "render/frame_renderer.hpp"
#include "render/frame_writer.hpp"
#include "render/gltf_camera.hpp"
#include "render/median.hpp"
#include "render/output_folder.hpp"
#include "render/resident_memory.hpp"

namespace orbit::render {
namespace {

namespace fs = std::filesystem;

/// Every file of frame k: its colour PNG and its surface outputs.
std::vector<std::string> framePathsOf(const fs::path& dir, std::size_t k, const SurfaceOptions& surface) {
  return framePaths((dir / frameFileName(k)).string(), surface);
}

/// What the frame loop measured, for the timings report.
struct FrameRun {
  // Kept only for --timings, so that a long sequence's memory stays flat without it.
  std::vector<gpu::FrameTimings> timings;
  std::vector<double> wallMs;  // each frame's whole turn of the loop
  double lastWriteMs = 0.0;
  ResidentSamples resident;
};

/// The set-up stages, the first frame (it pays the shaders' first use) and the others, then
/// the per-frame medians that the sequence benchmark compares: a frame's wall time against its
/// draw plus readback, with PNG encoding on the second thread.
void printSequenceTimings(StageTimings stages, const FrameRun& run, const std::vector<double>& encodeMs) {
  const std::vector<gpu::FrameTimings>& frames = run.timings;
  if (!frames.empty()) {
    stages.emplace_back("first frame (pose, draw, readback)", run.wallMs.front());
    double rest = 0.0;
    for (std::size_t i = 1; i < run.wallMs.size(); ++i) rest += run.wallMs[i];
    stages.emplace_back("other " + std::to_string(frames.size() - 1) + " frames", rest);
    stages.emplace_back("last frame's encoding and writing", run.lastWriteMs);
  }
  printTimings(stages);
  if (frames.size() < 2) return;
  std::vector<double> pose, draw, readback;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    pose.push_back(frames[i].poseMs);
    draw.push_back(frames[i].drawMs);
    readback.push_back(frames[i].readbackMs);
  }
  const double wall = median(std::vector<double>(run.wallMs.begin() + 1, run.wallMs.end()));
  const double drawAndReadback = median(draw) + median(readback);
  std::fprintf(stderr,
               "per frame after the first, medians (ms): pose %.1f, draw %.1f, readback %.1f, encoding and "
               "writing %.1f (second thread); wall %.1f = %.2f x (draw + readback)\n",
               median(pose), median(draw), median(readback), median(encodeMs), wall,
               drawAndReadback > 0.0 ? wall / drawAndReadback : 0.0);
}

/// What the frame loop works with.
struct FrameLoop {
  const scene::Scene& scene;
  const SequenceOptions& options;
  const SceneSetup& setup;
  const SequencePlan& plan;
  gpu::OffscreenRenderer& renderer;
  FrameWriter& writer;
  SequenceProgress& progress;
};

/// Renders the frames `todo` into the folder, each written by the writer while the next one
/// renders. A signal stops it before the next frame (or between a large frame's draw parts),
/// with orbit::Interrupted.
FrameRun renderFrames(const FrameLoop& loop, const std::vector<std::size_t>& todo) {
  const fs::path dir(loop.options.output);
  const bool surface = loop.writer.surfaceOptions().outputs.surface();
  const double aspect = double(loop.scene.render.width) / double(loop.scene.render.height);
  FrameRun run;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    base::throwIfInterrupted();
    const auto start = std::chrono::steady_clock::now();
    const SequenceFrame& frame = loop.plan.frames[todo[i]];
    const CameraView view = cameraView(frame.pose, loop.plan.fovY, aspect, loop.setup.swept);
    gpu::FrameTimings timing;
    FrameJob job{loop.renderer.render(frameParams(loop.scene, loop.setup.posing, view, frame.time), &timing),
                 (dir / frameFileName(todo[i])).string(), std::nullopt, frame.pose.orientation};
    if (surface) job.surface = loop.renderer.surface();
    loop.writer.write(std::move(job));
    if (loop.options.timings) {
      run.timings.push_back(timing);
      run.wallMs.push_back(base::millisecondsSince(start));
      run.resident.frameDone(i + 1, todo.size());
    }
    loop.progress.frameDone();
  }
  const auto start = std::chrono::steady_clock::now();
  loop.writer.finish();
  run.lastWriteMs = base::millisecondsSince(start);
  return run;
}

/// renderFrames, with an interruption told as how far it got: the frame in flight is either
/// renamed into place whole or removed, and the pose files (written first, for the whole
/// sequence) stay right.
FrameRun renderFramesOrSayHowFar(const FrameLoop& loop, const std::vector<std::size_t>& todo) {
  try {
    return renderFrames(loop, todo);
  } catch (const Interrupted& e) {
    loop.writer.settle();
    throw SequenceInterrupted(e.signal(), std::string("interrupted by ") + base::signalName(e.signal()) + "; " +
                                              std::to_string(loop.writer.written()) + " of the " +
                                              std::to_string(todo.size()) +
                                              " frames of this run are written, each whole");
  }
}

/// The largest far plane of the plan's frames: no depth any frame holds reaches it.
double farthestDepth(const scene::Scene& scene, const SceneSetup& setup, const SequencePlan& plan) {
  const double aspect = double(scene.render.width) / double(scene.render.height);
  double farthest = 0.0;
  for (const SequenceFrame& frame : plan.frames)
    farthest = std::max(farthest, cameraView(frame.pose, plan.fovY, aspect, setup.swept).depth.far);
  return farthest;
}

/// The pose files of the whole sequence (naming each frame's depth and mask files when they are
/// written) and, with masks, objects.json: the same bytes from every slice.
void writeSequencePoses(const SequenceOptions& options, const scene::Scene& scene, const SequencePlan& plan) {
  const SurfaceOptions& surface = options.surface;
  std::vector<camera::PosedImage> images;
  for (std::size_t k = 0; k < plan.frames.size(); ++k) {
    const std::string name = frameFileName(k);
    images.push_back({name, plan.frames[k].pose, depthFileFor(name, surface), maskFileFor(name, surface)});
  }
  const std::optional<double> depthUnit =
      surface.depthPngScale ? std::optional<double>(1.0 / *surface.depthPngScale) : std::nullopt;
  const camera::Intrinsics intrinsics = camera::pinholeIntrinsics(scene.render.width, scene.render.height, plan.fovY);
  writePoseFiles(options.output, options.poses, intrinsics, images, depthUnit);
  if (surface.outputs.mask)
    base::writeTextOutput((fs::path(options.output) / "objects.json").string(), objectsJson(scene));
}

/// The frames of `range` still to render (with resume, those not yet whole, after removing a
/// killed run's temporaries), every one of their paths checked before the first is drawn: a
/// folder, a block device or an input where a frame should go fails now, not after hours.
std::vector<std::size_t> framesToRender(const scene::Scene& scene, const SequenceOptions& options,
                                        const FrameRange& range) {
  const fs::path dir(options.output);
  std::vector<std::size_t> todo;
  if (options.resume) removeStaleTemporaries(dir, range);
  for (std::size_t k = range.begin; k < range.end; ++k)
    if (!options.resume ||
        !isWholeFrame(framePathsOf(dir, k, options.surface), scene.render.width, scene.render.height))
      todo.push_back(k);
  for (const std::size_t k : todo)
    for (const std::string& path : framePathsOf(dir, k, options.surface)) base::resolveOutput(path);
  if (options.surface.outputs.mask) base::resolveOutput((dir / "objects.json").string());
  return todo;
}

/// The frame times of the scene's glTF animations played through at `fps`; empty when nothing
/// is animated.
std::vector<double> animationClock(const SceneSetup& setup, double fps) {
  const std::optional<AnimationSpan> span = setup.posing.animationSpan();
  return span ? clockTimes(span->start, span->end, fps, "animation") : std::vector<double>{};
}

}  // namespace

void runSequence(const scene::Scene& scene, const SequenceOptions& options, const Planner& planner,
                 SequenceProgress& progress) {
  const SurfaceOptions& surface = options.surface;
  checkOutputFolder(options.output);
  StageTimings stages;
  const SceneSetup setup = setUpScene(scene, gpu::contextOptionsFromEnvironment(options.device), &stages,
                                      MeshUse::ManyFrames, surface.outputs.surface());
  const SequencePlan plan = planner(scene, setup);
  const std::size_t count = plan.frames.size();
  const FrameRange range = options.range ? resolveFrameRange(*options.range, count) : FrameRange{0, count};
  checkSurfaceLimits(surface, farthestDepth(scene, setup, plan),
                     camera::pinholeIntrinsics(scene.render.width, scene.render.height, plan.fovY),
                     scene.meshes.size());
  // The targets before the folder: a size the device cannot hold leaves nothing behind.
  const auto start = std::chrono::steady_clock::now();
  FrameTarget target = sceneTarget(scene);
  target.surfacePass = surface.outputs.surface();
  target.rayDepth = surface.rayDepth;
  const auto renderer = makeFrameRenderer(setup, scene, target);
  stages.emplace_back("target, pipelines, shader compile", base::millisecondsSince(start));
  base::throwIfInterrupted("; nothing was written");
  makeOutputFolder(options.output);

  const std::vector<std::size_t> todo = framesToRender(scene, options, range);
  writeSequencePoses(options, scene, plan);
  image::PngOptions png;
  png.alpha = scene.background.a < 1.0f;
  FrameWriter writer(png, surface);
  progress.start(todo.size(), (range.end - range.begin) - todo.size());
  const FrameRun run = renderFramesOrSayHowFar({scene, options, setup, plan, *renderer, writer, progress}, todo);
  progress.finish();
  if (options.timings) {
    printSequenceTimings(stages, run, writer.frameMs());
    run.resident.print();
    std::fprintf(stderr, "%s\n", describeMemory(setup.memory, true).c_str());
  }
  printWarnings(setup);
}

void runTurntable(const scene::Scene& scene, const SequenceOptions& options, std::optional<std::size_t> frames,
                  double fps, SequenceProgress& progress) {
  // 36 frames, or as many as the animation's clock gives when the scene plays one.
  runSequence(
      scene, options,
      [frames, fps](const scene::Scene& s, const SceneSetup& setup) {
        const std::vector<double> times = animationClock(setup, fps);
        return turntablePlan(s, setup.extent, frames.value_or(times.empty() ? 36 : times.size()), times);
      },
      progress);
}

void runFlythrough(const scene::Scene& scene, const SequenceOptions& options, double fps,
                   const std::optional<camera::OrientationMethod>& interp, SequenceProgress& progress) {
  // A fly-through does not depend on the meshes: checked before any GPU work.
  if (scene.flythrough) flythroughPlan(scene, fps, interp);
  runSequence(
      scene, options,
      [&](const scene::Scene& s, const SceneSetup& setup) {
        if (s.flythrough) return flythroughPlan(s, fps, interp);
        const std::vector<double> times = animationClock(setup, fps);
        if (times.empty())
          throw InputError("the scene has no \"flythrough\" section to follow and plays no glTF animation");
        return stillCameraPlan(s, setup.extent, times);
      },
      progress);
}

void runGltfCameraFlythrough(const scene::Scene& scene, const SequenceOptions& options, const std::string& camera,
                             double fps, SequenceProgress& progress) {
  const GltfCameraPath path(scene, camera);
  runSequence(
      scene, options,
      [&](const scene::Scene&, const SceneSetup& setup) {
        const std::vector<double> times = animationClock(setup, fps);
        SequencePlan plan;
        plan.fovY = path.fovY();
        for (const double t : times.empty() ? std::vector<double>{0.0} : times) plan.frames.push_back({t, path.at(t)});
        return plan;
      },
      progress);
}

void runViews(const scene::Scene& scene, const SequenceOptions& options, const camera::ViewSamplingOptions& sampling,
              SequenceProgress& progress) {
  runSequence(
      scene, options,
      [&sampling](const scene::Scene& s, const SceneSetup& setup) { return viewsPlan(s, setup.extent, sampling); },
      progress);
}

}  // namespace orbit::render
