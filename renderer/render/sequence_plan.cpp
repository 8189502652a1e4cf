#include "render/sequence_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "base/error.hpp"
#include "camera/flythrough_path.hpp"
#include "math/axis_angle.hpp"
#include "math/frame.hpp"
#include "math/quaternion.hpp"

namespace orbit::render {

std::vector<double> clockTimes(double start, double end, double fps, const std::string& what) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw OptionError(Option::FrameRate, "must be a positive number");
  // A frame a float rounding short of the end counts: glTF stores key times as floats, so 1.3 s
  // is 1.2999999523 there, and 13 intervals at 10 fps must not become 12. The slack is a few
  // float ULPs of the times, in frames, and never a hundredth of a frame.
  const double exact = (end - start) * fps;
  const double slack =
      std::min(0.01, std::max(1e-9, 4.0 * 1.1920929e-7 * std::max(std::abs(start), std::abs(end)) * fps));
  const double intervals = std::floor(exact + slack);
  if (!(intervals < double(kMaxFrames)))
    throw OptionError(Option::FrameRate, "over the " + what + "'s " + std::to_string(end - start) +
                                             " s makes more than " + std::to_string(kMaxFrames) + " frames");
  std::vector<double> times;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(std::max(intervals, 0.0)); ++k)
    times.push_back(start + double(k) / fps);
  return times;
}

SequencePlan turntablePlan(const scene::Scene& scene, const SceneExtent& extent, std::size_t frames,
                           const std::vector<double>& times) {
  if (frames == 0) throw InputError("a turntable needs at least 1 frame");
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const camera::Bookmark start = orbitView(scene.camera, extent, aspect);
  SequencePlan plan;
  plan.fovY = math::radians(scene.camera.fovDeg);
  const math::Vec3 up = glm::normalize(scene.camera.up);
  for (std::size_t k = 0; k < frames; ++k) {
    const double angle = 2.0 * std::numbers::pi * double(k) / double(frames);
    const math::Quat turn = math::toQuat(math::AxisAngle{up, angle});
    const double time = times.empty() ? 0.0 : times[std::min(k, times.size() - 1)];
    plan.frames.push_back({time, camera::orbitPose(start.target, start.distance,
                                                   math::normalize(math::multiply(turn, start.orientation)))});
  }
  return plan;
}

SequencePlan stillCameraPlan(const scene::Scene& scene, const SceneExtent& extent, const std::vector<double>& times) {
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const camera::Pose pose = camera::pose(orbitView(scene.camera, extent, aspect));
  SequencePlan plan;
  plan.fovY = math::radians(scene.camera.fovDeg);
  for (const double t : times) plan.frames.push_back({t, pose});
  return plan;
}

SequencePlan viewsPlan(const scene::Scene& scene, const SceneExtent& extent, camera::ViewSamplingOptions options) {
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const camera::Bookmark start = orbitView(scene.camera, extent, aspect);
  if (options.minDistance == 0.0 && options.maxDistance == 0.0)
    options.minDistance = options.maxDistance = start.distance;
  SequencePlan plan;
  plan.fovY = math::radians(scene.camera.fovDeg);
  const math::Vec3 up = glm::normalize(scene.camera.up);
  for (const camera::SampledView& v : camera::sampleViews(options)) {
    const math::Quat facing = camera::orbitOrientation(v.azimuth, v.elevation, up);
    const math::Quat roll = math::toQuat(math::AxisAngle{{0.0, 0.0, 1.0}, v.roll});  // about the camera's own z
    plan.frames.push_back({0.0, camera::orbitPose(start.target + v.targetOffset, v.distance,
                                                  math::normalize(math::multiply(facing, roll)))});
  }
  return plan;
}

camera::FlythroughPath scenePath(const scene::Scene& scene, const std::optional<camera::OrientationMethod>& interp) {
  if (!scene.flythrough) throw InputError("the scene has no \"flythrough\" section to follow");
  const scene::Flythrough& f = *scene.flythrough;
  std::vector<camera::Keyframe> keys;
  for (std::size_t i = 0; i < f.keys.size(); ++i) {
    const scene::FlythroughKey& k = f.keys[i];
    camera::Keyframe key;
    key.time = k.t;
    key.position = k.position;
    key.longWay = k.longWay;
    if (const auto* q = std::get_if<math::Quat>(&k.orientation)) {
      key.orientation = *q;
    } else {
      const math::Vec3 point = std::get<scene::LookAtPoint>(k.orientation).point;
      if (glm::length(point - k.position) == 0.0)
        throw InputError("flythrough.keys[" + std::to_string(i) +
                         "].orientation.look_at: the point is the key's own position");
      key.orientation = math::lookAt(k.position, point, scene.camera.up);
    }
    keys.push_back(key);
  }
  return camera::FlythroughPath(std::move(keys), interp ? *interp : camera::OrientationMethod::parse(f.interp),
                                camera::parsePositionInterp(f.positionInterp));
}

SequencePlan flythroughPlan(const scene::Scene& scene, double fps,
                            const std::optional<camera::OrientationMethod>& interp) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw OptionError(Option::FrameRate, "must be a positive number");
  const camera::FlythroughPath path = scenePath(scene, interp);
  SequencePlan plan;
  plan.fovY = math::radians(scene.camera.fovDeg);
  for (const double t : clockTimes(path.startTime(), path.endTime(), fps, "fly-through"))
    plan.frames.push_back({t, path.at(t)});
  return plan;
}

FrameRange resolveFrameRange(const FrameRangeRequest& request, std::size_t count) {
  const FrameRange r{request.begin, std::min(request.end.value_or(count), count)};
  if (r.begin >= count)
    throw OptionError(Option::FrameRange,
                      "starts at or past the end of the sequence's " + std::to_string(count) + " frames");
  if (r.begin >= r.end) throw OptionError(Option::FrameRange, "is empty");
  return r;
}

std::string frameFileName(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04zu.png", index);
  return name;
}

}  // namespace orbit::render
