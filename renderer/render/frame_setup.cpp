#include "render/frame_setup.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "image/srgb.hpp"
#include "math/axis_angle.hpp"

namespace orbit::render {
namespace {

// A headlight: from just above and to the left of the camera, so that faces toward the viewer
// are lit and shapes still read (a light exactly along the view flattens them).
constexpr math::Vec3 kHeadlightInView{0.3, -0.4, -1.0};
constexpr float kAmbient = 0.04f;

}  // namespace

math::RigidTransform instanceTransform(const scene::MeshInstance& instance, double time) {
  math::Quat rotation = instance.orientation;
  if (instance.spin)
    rotation = math::toQuat(math::AxisAngle{instance.spin->axis, math::radians(instance.spin->degPerSecond * time)}) *
               rotation;
  return math::RigidTransform{glm::normalize(rotation), instance.position, instance.scale};
}

SceneExtent sceneExtent(std::span<const gpu::GeometryObject> objects,
                        std::span<const math::AffineTransform> transforms) {
  // Pose every vertex in double (cheap next to loading the file), twice: once for the box, once
  // for the farthest vertex from its centre.
  const auto forEachVertex = [&](const auto& visit) {
    for (std::size_t i = 0; i < objects.size(); ++i)
      for (const glm::vec3& p : objects[i].mesh->positions)
        visit(transforms[i].linear * math::Vec3(p) + transforms[i].translation);
  };
  SceneExtent extent;
  forEachVertex([&](const math::Vec3& p) { extent.box.add(glm::vec3(p)); });
  if (extent.box.empty()) return extent;
  extent.center = math::Vec3(extent.box.center());
  double farthest2 = 0.0;
  forEachVertex(
      [&](const math::Vec3& p) { farthest2 = std::max(farthest2, glm::dot(p - extent.center, p - extent.center)); });
  extent.radius = std::sqrt(farthest2);
  return extent;
}

camera::Bookmark orbitView(const scene::CameraSettings& settings, const SceneExtent& extent, double aspect) {
  const double fovY = math::radians(settings.fovDeg);
  const math::Quat orientation = settings.orientation
                                     ? glm::normalize(*settings.orientation)
                                     : camera::orbitOrientation(math::radians(settings.azimuthDeg),
                                                                math::radians(settings.elevationDeg), settings.up);
  const math::Vec3 center = extent.center;
  const double radius = extent.radius > 0.0 ? extent.radius : 1.0;
  const math::Vec3 target = settings.target.value_or(center);
  // The sphere around the target that holds the scene's bounding sphere.
  const double reach = glm::length(center - target) + radius;
  const double distance = settings.distance.value_or(camera::fitDistance(reach, fovY, aspect));
  return camera::Bookmark{target, distance, orientation};
}

CameraView resolveCamera(const scene::CameraSettings& settings, const SceneExtent& extent, double aspect) {
  return cameraView(camera::pose(orbitView(settings, extent, aspect)), math::radians(settings.fovDeg), aspect, extent);
}

CameraView cameraView(const camera::Pose& pose, double fovY, double aspect, const SceneExtent& extent) {
  CameraView view;
  view.pose = pose;
  view.fovY = fovY;
  view.depth = camera::depthRange(pose, extent.center, extent.radius > 0.0 ? extent.radius : 1.0);
  view.viewProjection = camera::perspective(fovY, aspect, view.depth.near, view.depth.far) * camera::viewMatrix(pose);
  return view;
}

namespace {

/// A bound on the largest factor by which `m` stretches a vector (its largest singular value):
/// the square root of Gershgorin's bound on the largest eigenvalue of mᵀm, its largest absolute
/// row sum. Never below the true value, and equal to it for a scaled rotation (mᵀm = s²I).
double stretch(const math::Mat3& m) {
  const math::Mat3 g = glm::transpose(m) * m;
  double largest = 0.0;
  for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(g[0][r]) + std::abs(g[1][r]) + std::abs(g[2][r]));
  return std::sqrt(largest);
}

}  // namespace

SceneExtent sweptExtent(const scene::Scene& scene, std::span<const gpu::GeometryObject> objects,
                        const ScenePosing& posing) {
  // Each part's reach from its mesh's origin, then each entry's from its position over the
  // sampled times; the result is the box of the entries' spheres and the sphere around its
  // centre that holds them all.
  std::vector<double> reach(objects.size(), 0.0);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    double farthest2 = 0.0;
    for (const glm::vec3& p : objects[i].mesh->positions)
      farthest2 = std::max(farthest2, glm::dot(math::Vec3(p), math::Vec3(p)));
    reach[i] = std::sqrt(farthest2);
  }
  const std::vector<double> times = posing.extentTimes();
  const double grow = times.size() > 1 ? 1.05 : 1.0;
  std::vector<double> entryReach(scene.meshes.size(), 0.0);
  for (const double t : times) {
    const std::vector<math::AffineTransform> parts = posing.partTransforms(t);
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const double r = glm::length(parts[i].translation) + stretch(parts[i].linear) * reach[i];
      entryReach[posing.entryOf(i)] = std::max(entryReach[posing.entryOf(i)], r * grow);
    }
  }
  std::vector<std::pair<math::Vec3, double>> spheres;
  SceneExtent extent;
  for (std::size_t e = 0; e < scene.meshes.size(); ++e) {
    const scene::MeshInstance& instance = scene.meshes[e];
    const double r = instance.scale * entryReach[e];
    spheres.emplace_back(instance.position, r);
    extent.box.add(glm::vec3(instance.position - r));
    extent.box.add(glm::vec3(instance.position + r));
  }
  if (extent.box.empty()) return extent;
  extent.center = math::Vec3(extent.box.center());
  for (const auto& [c, r] : spheres) extent.radius = std::max(extent.radius, glm::length(c - extent.center) + r);
  return extent;
}

std::uint32_t frameLightCount(const scene::Scene& scene) {
  return scene.lights.empty() ? 1u : static_cast<std::uint32_t>(scene.lights.size());
}

gpu::FrameParams frameParams(const scene::Scene& scene, const ScenePosing& posing, const CameraView& view, double time) {
  gpu::FrameParams frame;
  frame.viewProjection = view.viewProjection;
  frame.eye = view.pose.position;
  frame.viewAxis = view.pose.forward();
  frame.depthRange = glm::vec2(float(view.depth.near), float(view.depth.far));
  if (scene.lights.empty()) {
    frame.lights.push_back({glm::vec3(glm::normalize(view.pose.orientation * kHeadlightInView)), glm::vec3(1.0f)});
  } else {
    for (const scene::Light& light : scene.lights)
      frame.lights.push_back(
          {glm::vec3(glm::normalize(light.direction)), image::linearFromSrgb(light.color) * light.intensity});
  }
  frame.ambient = glm::vec3(kAmbient);
  // Premultiplied, as the renderer expects for a see-through background.
  frame.clear = glm::vec4(image::linearFromSrgb(glm::vec3(scene.background)) * scene.background.a, scene.background.a);
  frame.transforms = posing.transforms(time);
  return frame;
}

}  // namespace orbit::render
