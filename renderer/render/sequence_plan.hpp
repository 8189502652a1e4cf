#pragma once
// Which frames a sequence command renders and where its camera is for each: pure functions of
// the scene and the options, so that every slice of a split run (--frames-range) computes the
// same poses and file names as the whole run.
//   - Turntable: the camera of the scene (azimuth, elevation or orientation; "auto" target and
//     distance from the scene at time 0) turned about the world up axis through the target by
//     360°·k/N for frame k of N: C_k = R_up(360°·k/N) · C_0. The scene stays at time 0, or, when
//     it plays a glTF animation, frame k is at the animation's start + k/fps.
//   - A scene that plays a glTF animation and has no fly-through: `orbit flythrough` keeps the
//     scene's camera still and renders the animation's whole span at fps.
//   - Fly-through: the scene's "flythrough" keys (look_at resolved with the camera's up axis)
//     sampled at t_k = t_first + k / fps, from the first key's time up to and including the
//     last frame time not past the last key; the scene is animated at t_k (spins turn).
// Frame k is written to frame_%04d.png (more digits past 9999).

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "camera/flythrough_path.hpp"
#include "camera/view_sampling.hpp"
#include "render/frame_setup.hpp"
#include "render/option_error.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// The most frames (or views) one sequence may have.
inline constexpr std::size_t kMaxFrames = 1'000'000;

struct SequenceFrame {
  double time = 0.0;  ///< scene time, seconds
  camera::Pose pose;
};

struct SequencePlan {
  std::vector<SequenceFrame> frames;
  double fovY = 0.0;  ///< radians, vertical
};

/// Frame times on a clock: start + k/fps for k = 0, 1, ... up to the last not past `end`
/// (floor((end - start)·fps) + 1 frames; a frame short of `end` by a few float roundings of the
/// times counts, as glTF's float key times round, up to a hundredth of a frame). Throws
/// OptionError (Option::FrameRate) for a frame rate that is not positive or that makes more than
/// kMaxFrames frames; `what` names the span in that message.
std::vector<double> clockTimes(double start, double end, double fps, const std::string& what);

/// `frames` views around the scene (frames >= 1). `times`: the scene time of each frame (a
/// glTF animation's clock; the last repeats when there are fewer than frames); empty: time 0.
SequencePlan turntablePlan(const scene::Scene& scene, const SceneExtent& extent, std::size_t frames,
                           const std::vector<double>& times = {});

/// The scene's own camera, still, at each of `times`: a glTF animation played through.
SequencePlan stillCameraPlan(const scene::Scene& scene, const SceneExtent& extent, const std::vector<double>& times);

/// Views sampled around the scene's target (camera/view_sampling.hpp): view k looks at the
/// target (plus its jitter) from azimuth and elevation of sample k about the scene's up axis, at
/// its distance, rolled about its view axis. `distance` in the options of 0 (both ends) means
/// the scene camera's own distance ("auto": the one that frames the scene). The scene stays at
/// time 0.
SequencePlan viewsPlan(const scene::Scene& scene, const SceneExtent& extent, camera::ViewSamplingOptions options);

/// The scene's fly-through sampled at `fps` (> 0), with the orientation interpolation `interp`
/// when given instead of the scene's. Throws InputError when the
/// scene has no flythrough section or a look_at key looks at its own position.
SequencePlan flythroughPlan(const scene::Scene& scene, double fps,
                            const std::optional<camera::OrientationMethod>& interp);

/// The scene's fly-through as a camera path (look_at keys resolved with the camera's up axis),
/// with `interp` instead of the scene's orientation interpolation when given. Throws
/// InputError when the scene has none or a look_at key looks at its own position.
camera::FlythroughPath scenePath(const scene::Scene& scene, const std::optional<camera::OrientationMethod>& interp);

/// A half-open slice [begin, end) of a sequence's frames.
struct FrameRange {
  std::size_t begin = 0;
  std::size_t end = 0;
};

/// A slice asked for: frames begin..end-1, or to the sequence's end when there is no end.
struct FrameRangeRequest {
  std::size_t begin = 0;
  std::optional<std::size_t> end;
};

/// The slice `request` of a sequence of `count` frames. An end past the sequence's is cut to
/// `count`, so that a job array can give every task the same slice length. Throws OptionError
/// (Option::FrameRange) when it starts at or past the end, or is empty.
FrameRange resolveFrameRange(const FrameRangeRequest& request, std::size_t count);

/// "frame_0000.png" for frame 0.
std::string frameFileName(std::size_t index);

}  // namespace orbit::render
