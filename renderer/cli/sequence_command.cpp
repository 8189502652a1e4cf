#include "cli/sequence_command.hpp"

#include <optional>
#include <tuple>
#include <utility>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "camera/flythrough_path.hpp"
#include "camera/view_sampling.hpp"
#include "cli/progress.hpp"
#include "render/scene_loading.hpp"
#include "render/sequence_runner.hpp"

namespace orbit::cli {
namespace {

/// The progress line of cli/progress.hpp, made when the run knows how many frames it renders.
class ProgressLine final : public render::SequenceProgress {
 public:
  ProgressLine(bool quiet, std::string dir) : quiet_(quiet), dir_(std::move(dir)) {}
  void start(std::size_t todo, std::size_t skipped) override {
    line_.emplace(Progress::styleFor(quiet_), todo, skipped, dir_);
  }
  void frameDone() override { line_->frameDone(); }
  void finish() override { line_->finish(); }

 private:
  bool quiet_;
  std::string dir_;
  std::optional<Progress> line_;
};

/// The options every sequence command shares, checked before any file is read.
render::SequenceOptions sequenceOptions(const SequenceArgs& args) {
  render::SequenceOptions o;
  o.poses = parsePoseFormats(args.poses);
  o.surface = surfaceOptions(args.surface);
  if (args.framesRange) o.range = parseFrameRange(*args.framesRange);
  if (args.output.empty()) throw InputError("-o DIR: an output directory is required");
  o.output = args.output;
  o.device = args.device;
  o.resume = args.resume;
  o.timings = args.timings;
  return o;
}

/// The scene named on the command line, with the command line's overrides.
scene::Scene commandScene(const SequenceArgs& args) {
  scene::Scene scene = render::loadScene(args.scene);
  applyOverrides(scene, args.overrides);
  return scene;
}

double positiveFps(const std::string& text) {
  const double fps = base::parseNumber(text, "--fps");
  if (!(fps > 0.0)) throw InputError("--fps must be a positive number");
  return fps;
}

/// --interp: slerp, squad or euler:SEQ.
camera::OrientationMethod interpolation(const std::string& text) {
  try {
    return camera::OrientationMethod::parse(text);
  } catch (const InputError& e) {
    throw InputError(std::string("--interp: ") + e.what());
  }
}

/// Runs `work` with the sequence's progress line; an option render/ refuses is told as its flag's fault.
template <class Work>
void runWithProgress(const SequenceArgs& args, Work&& work) {
  ProgressLine progress(args.quiet, args.output);
  const TypedOptions typed{args.framesRange, args.fps, args.surface.depthPngScale, args.surface.outputs, args.camera};
  try {
    withFlags(typed, [&] { work(progress); });
  } catch (const render::SequenceInterrupted& e) {
    throw Interrupted(e.signal(), std::string(e.what()) + " (--resume renders the rest)");
  }
}

}  // namespace

void runTurntable(const SequenceArgs& args) {
  scene::Scene scene = commandScene(args);
  const std::optional<std::size_t> frames =
      args.frames ? std::optional<std::size_t>(base::parseWholeNumber(*args.frames, "--frames", 1, render::kMaxFrames))
                  : std::nullopt;
  const double fps = positiveFps(args.fps);
  const render::SequenceOptions options = sequenceOptions(args);
  runWithProgress(args, [&](ProgressLine& p) { render::runTurntable(scene, options, frames, fps, p); });
}

void runFlythrough(const SequenceArgs& args) {
  scene::Scene scene = commandScene(args);
  const double fps = positiveFps(args.fps);
  if (args.camera) {
    // The glTF camera's node over the animation's clock: it replaces the scene's fly-through.
    refuseCameraOverrides(args.overrides, *args.camera);
    if (args.interp) throw InputError("--interp: a glTF camera (--camera) moves as its animation says");
  }
  const std::optional<camera::OrientationMethod> interp =
      args.interp ? std::optional(interpolation(*args.interp)) : std::nullopt;
  const render::SequenceOptions options = sequenceOptions(args);
  runWithProgress(args, [&](ProgressLine& p) {
    if (args.camera) {
      render::runGltfCameraFlythrough(scene, options, *args.camera, fps, p);
    } else {
      render::runFlythrough(scene, options, fps, interp, p);
    }
  });
}

namespace {

/// "A:B" into two finite numbers, or "D" into D twice when `single` allows it.
std::pair<double, double> parseRange(const std::string& text, const std::string& option, bool single) {
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    if (!single) throw InputError(option + " '" + text + "': expected MIN:MAX");
    const double v = base::parseNumber(text, option);
    return {v, v};
  }
  return {base::parseNumber(text.substr(0, colon), option), base::parseNumber(text.substr(colon + 1), option)};
}

/// --distance D or MIN:MAX.
void parseViewDistance(const std::string& text, camera::ViewSamplingOptions& o) {
  std::tie(o.minDistance, o.maxDistance) = parseRange(text, "--distance", true);
  if (!(o.minDistance > 0.0)) throw InputError("--distance '" + text + "': must be positive");
  if (o.minDistance > o.maxDistance) throw InputError("--distance '" + text + "': MIN is above MAX");
}

camera::ViewSamplingOptions viewSamplingOptions(const ViewsArgs& v) {
  camera::ViewSamplingOptions o;
  try {
    o.method = camera::parseViewSampling(v.sampling);
  } catch (const InputError& e) {
    throw InputError(std::string("--sampling: ") + e.what());
  }
  o.count = static_cast<std::size_t>(base::parseWholeNumber(v.count, "--count", 1, render::kMaxFrames));
  const auto [e0, e1] = parseRange(v.elevation, "--elevation", false);
  if (e0 < -90.0 || e1 > 90.0) throw InputError("--elevation '" + v.elevation + "': from -90 to 90 degrees");
  if (e0 > e1) throw InputError("--elevation '" + v.elevation + "': MIN is above MAX");
  o.minElevation = math::radians(e0);
  o.maxElevation = math::radians(e1);
  o.minDistance = o.maxDistance = 0.0;  // the scene camera's (render::viewsPlan)
  if (v.distance) parseViewDistance(*v.distance, o);
  const double roll = base::parseNumber(v.rollJitter, "--roll-jitter");
  const double shift = base::parseNumber(v.targetJitter, "--target-jitter");
  if (roll < 0.0 || roll > 180.0) throw InputError("--roll-jitter '" + v.rollJitter + "': from 0 to 180 degrees");
  if (shift < 0.0) throw InputError("--target-jitter '" + v.targetJitter + "': must be zero or positive");
  o.rollJitter = math::radians(roll);
  o.targetJitter = shift;
  o.seed = base::parseWholeNumber(v.seed, "--seed", 0, std::uint64_t{1} << 53);
  return o;
}

}  // namespace

void runViews(const SequenceArgs& args) {
  const camera::ViewSamplingOptions sampling = viewSamplingOptions(args.views);  // bad options before any file
  const scene::Scene scene = commandScene(args);
  const render::SequenceOptions options = sequenceOptions(args);
  runWithProgress(args, [&](ProgressLine& p) { render::runViews(scene, options, sampling, p); });
}

}  // namespace orbit::cli
