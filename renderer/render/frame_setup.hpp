#pragma once
// From a scene and its loaded meshes to what one frame needs: each instance's transform at time
// t (orientation, then spin; scale; position), the world bounds they occupy, the camera that
// docs/design.md's camera geometry puts there ("auto" target and distance from those bounds), and the
// lights in linear colour (a headlight when the scene has none).

#include <span>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "camera/orbit_controller.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "math/vertex_transform.hpp"
#include "gpu/scene_geometry.hpp"
#include "render/scene_posing.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// p' = scale · R(t) · p + position with R(t) = spin(t) · orientation: the spin turns the
/// object about its axis (world space, through the object's origin) at deg_per_s.
math::RigidTransform instanceTransform(const scene::MeshInstance& instance, double time);

/// Where the scene's posed vertices lie at `time`: their exact axis-aligned box, and the sphere
/// around the box's centre that holds every vertex (tighter than the box's own circumscribed
/// sphere: a sphere or a teapot fills its box's corners poorly).
struct SceneExtent {
  scene::Bounds box;
  math::Vec3 center{0.0};
  double radius = 0.0;  ///< 0 for an empty scene
};
/// `objects` posed by `transforms` (one each).
SceneExtent sceneExtent(std::span<const gpu::GeometryObject> objects, std::span<const math::AffineTransform> transforms);

/// A sphere that holds the scene at every time: each entry's parts, placed within the entry by
/// posing's partTransforms() at each of its extentTimes(), stay within scale·(their reach) of
/// the entry's position however its spin turns them. Animated entries grow by 5% (a spline
/// between the sampled times may go a little further). Looser than sceneExtent(), and one for
/// all times, so one depth range serves every frame of an animated sequence.
SceneExtent sweptExtent(const scene::Scene& scene, std::span<const gpu::GeometryObject> objects,
                        const ScenePosing& posing);

struct CameraView {
  camera::Pose pose;
  double fovY = 0.0;  ///< radians
  camera::DepthRange depth{0.1, 100.0};
  math::Mat4 viewProjection{1.0};
};

/// The orbit the camera of `settings` sits on for an image of `aspect` (width / height): its
/// target ("auto": the extent's centre), its distance ("auto": the extent's sphere, grown to be
/// centred on the target, fitted in the narrower field of view) and its orientation C.
camera::Bookmark orbitView(const scene::CameraSettings& settings, const SceneExtent& extent, double aspect);

/// The camera of `settings` for an image of `aspect` (width / height): "auto" target is the
/// extent's centre, "auto" distance fits its sphere (grown to be centred on the target) in the
/// narrower field of view.
CameraView resolveCamera(const scene::CameraSettings& settings, const SceneExtent& extent, double aspect);

/// The view from `pose` for an image of `aspect`, with near and far planes holding `extent`'s
/// sphere.
CameraView cameraView(const camera::Pose& pose, double fovY, double aspect, const SceneExtent& extent);

/// Everything the renderer needs for the frame at `time`: `posing` gives the objects' transforms.
gpu::FrameParams frameParams(const scene::Scene& scene, const ScenePosing& posing, const CameraView& view, double time);

/// How many lights frameParams gives every frame of `scene`: its own, or the one headlight.
std::uint32_t frameLightCount(const scene::Scene& scene);

}  // namespace orbit::render
