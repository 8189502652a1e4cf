#include "cli/render_command.hpp"

#include <filesystem>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "base/stopwatch.hpp"
#include "render/gltf_camera.hpp"
#include "render/heap_tuning.hpp"
#include "render/scene_loading.hpp"
#include "render/still_render.hpp"

namespace orbit::cli {

std::string defaultOutputPath(const std::string& sceneArgument) {
  if (sceneArgument.empty()) return "orbit-default.png";
  return std::filesystem::path(sceneArgument).stem().string() + ".png";
}

void runRender(const RenderArgs& args) {
  if (args.posing != "gpu" && args.posing != "cpu")
    throw InputError("--posing '" + args.posing + "': expected gpu or cpu");
  render::backHeapWithHugePages();  // one picture: fewer first-touch faults (heap_tuning.hpp)
  render::StillOptions options;
  options.surface = surfaceOptions(args.surface);
  options.posing = args.posing == "cpu" ? gpu::Posing::Cpu : gpu::Posing::Gpu;
  options.device = args.device;
  options.timings = args.timings;
  const auto start = base::Clock::now();
  options.time = base::parseNumber(args.time, "--time");
  scene::Scene scene = render::loadScene(args.scene);
  applyOverrides(scene, args.overrides);
  TypedOptions typed;
  typed.depthPngScale = args.surface.depthPngScale;
  typed.outputs = args.surface.outputs;
  typed.camera = args.camera;
  if (args.camera) {
    refuseCameraOverrides(args.overrides, *args.camera);
    withFlags(typed, [&] { render::useGltfCamera(scene, *args.camera, options.time); });
  }
  options.output = args.output.empty() ? defaultOutputPath(args.scene) : args.output;
  if (options.output == "-" && options.surface.outputs.surface())
    throw InputError("-o -: the depth, normal and mask outputs need a file name to be written beside");
  withFlags(typed, [&] { render::renderStill(scene, options, {{"scene parsing", base::millisecondsSince(start)}}); });
}

}  // namespace orbit::cli
