#pragma once
// The one way every front end (render, the sequences, the viewer) makes the renderer of a
// scene's frames: the offscreen target at a size and sample count, the scene's edge filter when
// asked, the surface pass when outputs need it, and the pipelines compiled for the scene's
// lights, so that the first frame pays no shader compile.

#include <cstdint>
#include <memory>

#include "gpu/offscreen_renderer.hpp"
#include "render/scene_setup.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

struct FrameTarget {
  std::uint32_t width = 0, height = 0;
  std::uint32_t samples = 1;
  bool edgeFilter = false;  ///< the scene's edge filter (scene.render.edgeFilter)
  gpu::Posing posing = gpu::Posing::Gpu;
  bool surfacePass = false;  ///< depth, normal and id maps beside the colour
  bool rayDepth = false;     ///< the surface pass's depth along each pixel's ray
};

/// The scene's own picture settings: its size, samples and edge filter, GPU posing, no surface pass.
FrameTarget sceneTarget(const scene::Scene& scene);

/// A renderer of `scene`'s frames from `setup`'s device and geometry, drawing into `target`.
std::unique_ptr<gpu::OffscreenRenderer> makeFrameRenderer(const SceneSetup& setup, const scene::Scene& scene,
                                                          const FrameTarget& target);

}  // namespace orbit::render
