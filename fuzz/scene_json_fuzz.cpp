// Fuzz target: scene files (scene/scene_json.hpp), and the fly-through a scene describes. Any
// text either is refused with an InputError or gives a scene whose values keep the ranges
// scene_json.hpp documents, and whose fly-through poses are finite and unit wherever sampled.
// Mutations also grow depth and counts (grow_mutator.hpp).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "grow_mutator.hpp"
#include "render/sequence_plan.hpp"
#include "scene/scene_json.hpp"

namespace {

using orbit::fuzz::finite;
using orbit::fuzz::require;
using orbit::fuzz::requireUnit;

void checkScene(const orbit::scene::Scene& scene) {
  require(!scene.meshes.empty(), "a scene without meshes");
  for (const orbit::scene::MeshInstance& m : scene.meshes) {
    require(!m.source.empty(), "a mesh without a source");
    require(finite(m.position), "a non-finite mesh position");
    requireUnit(m.orientation, "a non-unit mesh orientation");
    require(std::isfinite(m.scale) && m.scale > 0.0, "a mesh scale that is not positive");
    if (m.spin) require(std::abs(glm::length(m.spin->axis) - 1.0) < 1e-9, "a spin axis that is not unit");
  }
  const orbit::scene::CameraSettings& c = scene.camera;
  require(c.fovDeg > 0.0 && c.fovDeg < 180.0, "a field of view out of range");
  require(c.elevationDeg >= -90.0 && c.elevationDeg <= 90.0, "an elevation out of range");
  require(!c.distance || (std::isfinite(*c.distance) && *c.distance > 0.0), "a camera distance that is not positive");
  if (c.orientation) requireUnit(*c.orientation, "a non-unit camera orientation");
  for (const orbit::scene::Light& l : scene.lights) {
    require(std::abs(glm::length(l.direction) - 1.0) < 1e-9, "a light direction that is not unit");
    require(l.intensity >= 0.0f, "a negative light intensity");
  }
  const orbit::scene::RenderSettings& r = scene.render;
  require(r.width >= 1 && r.width <= orbit::scene::kMaxImageSize && r.height >= 1 &&
              r.height <= orbit::scene::kMaxImageSize,
          "a render size out of range");
  require(r.samples == 1 || r.samples == 4, "a sample count other than 1 or 4");
}

void checkFlythrough(const orbit::scene::Scene& scene) {
  const orbit::camera::FlythroughPath path = orbit::render::scenePath(scene, std::nullopt);
  const double t0 = path.startTime(), t1 = path.endTime();
  require(t1 > t0, "a fly-through that does not move forward in time");
  constexpr int kSamples = 16;
  for (int i = 0; i <= kSamples; ++i) {
    const orbit::camera::Pose pose = path.at(t0 + (t1 - t0) * i / kSamples);
    requireUnit(pose.orientation, "a non-unit fly-through orientation");
    require(finite(pose.position), "a non-finite fly-through position");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // A folder that does not exist: relative OBJ paths are refused without touching the disk.
    const orbit::scene::Scene scene = orbit::scene::parseSceneText(text, "fuzz.json", "/nonexistent/orbit-fuzz");
    checkScene(scene);
    if (scene.flythrough) checkFlythrough(scene);
  } catch (const orbit::InputError&) {
  }
  return 0;
}
