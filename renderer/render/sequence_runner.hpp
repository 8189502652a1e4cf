#pragma once
// Image sequences (turntable, fly-through, views), DIR/frame_0000.png onward, with the camera
// pose of every frame (pose_files.hpp). The device, geometry, pipelines and buffers are made
// once per run; each frame's files are encoded while the next one renders (frame_writer.hpp).
//   - The output folder: checked before any GPU work (the nearest folder that exists on its
//     path must be writable), made only once the first frame can be drawn, so that a run that
//     fails early leaves no empty folder.
//   - A slice (FrameRangeRequest) renders frames A..B-1 only, with the names and poses of the
//     whole run, so that a job array can split one sequence over many processes or machines.
//   - Resume skips frames already written whole (every file of the frame complete, of the
//     right size and kind). Frames are written atomically, so a killed run leaves whole frames
//     or none; a kill that allows no clean-up (SIGKILL) can leave a hidden temporary file, which
//     a resumed run removes for the frames of its own slice.
//   - SIGINT and SIGTERM (base/interrupt.hpp) stop it between frames, and say how far it got.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "base/error.hpp"
#include "camera/view_sampling.hpp"
#include "render/pose_files.hpp"
#include "render/scene_setup.hpp"
#include "render/sequence_plan.hpp"
#include "render/surface_outputs.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// What a front end shows of a run's progress (the command line's progress line).
class SequenceProgress {
 public:
  virtual ~SequenceProgress() = default;
  /// `todo` frames to render in this run; `skipped` more were already whole (resume).
  virtual void start(std::size_t todo, std::size_t skipped) = 0;
  virtual void frameDone() = 0;
  virtual void finish() = 0;
};

/// A run stopped by a signal between frames (or between a large frame's draw parts): the frames
/// it wrote are whole, the one in flight was renamed into place whole or removed, and the pose
/// files are right; a resumed run renders the rest.
class SequenceInterrupted : public Interrupted {
 public:
  using Interrupted::Interrupted;
};

struct SequenceOptions {
  std::string output;  ///< the folder (created when missing)
  PoseFormats poses{true, true};
  SurfaceOptions surface;
  std::string device;  ///< the device to pick (gpu::contextOptionsFromEnvironment)
  std::optional<FrameRangeRequest> range;
  bool resume = false;
  bool timings = false;  ///< where the time went, on stderr
};

/// The frames of a run, planned once the scene is loaded (its extent and animations known).
using Planner = std::function<SequencePlan(const scene::Scene&, const SceneSetup&)>;

/// Renders the frames `planner` plans. Throws InputError (an option that does not fit what was
/// planned is an OptionError: render/option_error.hpp), Interrupted (SequenceInterrupted once
/// frames are being written), or runtime errors.
void runSequence(const scene::Scene& scene, const SequenceOptions& options, const Planner& planner,
                 SequenceProgress& progress);

/// Turntable: `frames` views (default 36, or one per frame of the animation's clock at `fps`).
void runTurntable(const scene::Scene& scene, const SequenceOptions& options, std::optional<std::size_t> frames,
                  double fps, SequenceProgress& progress);

/// Fly-through: the scene's "flythrough" keys at `fps` (with `interp` instead of its orientation
/// interpolation when given), or its glTF animation from its still camera when it has none.
void runFlythrough(const scene::Scene& scene, const SequenceOptions& options, double fps,
                   const std::optional<camera::OrientationMethod>& interp, SequenceProgress& progress);

/// Fly-through from a glTF camera node (render/gltf_camera.hpp) over the animation's clock.
void runGltfCameraFlythrough(const scene::Scene& scene, const SequenceOptions& options, const std::string& camera,
                             double fps, SequenceProgress& progress);

/// Views sampled around the scene (camera/view_sampling.hpp).
void runViews(const scene::Scene& scene, const SequenceOptions& options, const camera::ViewSamplingOptions& sampling,
              SequenceProgress& progress);

}  // namespace orbit::render
