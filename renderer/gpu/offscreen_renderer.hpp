#pragma once
// Renders frames of a SceneGeometry offscreen. A frame is posed (geometry_poser.hpp), drawn in
// the parts of its submission plan (submission_plan.hpp; each part's draws are recorded by
// draw_recorder.hpp, with the pipelines and bindings it owns) into the offscreen target, and
// read back (frame_readback.hpp). The posing, each part and the readback are submissions of
// their own, each waited for, so that the time of each is known.

#include <cstddef>
#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/draw_recorder.hpp"
#include "gpu/frame_params.hpp"
#include "gpu/frame_readback.hpp"
#include "gpu/geometry_poser.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/scene_geometry.hpp"
#include "gpu/shown.hpp"
#include "gpu/submission_plan.hpp"
#include "image/image.hpp"
#include "image/surface_maps.hpp"

namespace orbit::gpu {

struct FrameTimings {
  double poseMs = 0.0;
  double drawMs = 0.0;
  double readbackMs = 0.0;
};

class OffscreenRenderer {
 public:
  /// Throws InputError for a bad size or sample count (see OffscreenTarget). A frame of more
  /// than `trianglesPerSubmission` triangles is drawn in several submissions, each as many whole
  /// draws (or pieces of one) as fit; the picture is the same bit for bit.
  OffscreenRenderer(const Context& context, const SceneGeometry& geometry, std::uint32_t width, std::uint32_t height,
                    std::uint32_t samples, Posing posing = Posing::Gpu,
                    std::uint64_t trianglesPerSubmission = kTrianglesPerSubmission);
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Throws InputError when a transform is bad (see math::checked), InternalError when the
  /// transforms do not match the objects or there are more than kMaxLights lights.
  image::Image render(const FrameParams& frame, FrameTimings* timings = nullptr);

  /// Poses and draws the frame without reading it back: the picture stays in colorImage() (in
  /// TRANSFER_SRC_OPTIMAL layout), for the viewer to present.
  void draw(const FrameParams& frame, FrameTimings* timings = nullptr);
  /// The resolved colour image the last draw() or render() left, and its size.
  VkImage colorImage() const { return target_.colorImage(); }
  VkExtent2D extent() const { return target_.extent(); }
  /// With `on`, render() runs the post-process edge filter (edge_filter_pass.hpp) on the picture
  /// it reads back (meant for one sample: `--aa edge`); draw() and the viewer are not affected.
  void setEdgeFilter(bool on) { readback_.setEdgeFilter(on); }
  /// With `on`, every frame is drawn a second time, at one sample, into a SurfaceTarget: depth
  /// (along the optical axis, or with `rayDistance` along each pixel's ray), normals and object
  /// ids, read back by render() beside the picture and returned by surface().
  void setSurfacePass(bool on, bool rayDistance = false) { recorder_.setSurfacePass(on, rayDistance); }
  /// The maps of the last render(); empty when the surface pass is off.
  image::SurfaceMaps surface() const;
  /// Makes now the pipelines frames with `lights` lights will use (otherwise the first frame
  /// makes them, paying their shader compile inside its draw).
  void preparePipelines(std::uint32_t lights) { recorder_.preparePipelines(lights); }
  /// How many submissions draw one frame (trianglesPerSubmission).
  std::size_t submissionsPerFrame() const { return plan_.size(); }

 private:
  OffscreenTarget target_;
  GeometryPoser poser_;
  DrawRecorder recorder_;  // draws into target_
  SubmissionPlan plan_;
  FrameReadback readback_;  // reads target_
  CommandRunner runner_;
};

}  // namespace orbit::gpu
