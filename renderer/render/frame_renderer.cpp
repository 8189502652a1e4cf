#include "render/frame_renderer.hpp"

#include "render/frame_setup.hpp"

namespace orbit::render {

FrameTarget sceneTarget(const scene::Scene& scene) {
  FrameTarget target;
  target.width = scene.render.width;
  target.height = scene.render.height;
  target.samples = scene.render.samples;
  target.edgeFilter = scene.render.edgeFilter;
  return target;
}

std::unique_ptr<gpu::OffscreenRenderer> makeFrameRenderer(const SceneSetup& setup, const scene::Scene& scene,
                                                          const FrameTarget& target) {
  auto renderer = std::make_unique<gpu::OffscreenRenderer>(*setup.context, *setup.geometry, target.width, target.height,
                                                           target.samples, target.posing);
  renderer->setEdgeFilter(target.edgeFilter);
  renderer->setSurfacePass(target.surfacePass, target.rayDepth);
  renderer->preparePipelines(frameLightCount(scene));
  return renderer;
}

}  // namespace orbit::render
