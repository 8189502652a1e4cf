#include "cli/view_command.hpp"

#include <cctype>
#include <filesystem>

#include "align/option_error.hpp"
#include "base/error.hpp"
#include "render/scene_loading.hpp"
#include "viewer/align_mode.hpp"
#include "viewer/view_command.hpp"

namespace orbit::cli {

namespace {

align::Method alignMethod(const std::string& text) {
  if (text != "icp" && text != "icp-plane")
    throw InputError("--align-method '" + text + "': expected icp or icp-plane");
  return text == "icp" ? align::Method::PointToPoint : align::Method::PointToPlane;
}

/// --align SOURCE TARGET: the viewer draws both, so both must be OBJ meshes.
void checkAlignFiles(const std::vector<std::string>& files) {
  for (const std::string& path : files) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".obj") throw InputError("--align '" + path + "': the viewer shows OBJ meshes (.obj)");
  }
}

}  // namespace

void runView(const ViewArgs& args) {
  if (!args.align.empty() && !args.scene.empty())
    throw InputError("--align SOURCE TARGET makes the scene: leave out SCENE ('" + args.scene + "')");
  viewer::ViewOptions options;
  if (!args.align.empty()) {
    checkAlignFiles(args.align);
    options.align = args.align;
    options.alignMethod = alignMethod(args.alignMethod);
  }
  scene::Scene scene =
      args.align.empty() ? render::loadScene(args.scene) : viewer::alignmentScene(args.align.at(0), args.align.at(1));
  applyOverrides(scene, args.overrides);
  options.title = args.scene.empty() ? std::string("default scene") : args.scene;
  options.script = args.script;
  options.device = args.device;
  options.timings = args.timings;
  try {
    viewer::runView(scene, options);
  } catch (const align::OptionError& e) {  // the registration --align sets up refuses its inputs
    throw InputError("--align-method " + args.alignMethod + ": " + e.what());
  }
}

}  // namespace orbit::cli
