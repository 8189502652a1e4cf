#include "gpu/offscreen_renderer.hpp"

#include <chrono>

#include "base/interrupt.hpp"
#include "base/stopwatch.hpp"

namespace orbit::gpu {

OffscreenRenderer::OffscreenRenderer(const Context& context, const SceneGeometry& geometry, std::uint32_t width,
                                     std::uint32_t height, std::uint32_t samples, Posing posing,
                                     std::uint64_t trianglesPerSubmission)
    : target_(context, width, height, samples),
      poser_(context, geometry, posing),
      recorder_(context, geometry, target_),
      plan_(geometry.draws(), trianglesPerSubmission),
      readback_(context, target_),
      runner_(context) {}

image::Image OffscreenRenderer::render(const FrameParams& frame, FrameTimings* timings) {
  draw(frame, timings);
  const auto start = std::chrono::steady_clock::now();
  image::Image picture = readback_.read(runner_, recorder_.surfaceTarget(), frame.clear.a < 1.0f);
  if (timings) timings->readbackMs = base::millisecondsSince(start);
  return picture;
}

void OffscreenRenderer::draw(const FrameParams& frame, FrameTimings* timings) {
  auto start = std::chrono::steady_clock::now();
  poser_.pose(runner_, frame.transforms);
  if (timings) timings->poseMs = base::millisecondsSince(start);

  start = std::chrono::steady_clock::now();
  recorder_.writeFrameUniforms(frame);
  for (std::size_t p = 0; p < plan_.size(); ++p) {
    // A frame of many parts takes seconds: SIGINT and SIGTERM stop it between parts
    // (base/interrupt.hpp), before anything of it is read back or written.
    if (p > 0) base::throwIfInterrupted("; the frame in progress was not finished");
    runner_.run([&](VkCommandBuffer cmd) { recorder_.recordPart(cmd, plan_.passPart(p), plan_.pieces(p), frame); });
  }
  if (timings) timings->drawMs = base::millisecondsSince(start);
}

image::SurfaceMaps OffscreenRenderer::surface() const {
  const SurfaceTarget* surface = recorder_.surfaceTarget();
  return surface ? surface->readback() : image::SurfaceMaps{};
}

}  // namespace orbit::gpu
