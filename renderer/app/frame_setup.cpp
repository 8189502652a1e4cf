#include "app/frame_setup.hpp"

#include <algorithm>

#include "image/srgb.hpp"
#include "math/axis_angle.hpp"

namespace orbit::app {
namespace {

glm::vec3 linear(const glm::vec3& srgb) {
  return {image::linearFromSrgb(srgb.r), image::linearFromSrgb(srgb.g), image::linearFromSrgb(srgb.b)};
}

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

scene::Bounds worldBounds(const scene::Scene& scene, const std::map<std::string, scene::Mesh>& meshes, double time) {
  scene::Bounds world;
  for (const scene::MeshInstance& instance : scene.meshes) {
    const scene::Bounds local = meshes.at(instance.source).bounds();
    if (local.empty()) continue;
    const math::RigidTransform t = instanceTransform(instance, time);
    for (int corner = 0; corner < 8; ++corner) {
      const math::Vec3 p{corner & 1 ? local.max.x : local.min.x, corner & 2 ? local.max.y : local.min.y,
                         corner & 4 ? local.max.z : local.min.z};
      world.add(glm::vec3(t.scale * (t.rotation * p) + t.translation));
    }
  }
  return world;
}

CameraView resolveCamera(const scene::CameraSettings& settings, const scene::Bounds& bounds, double aspect) {
  CameraView view;
  view.fovY = math::radians(settings.fovDeg);
  const math::Quat orientation =
      settings.orientation ? glm::normalize(*settings.orientation)
                           : camera::orbitOrientation(math::radians(settings.azimuthDeg),
                                                      math::radians(settings.elevationDeg), settings.up);
  const math::Vec3 center = bounds.empty() ? math::Vec3(0.0) : math::Vec3(bounds.center());
  const double radius = bounds.empty() ? 1.0 : std::max(double(bounds.radius()), 1e-6);
  const math::Vec3 target = settings.target.value_or(center);
  // The sphere around the target that holds the scene's bounding sphere.
  const double reach = glm::length(center - target) + radius;
  const double distance = settings.distance.value_or(camera::fitDistance(reach, view.fovY, aspect));
  view.pose = camera::orbitPose(target, distance, orientation);
  view.depth = camera::depthRange(view.pose, center, radius);
  view.viewProjection =
      camera::perspective(view.fovY, aspect, view.depth.near, view.depth.far) * camera::viewMatrix(view.pose);
  return view;
}

gpu::FrameParams frameParams(const scene::Scene& scene, const CameraView& view, double time) {
  gpu::FrameParams frame;
  frame.viewProjection = view.viewProjection;
  frame.eye = view.pose.position;
  if (scene.lights.empty()) {
    frame.lights.push_back({glm::vec3(glm::normalize(view.pose.orientation * kHeadlightInView)), glm::vec3(1.0f)});
  } else {
    for (const scene::Light& light : scene.lights)
      frame.lights.push_back({glm::vec3(glm::normalize(light.direction)), linear(light.color) * light.intensity});
  }
  frame.ambient = glm::vec3(kAmbient);
  frame.clear = glm::vec4(linear(glm::vec3(scene.background)), scene.background.a);
  for (const scene::MeshInstance& instance : scene.meshes) frame.transforms.push_back(instanceTransform(instance, time));
  return frame;
}

}  // namespace orbit::app
