#include "cli/view_command.hpp"

#include "base/error.hpp"
#include "render/scene_loading.hpp"
#include "viewer/align_mode.hpp"
#include "viewer/view_command.hpp"

namespace orbit::cli {

namespace {

align::Method alignMethod(const std::string& text) {
  if (text != "icp" && text != "icp-plane") throw InputError("--align-method '" + text + "': expected icp or icp-plane");
  return text == "icp" ? align::Method::PointToPoint : align::Method::PointToPlane;
}

/// The scene of --align SOURCE TARGET: both files, each told as --align's when refused.
scene::Scene alignmentScene(const std::vector<std::string>& files) {
  try {
    return viewer::alignmentScene(files.at(0), files.at(1));
  } catch (const InputError& e) {
    throw InputError(std::string("--align ") + e.what());
  }
}

}  // namespace

void runView(const ViewArgs& args) {
  if (!args.align.empty() && !args.scene.empty())
    throw InputError("--align SOURCE TARGET makes the scene: leave out SCENE ('" + args.scene + "')");
  const align::Method method = alignMethod(args.alignMethod);
  scene::Scene scene = args.align.empty() ? render::loadScene(args.scene) : alignmentScene(args.align);
  applyOverrides(scene, args.overrides);
  viewer::ViewOptions options;
  options.title = args.scene.empty() ? std::string("default scene") : args.scene;
  options.script = args.script;
  options.device = args.device;
  options.timings = args.timings;
  options.align = args.align;
  options.alignMethod = method;
  viewer::runView(scene, options);
}

}  // namespace orbit::cli
