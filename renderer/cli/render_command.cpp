#include "cli/render_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "base/stopwatch.hpp"
#include "gpu/context.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "gpu/scene_geometry.hpp"
#include "image/png.hpp"
#include "render/frame_setup.hpp"
#include "render/gltf_camera.hpp"
#include "render/heap_tuning.hpp"
#include "render/rotation_spec.hpp"
#include "render/scene_loading.hpp"
#include "render/scene_setup.hpp"
#include "scene/scene_json.hpp"

namespace orbit::cli {
namespace {

using base::Clock;

}  // namespace

render::SurfaceOptions surfaceOptions(const SurfaceArgs& args) {
  return render::parseSurfaceOptions(render::parseOutputs(args.outputs), args.depth, args.normals, args.depthPngScale,
                                     args.exrCompression);
}

void refuseCameraOverrides(const render::RenderOverrides& o, const std::string& camera) {
  if (o.azimuth || o.elevation || o.distance || o.orientation)
    throw InputError("--camera '" + camera +
                     "' places the camera: leave out --azimuth, --elevation, "
                     "--distance and --orientation");
}

std::string defaultOutputPath(const std::string& sceneArgument) {
  if (sceneArgument.empty()) return "orbit-default.png";
  return std::filesystem::path(sceneArgument).stem().string() + ".png";
}

void runRender(const RenderArgs& args) {
  if (args.posing != "gpu" && args.posing != "cpu")
    throw InputError("--posing '" + args.posing + "': expected gpu or cpu");
  render::backHeapWithHugePages();  // one picture: fewer first-touch faults (heap_tuning.hpp)
  const render::SurfaceOptions surface = surfaceOptions(args.surface);
  render::StageTimings timings;
  auto start = Clock::now();
  const double time = render::parseNumber(args.time, "--time");
  scene::Scene scene = render::loadScene(args.scene);
  render::applyOverrides(scene, args.overrides);
  if (args.camera) {
    refuseCameraOverrides(args.overrides, *args.camera);
    render::useGltfCamera(scene, *args.camera, time);
  }

  // The outputs are resolved and checked before any GPU work (base/output_file.hpp): a folder
  // that does not exist, a directory or an input named by -o should not cost a render.
  const std::string output = args.output.empty() ? defaultOutputPath(args.scene) : args.output;
  if (output == "-" && surface.outputs.surface())
    throw InputError("-o -: the depth, normal and mask outputs need a file name to be written beside");
  std::vector<std::string> outputs = render::framePaths(output, surface);
  if (surface.outputs.mask) outputs.push_back(render::siblingPath(output, ".objects.json"));
  for (const std::string& path : outputs) base::resolveOutput(path);

  timings.emplace_back("scene parsing", base::millisecondsSince(start));
  const render::SceneSetup setup = render::setUpScene(scene, gpu::contextOptionsFromEnvironment(args.device), &timings,
                                                      render::MeshUse::OneFrame, surface.outputs.surface(), time);
  for (const std::string& path : outputs) base::resolveOutput(path);  // again: textures and .mtl files are inputs too
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const render::CameraView view = render::resolveCamera(scene.camera, setup.extent, aspect);
  render::checkSurfaceLimits(surface, view.depth.far,
                             camera::pinholeIntrinsics(scene.render.width, scene.render.height, view.fovY),
                             scene.meshes.size());

  start = Clock::now();
  gpu::OffscreenRenderer renderer(*setup.context, *setup.geometry, scene.render.width, scene.render.height,
                                  scene.render.samples, args.posing == "cpu" ? gpu::Posing::Cpu : gpu::Posing::Gpu);
  renderer.setEdgeFilter(scene.render.edgeFilter);
  renderer.setSurfacePass(surface.outputs.surface(), surface.rayDepth);
  renderer.preparePipelines(render::frameLightCount(scene));
  timings.emplace_back("target, pipelines, shader compile", base::millisecondsSince(start));

  gpu::FrameTimings frame;
  const image::Image picture = renderer.render(render::frameParams(scene, setup.posing, view, time), &frame);
  timings.emplace_back(std::string("posing (") + args.posing + ")", frame.poseMs);
  timings.emplace_back("draw", frame.drawMs);
  timings.emplace_back("readback", frame.readbackMs);
  std::vector<render::EncodedFile> surfaceFiles;
  if (surface.outputs.surface()) {
    start = Clock::now();
    surfaceFiles = render::encodeSurfaceFiles(output, renderer.surface(), view.pose.orientation, surface);
    timings.emplace_back("depth, normal and mask encoding", base::millisecondsSince(start));
  }

  start = Clock::now();
  image::PngOptions png;
  png.alpha = scene.background.a < 1.0f;
  const std::vector<std::uint8_t> bytes = image::encodePng(picture, png);
  timings.emplace_back("PNG encoding", base::millisecondsSince(start));

  start = Clock::now();
  base::throwIfInterrupted("; nothing was written");  // the one frame boundary of a render
  for (const render::EncodedFile& file : surfaceFiles) base::writeOutput(file.path, file.bytes);
  if (surface.outputs.mask)
    base::writeTextOutput(render::siblingPath(output, ".objects.json"), render::objectsJson(scene));
  base::writeOutput(output, bytes);
  timings.emplace_back("writing", base::millisecondsSince(start));
  // Warnings (a missing .mtl or texture) once the picture is written: a failed render says
  // one line, its error.
  render::printWarnings(setup);
  if (args.timings) {
    render::printTimings(timings);
    std::fprintf(stderr, "%s\n", render::describeMemory(setup.memory, true).c_str());
  }
}

}  // namespace orbit::cli
