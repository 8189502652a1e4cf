#include "render/still_render.hpp"

#include <cstdio>
#include <vector>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "gpu/context.hpp"
#include "image/png.hpp"
#include "render/frame_files.hpp"
#include "render/frame_renderer.hpp"
#include "render/frame_setup.hpp"

namespace orbit::render {
namespace {

using base::Clock;

/// Every file the picture writes: the PNG, its surface files, and with masks objects.json.
std::vector<std::string> stillOutputs(const StillOptions& options) {
  if (options.output == "-" && options.surface.outputs.surface())
    throw InternalError("a picture on stdout has no surface outputs to write beside it");
  std::vector<std::string> outputs = framePaths(options.output, options.surface);
  if (options.surface.outputs.mask) outputs.push_back(siblingPath(options.output, ".objects.json"));
  return outputs;
}

/// The encoded files of one drawn frame, the colour PNG last.
std::vector<EncodedFile> encodeStill(const scene::Scene& scene, const StillOptions& options,
                                     gpu::OffscreenRenderer& renderer, const image::Image& picture,
                                     const CameraView& view, StageTimings& stages) {
  std::vector<EncodedFile> files;
  auto start = Clock::now();
  if (options.surface.outputs.surface()) {
    files = encodeSurfaceFiles(options.output, renderer.surface(), view.pose.orientation, options.surface);
    stages.emplace_back("depth, normal and mask encoding", base::millisecondsSince(start));
  }
  if (options.surface.outputs.mask) {
    const std::string json = objectsJson(scene);
    files.push_back(
        {siblingPath(options.output, ".objects.json"), std::vector<std::uint8_t>(json.begin(), json.end())});
  }
  start = Clock::now();
  image::PngOptions png;
  png.alpha = scene.background.a < 1.0f;
  files.push_back({options.output, image::encodePng(picture, png)});
  stages.emplace_back("PNG encoding", base::millisecondsSince(start));
  return files;
}

}  // namespace

void renderStill(const scene::Scene& scene, const StillOptions& options, StageTimings stages) {
  const std::vector<std::string> outputs = stillOutputs(options);
  for (const std::string& path : outputs) base::resolveOutput(path);
  const SurfaceOptions& surface = options.surface;
  const SceneSetup setup = setUpScene(scene, gpu::contextOptionsFromEnvironment(options.device), &stages,
                                      MeshUse::OneFrame, surface.outputs.surface(), options.time);
  for (const std::string& path : outputs) base::resolveOutput(path);  // again: textures and .mtl files are inputs too
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const CameraView view = resolveCamera(scene.camera, setup.extent, aspect);
  checkSurfaceLimits(surface, view.depth.far,
                     camera::pinholeIntrinsics(scene.render.width, scene.render.height, view.fovY),
                     scene.meshes.size());

  auto start = Clock::now();
  FrameTarget target = sceneTarget(scene);
  target.posing = options.posing;
  target.surfacePass = surface.outputs.surface();
  target.rayDepth = surface.rayDepth;
  const auto renderer = makeFrameRenderer(setup, scene, target);
  stages.emplace_back("target, pipelines, shader compile", base::millisecondsSince(start));

  gpu::FrameTimings frame;
  const image::Image picture = renderer->render(frameParams(scene, setup.posing, view, options.time), &frame);
  stages.emplace_back(std::string("posing (") + (options.posing == gpu::Posing::Cpu ? "cpu" : "gpu") + ")",
                      frame.poseMs);
  stages.emplace_back("draw", frame.drawMs);
  stages.emplace_back("readback", frame.readbackMs);
  const std::vector<EncodedFile> files = encodeStill(scene, options, *renderer, picture, view, stages);

  start = Clock::now();
  base::throwIfInterrupted("; nothing was written");  // the one frame boundary of a render
  for (const EncodedFile& file : files) base::writeOutput(file.path, file.bytes);
  stages.emplace_back("writing", base::millisecondsSince(start));
  // Warnings (a missing .mtl or texture) once the picture is written: a failed render says
  // one line, its error.
  printWarnings(setup);
  if (options.timings) {
    printTimings(stages);
    std::fprintf(stderr, "%s\n", describeMemory(setup.memory, true).c_str());
  }
}

}  // namespace orbit::render
