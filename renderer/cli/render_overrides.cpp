#include "cli/render_overrides.hpp"

#include <sstream>
#include <vector>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/scene_json.hpp"

namespace orbit::cli {
namespace {

double parseFinite(const std::string& text, const std::string& option) {
  return base::parseNumber(text, option);  // rejects NaN, infinity and trailing garbage
}

std::uint32_t parseSide(const std::string& text, const std::string& whole) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos)
    throw InputError("--size '" + whole + "': expected WxH with whole numbers, e.g. 1024x768");
  return static_cast<std::uint32_t>(std::stoul(text));
}

glm::vec3 parseHexColor(const std::string& text) {
  const bool ok =
      text.size() == 7 && text[0] == '#' && text.find_first_not_of("0123456789abcdefABCDEF", 1) == std::string::npos;
  if (!ok) throw InputError("--background '" + text + "': expected #rrggbb or transparent");
  const unsigned long v = std::stoul(text.substr(1), nullptr, 16);
  return glm::vec3(float((v >> 16) & 255), float((v >> 8) & 255), float(v & 255)) / 255.0f;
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
/// --size, --aa or --samples, --background.
void applyPictureOverrides(scene::Scene& scene, const RenderOverrides& o) {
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
}

/// --azimuth, --elevation, --distance, --orientation.
void applyCameraOverrides(scene::Scene& scene, const RenderOverrides& o) {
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
    if (!(glm::length(c) > 1e-12))
      throw InputError("--orientation '" + *o.orientation + "': a zero quaternion is no rotation");
    scene.camera.orientation = glm::normalize(c);
  }
}

/// --gltf-scene and --animation: every glTF mesh entry's.
void applyGltfOverrides(scene::Scene& scene, const RenderOverrides& o) {
  if (o.gltfScene) {
    const auto n = static_cast<int>(base::parseWholeNumber(*o.gltfScene, "--gltf-scene", 0, 2147483647));
    bool any = false;
    for (scene::MeshInstance& instance : scene.meshes)
      if (scene::isGltfPath(instance.source)) {
        instance.gltfScene = n;
        any = true;
      }
    if (!any) throw InputError("--gltf-scene '" + *o.gltfScene + "': the scene has no glTF mesh");
  }
  if (o.animation) {
    bool any = false;
    for (scene::MeshInstance& instance : scene.meshes)
      if (scene::isGltfPath(instance.source)) {
        instance.animation = *o.animation;
        any = true;
      }
    if (!any) throw InputError("--animation '" + *o.animation + "': the scene has no glTF mesh");
  }
}

}  // namespace

void applyOverrides(scene::Scene& scene, const RenderOverrides& o) {
  applyPictureOverrides(scene, o);
  applyCameraOverrides(scene, o);
  applyGltfOverrides(scene, o);
}

void refuseCameraOverrides(const RenderOverrides& o, const std::string& camera) {
  if (o.azimuth || o.elevation || o.distance || o.orientation)
    throw InputError("--camera '" + camera +
                     "' places the camera: leave out --azimuth, --elevation, "
                     "--distance and --orientation");
}

}  // namespace orbit::cli
