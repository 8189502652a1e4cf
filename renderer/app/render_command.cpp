#include "app/render_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "app/frame_setup.hpp"
#include "app/heap_tuning.hpp"
#include "app/rotation_spec.hpp"
#include "app/scene_loading.hpp"
#include "app/scene_setup.hpp"
#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "gpu/context.hpp"
#include "gpu/offscreen_renderer.hpp"
#include "gpu/scene_geometry.hpp"
#include "image/png.hpp"
#include "scene/scene_json.hpp"

namespace orbit::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint32_t parseSide(const std::string& text, const std::string& whole) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("--size '" + whole + "': expected WxH with whole numbers, e.g. 1024x768");
  return static_cast<std::uint32_t>(std::stoul(text));
}

glm::vec3 parseHexColor(const std::string& text) {
  const bool ok = text.size() == 7 && text[0] == '#' &&
                  text.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
  if (!ok) throw InputError("--background '" + text + "': expected #rrggbb or transparent");
  const unsigned long v = std::stoul(text.substr(1), nullptr, 16);
  return glm::vec3(float((v >> 16) & 255), float((v >> 8) & 255), float(v & 255)) / 255.0f;
}

double parseFinite(const std::string& text, const std::string& option) {
  return parseNumber(text, option);  // rejects NaN, infinity and trailing garbage
}

std::vector<double> parseList(const std::string& text, const std::string& option, std::size_t count) {
  std::vector<double> values;
  std::string item;
  std::stringstream in(text);
  while (std::getline(in, item, ',')) values.push_back(parseFinite(item, option));
  if (values.size() != count || (!text.empty() && text.back() == ','))
    throw InputError(option + " '" + text + "': expected " + std::to_string(count) + " comma-separated numbers");
  return values;
}


}  // namespace

void applyOverrides(scene::Scene& scene, const RenderOverrides& o) {
  if (o.size) {
    const std::size_t x = o.size->find_first_of("xX");
    if (x == std::string::npos) throw InputError("--size '" + *o.size + "': expected WxH, e.g. 1024x768");
    scene.render.width = parseSide(o.size->substr(0, x), *o.size);
    scene.render.height = parseSide(o.size->substr(x + 1), *o.size);
    // The scene file's bounds (a device may allow less: checked once it is known).
    const auto inRange = [](std::uint32_t side) { return side >= 1 && side <= scene::kMaxImageSize; };
    if (!inRange(scene.render.width) || !inRange(scene.render.height))
      throw InputError("--size '" + *o.size + "': width and height must be from 1 to " +
                       std::to_string(scene::kMaxImageSize));
  }
  if (o.samples && o.aa) throw InputError("--aa and --samples: give one of them");
  if (o.aa) scene::applyAntialiasing(scene.render, *o.aa, "--aa");
  if (o.samples) {
    const double s = parseFinite(*o.samples, "--samples");
    if (s != 1.0 && s != 4.0) throw InputError("--samples '" + *o.samples + "': must be 1 or 4");
    scene.render.samples = static_cast<std::uint32_t>(s);
    scene.render.edgeFilter = false;
  }
  if (o.background) {
    if (*o.background == "transparent") {
      scene.background.a = 0.0f;
    } else {
      scene.background = glm::vec4(parseHexColor(*o.background), 1.0f);
    }
  }
  if (o.azimuth) scene.camera.azimuthDeg = parseFinite(*o.azimuth, "--azimuth");
  if (o.elevation) {
    const double e = parseFinite(*o.elevation, "--elevation");
    if (e < -90.0 || e > 90.0) throw InputError("--elevation '" + *o.elevation + "': must be from -90 to 90 degrees");
    scene.camera.elevationDeg = e;
  }
  if (o.azimuth || o.elevation) scene.camera.orientation.reset();
  if (o.distance) {
    const double d = parseFinite(*o.distance, "--distance");
    if (!(d > 0.0)) throw InputError("--distance '" + *o.distance + "': must be a positive number");
    scene.camera.distance = d;
  }
  if (o.orientation) {
    const std::vector<double> q = parseList(*o.orientation, "--orientation", 4);
    const math::Quat c(q[0], q[1], q[2], q[3]);
    if (!(glm::length(c) > 1e-12)) throw InputError("--orientation '" + *o.orientation + "': a zero quaternion is no rotation");
    scene.camera.orientation = glm::normalize(c);
  }
}

std::string defaultOutputPath(const std::string& sceneArgument) {
  if (sceneArgument.empty()) return "orbit-default.png";
  return std::filesystem::path(sceneArgument).stem().string() + ".png";
}

void runRender(const RenderArgs& args) {
  if (args.posing != "gpu" && args.posing != "cpu")
    throw InputError("--posing '" + args.posing + "': expected gpu or cpu");
  backHeapWithHugePages();  // one picture: fewer first-touch faults (heap_tuning.hpp)
  StageTimings timings;
  auto start = Clock::now();
  scene::Scene scene = loadScene(args.scene);
  applyOverrides(scene, args.overrides);

  // The output is resolved and checked before any GPU work (base/output_file.hpp): a folder
  // that does not exist, a directory or an input named by -o should not cost a render.
  const std::string output = args.output.empty() ? defaultOutputPath(args.scene) : args.output;
  base::resolveOutput(output);

  timings.emplace_back("scene parsing", msSince(start));
  const SceneSetup setup = setUpScene(scene, gpu::contextOptionsFromEnvironment(args.device), &timings);
  base::resolveOutput(output);  // again: textures and .mtl files are inputs now known too
  const double aspect = double(scene.render.width) / double(scene.render.height);
  const CameraView view = resolveCamera(scene.camera, setup.extent, aspect);

  start = Clock::now();
  gpu::OffscreenRenderer renderer(*setup.context, *setup.geometry, scene.render.width, scene.render.height, scene.render.samples,
                                  args.posing == "cpu" ? gpu::Posing::Cpu : gpu::Posing::Gpu);
  renderer.preparePipelines(frameLightCount(scene));
  renderer.setEdgeFilter(scene.render.edgeFilter);
  timings.emplace_back("target, pipelines, shader compile", msSince(start));

  gpu::FrameTimings frame;
  const image::Image picture = renderer.render(frameParams(scene, view, 0.0), &frame);
  timings.emplace_back(std::string("posing (") + args.posing + ")", frame.poseMs);
  timings.emplace_back("draw", frame.drawMs);
  timings.emplace_back("readback", frame.readbackMs);

  start = Clock::now();
  image::PngOptions png;
  png.alpha = scene.background.a < 1.0f;
  const std::vector<std::uint8_t> bytes = image::encodePng(picture, png);
  timings.emplace_back("PNG encoding", msSince(start));

  start = Clock::now();
  base::throwIfInterrupted("; nothing was written");  // the one frame boundary of a render
  base::writeOutput(output, bytes);
  timings.emplace_back("writing", msSince(start));
  // Warnings (a missing .mtl or texture) once the picture is written: a failed render says
  // one line, its error.
  for (const std::string& warning : setup.warnings) std::fprintf(stderr, "orbit: warning: %s\n", warning.c_str());
  if (args.timings) {
    printTimings(timings);
    std::fprintf(stderr, "%s\n", describeMemory(setup.memory, true).c_str());
  }
}

}  // namespace orbit::app
