#pragma once
// Rendering a scene in-process for the image tests, the way `orbit render` does (scene_loading,
// frame_setup, SceneGeometry, OffscreenRenderer), on the tests' shared validated context; and
// small image measurements.

#include <cstdint>
#include <string>

#include "gpu/context.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "image/image.hpp"
#include "render/frame_setup.hpp"
#include "render/scene_loading.hpp"
#include "scene/scene.hpp"

namespace orbit::testing {

/// `submissions`, when given, receives how many submissions drew the frame.
inline image::Image renderScene(const gpu::Context& context, const scene::Scene& scene,
                                gpu::Posing posing = gpu::Posing::Gpu, bool textures = true, double time = 0.0,
                                std::uint64_t trianglesPerSubmission = gpu::kTrianglesPerSubmission,
                                std::size_t* submissions = nullptr, image::SurfaceMaps* surface = nullptr) {
  const render::LoadedMeshes loaded = render::loadMeshes(scene);
  std::vector<gpu::GeometryObject> objects = render::geometryObjects(scene, loaded);
  if (!textures)
    for (gpu::GeometryObject& o : objects) o.textures.clear();
  const gpu::SceneGeometry geometry(context, objects);
  gpu::OffscreenRenderer renderer(context, geometry, scene.render.width, scene.render.height, scene.render.samples,
                                  posing, trianglesPerSubmission);
  if (submissions) *submissions = renderer.submissionsPerFrame();
  renderer.setEdgeFilter(scene.render.edgeFilter);
  renderer.setSurfacePass(surface != nullptr);
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const render::ScenePosing placing(scene, loaded);
  const render::CameraView view =
      render::resolveCamera(scene.camera, render::sceneExtent(objects, placing.transforms(time)), aspect);
  image::Image picture = renderer.render(render::frameParams(scene, placing, view, time));
  if (surface) *surface = renderer.surface();
  return picture;
}

/// Pixels whose colour differs from `background` (any channel by more than 8).
struct Coverage {
  std::uint64_t pixels = 0;
  std::uint32_t minX = UINT32_MAX, minY = UINT32_MAX, maxX = 0, maxY = 0;
  double fraction(const image::Image& im) const { return double(pixels) / (double(im.width) * im.height); }
};

inline Coverage coverage(const image::Image& im, const std::uint8_t* background) {
  Coverage c;
  for (std::uint32_t y = 0; y < im.height; ++y)
    for (std::uint32_t x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      bool differs = false;
      for (int k = 0; k < 3; ++k) differs = differs || std::abs(int(p[k]) - int(background[k])) > 8;
      if (!differs) continue;
      ++c.pixels;
      c.minX = std::min(c.minX, x);
      c.maxX = std::max(c.maxX, x);
      c.minY = std::min(c.minY, y);
      c.maxY = std::max(c.maxY, y);
    }
  return c;
}

}  // namespace orbit::testing
