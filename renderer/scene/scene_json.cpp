#include "scene/scene_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <vector>

#include "base/error.hpp"
#include "math/euler.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/default_scene.hpp"
#include "scene/gltf_loader.hpp"
#include "scene/json_read.hpp"
#include "scene/rotation_json.hpp"
#include "scene/scene_json_text.hpp"
#include "scene/text_file.hpp"

namespace orbit::scene {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

/// j[key] when present, else nullptr.
const json* find(const json& j, std::string_view key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

const json& required(const json& j, const std::string& path, std::string_view key, std::string_view what) {
  const json* v = find(j, key);
  if (v == nullptr) failAt(jsonChild(path, key), "missing (" + std::string(what) + ")");
  return *v;
}

double readPositive(const json& j, const std::string& path) {
  const double v = readNumber(j, path);
  if (!(v > 0.0)) failAt(path, "must be a positive number, got " + describeJson(j));
  return v;
}

/// A whole number in [lo, hi]; 1024.0 counts as whole.
std::uint32_t readWhole(const json& j, const std::string& path, std::uint32_t lo, std::uint32_t hi) {
  const double v = readNumber(j, path);
  if (v != std::floor(v) || v < lo || v > hi)
    failAt(path, "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                     describeJson(j));
  return static_cast<std::uint32_t>(v);
}

double readUnitInterval(const json& j, const std::string& path) {
  const double v = readNumber(j, path);
  if (!(v >= 0.0 && v <= 1.0)) failAt(path, "must be in 0..1, got " + describeJson(j));
  return v;
}

/// An sRGB colour: n numbers, each in 0..1.
std::vector<float> readColor(const json& j, const std::string& path, bool alphaAllowed) {
  const bool sizeOk = j.is_array() && (j.size() == 3 || (alphaAllowed && j.size() == 4));
  if (!sizeOk)
    failAt(path, std::string("must be an array [r, g, b]") + (alphaAllowed ? " or [r, g, b, a]" : "") +
                     " of numbers in 0..1, got " + describeJson(j));
  std::vector<float> c;
  for (std::size_t i = 0; i < j.size(); ++i)
    c.push_back(static_cast<float>(readUnitInterval(j[i], jsonIndex(path, i))));
  return c;
}

glm::vec3 readRgb(const json& j, const std::string& path) {
  const auto c = readColor(j, path, false);
  return {c[0], c[1], c[2]};
}

/// The "ok" case is an existing regular file; anything else names the path and the file.
void requireRegularFile(const fs::path& file, const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) failAt(path, "file '" + file.string() + "' does not exist");
  if (fs::is_directory(st)) failAt(path, "'" + file.string() + "' is a directory, not a mesh file");
  if (!fs::is_regular_file(st)) failAt(path, "'" + file.string() + "' is not a regular file");
}

std::string meshSource(const json& j, const std::string& path, const std::string& baseDir) {
  const std::string s = readString(j, path);
  if (s.rfind(kBuiltinPrefix, 0) == 0) {
    const std::string_view name = std::string_view(s).substr(kBuiltinPrefix.size());
    const auto names = builtinMeshNames();
    if (std::find(names.begin(), names.end(), name) != names.end()) return s;
    std::string known;
    for (std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
    failAt(path, "unknown built-in mesh '" + std::string(name) + "' (known: " + known + ")");
  }
  if (s.empty()) failAt(path, "must name a mesh: \"builtin:NAME\" or the path of an OBJ file, got \"\"");
  const fs::path file = (baseDir.empty() ? fs::path(s) : fs::path(baseDir) / s).lexically_normal();
  requireRegularFile(file, path);
  return file.string();
}

MeshInstance parseMesh(const json& j, const std::string& path, const std::string& baseDir) {
  requireObject(j, path, {"mesh", "position", "orientation", "scale", "color", "spin", "gltf_scene", "animation"});
  MeshInstance m;
  m.source = meshSource(required(j, path, "mesh", "\"builtin:NAME\" or an OBJ path"), jsonChild(path, "mesh"), baseDir);
  if (const json* v = find(j, "position")) m.position = readVec3(*v, jsonChild(path, "position"));
  if (const json* v = find(j, "orientation")) m.orientation = parseRotation(*v, jsonChild(path, "orientation"));
  if (const json* v = find(j, "scale")) m.scale = readPositive(*v, jsonChild(path, "scale"));
  if (const json* v = find(j, "color")) m.color = readRgb(*v, jsonChild(path, "color"));
  if (const json* v = find(j, "spin")) {
    const std::string sp = jsonChild(path, "spin");
    requireObject(*v, sp, {"axis", "deg_per_s"});
    Spin spin;
    if (const json* a = find(*v, "axis")) spin.axis = readDirection(*a, jsonChild(sp, "axis"));
    spin.degPerSecond =
        readNumber(required(*v, sp, "deg_per_s", "a number, degrees per second"), jsonChild(sp, "deg_per_s"));
    m.spin = spin;
  }
  if (const json* v = find(j, "gltf_scene")) {
    const std::string gp = jsonChild(path, "gltf_scene");
    const double n = readNumber(*v, gp);
    if (!(n >= 0.0 && n < 2147483648.0 && n == std::floor(n)))
      failAt(gp, "must be a whole number from 0 (a scene of the glTF file), got " + describeJson(*v));
    if (!isGltfPath(m.source)) failAt(gp, "only a .gltf or .glb mesh has scenes");
    m.gltfScene = static_cast<int>(n);
  }
  if (const json* v = find(j, "animation")) {
    const std::string ap = jsonChild(path, "animation");
    if (v->is_string()) {
      m.animation = v->get<std::string>();
    } else {
      const double n = readNumber(*v, ap);
      if (!(n >= 0.0 && n < 2147483648.0 && n == std::floor(n)))
        failAt(ap, "must be an animation's name, its index from 0, or \"none\", got " + describeJson(*v));
      m.animation = std::to_string(static_cast<long long>(n));
    }
    if (!isGltfPath(m.source)) failAt(ap, "only a .gltf or .glb mesh has animations");
  }
  return m;
}

CameraSettings parseCamera(const json& j, const std::string& path) {
  requireObject(j, path, {"target", "distance", "azimuth_deg", "elevation_deg", "fov_deg", "up", "orientation"});
  CameraSettings c;
  if (const json* v = find(j, "target")) {
    const std::string p = jsonChild(path, "target");
    if (v->is_string()) {
      if (v->get<std::string>() != "auto") failAt(p, "must be \"auto\" or [x, y, z], got " + describeJson(*v));
    } else {
      c.target = readVec3(*v, p);
    }
  }
  if (const json* v = find(j, "distance")) {
    const std::string p = jsonChild(path, "distance");
    if (v->is_string()) {
      if (v->get<std::string>() != "auto") failAt(p, "must be \"auto\" or a positive number, got " + describeJson(*v));
    } else {
      c.distance = readPositive(*v, p);
    }
  }
  if (const json* v = find(j, "azimuth_deg")) c.azimuthDeg = readNumber(*v, jsonChild(path, "azimuth_deg"));
  if (const json* v = find(j, "elevation_deg")) {
    const std::string p = jsonChild(path, "elevation_deg");
    c.elevationDeg = readNumber(*v, p);
    if (!(c.elevationDeg >= -90.0 && c.elevationDeg <= 90.0))
      failAt(p, "must be in [-90, 90], got " + describeJson(*v));
  }
  if (const json* v = find(j, "fov_deg")) {
    const std::string p = jsonChild(path, "fov_deg");
    c.fovDeg = readNumber(*v, p);
    if (!(c.fovDeg > 0.0 && c.fovDeg < 180.0))
      failAt(p, "must be between 0 and 180 (exclusive), got " + describeJson(*v));
  }
  if (const json* v = find(j, "up")) c.up = readDirection(*v, jsonChild(path, "up"));
  if (const json* v = find(j, "orientation")) {
    const std::string p = jsonChild(path, "orientation");
    const KeyOrientation o = parseKeyOrientation(*v, p);
    if (const auto* look = std::get_if<LookAtPoint>(&o)) {
      if (find(j, "target") != nullptr)
        failAt(jsonChild(p, "look_at"), "conflicts with camera.target (look_at sets the target); give one of them");
      c.target = look->point;
    } else {
      if (find(j, "azimuth_deg") != nullptr || find(j, "elevation_deg") != nullptr)
        failAt(p, "a rotation here replaces azimuth_deg and elevation_deg; give one or the other");
      c.orientation = std::get<math::Quat>(o);
    }
  }
  return c;
}

Light parseLight(const json& j, const std::string& path) {
  requireObject(j, path, {"direction", "color", "intensity"});
  Light l;
  if (const json* v = find(j, "direction")) l.direction = readDirection(*v, jsonChild(path, "direction"));
  if (const json* v = find(j, "color")) l.color = readRgb(*v, jsonChild(path, "color"));
  if (const json* v = find(j, "intensity")) {
    const std::string p = jsonChild(path, "intensity");
    const double i = readNumber(*v, p);
    if (!(i >= 0.0)) failAt(p, "must be a number >= 0, got " + describeJson(*v));
    l.intensity = static_cast<float>(i);
  }
  return l;
}

}  // namespace

void applyAntialiasing(RenderSettings& render, const std::string& method, const std::string& where) {
  if (method != "none" && method != "msaa4" && method != "edge")
    throw InputError(where + " '" + method + "': expected none, msaa4 or edge");
  render.samples = method == "msaa4" ? 4 : 1;
  render.edgeFilter = method == "edge";
}

namespace {

RenderSettings parseRender(const json& j, const std::string& path) {
  requireObject(j, path, {"width", "height", "samples", "aa"});
  RenderSettings r;
  if (const json* v = find(j, "width")) r.width = readWhole(*v, jsonChild(path, "width"), 1, kMaxImageSize);
  if (const json* v = find(j, "height")) r.height = readWhole(*v, jsonChild(path, "height"), 1, kMaxImageSize);
  if (const json* v = find(j, "samples")) {
    const std::string p = jsonChild(path, "samples");
    const double s = readNumber(*v, p);
    if (s != 1.0 && s != 4.0) failAt(p, "must be 1 or 4, got " + describeJson(*v));
    r.samples = static_cast<std::uint32_t>(s);
  }
  if (const json* v = find(j, "aa")) {
    const std::string p = jsonChild(path, "aa");
    if (find(j, "samples")) failAt(p, "give either aa or samples");
    applyAntialiasing(r, readString(*v, p), p);
  }
  return r;
}

Flythrough parseFlythrough(const json& j, const std::string& path) {
  requireObject(j, path, {"interp", "position_interp", "keys"});
  Flythrough f;
  if (const json* v = find(j, "interp")) {
    const std::string p = jsonChild(path, "interp");
    f.interp = readString(*v, p);
    constexpr std::string_view kEuler = "euler:";
    if (f.interp.rfind(kEuler, 0) == 0) {
      try {
        math::EulerSequence::parse(std::string_view(f.interp).substr(kEuler.size()));
      } catch (const InputError& e) {
        failAt(p, e.what());
      }
    } else if (f.interp != "slerp" && f.interp != "squad") {
      failAt(p, "must be \"slerp\", \"squad\" or \"euler:SEQ\", got " + describeJson(*v));
    }
  }
  if (const json* v = find(j, "position_interp")) {
    const std::string p = jsonChild(path, "position_interp");
    f.positionInterp = readString(*v, p);
    if (f.positionInterp != "linear" && f.positionInterp != "catmull-rom")
      failAt(p, "must be \"linear\" or \"catmull-rom\", got " + describeJson(*v));
  }
  const std::string kp = jsonChild(path, "keys");
  const json& keys = required(j, path, "keys", "an array of at least 2 keys");
  if (!keys.is_array()) failAt(kp, "must be an array of keys, got " + describeJson(keys));
  if (keys.size() < 2) failAt(kp, "needs at least 2 keys, got " + std::to_string(keys.size()));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const std::string p = jsonIndex(kp, i);
    const json& k = keys[i];
    requireObject(k, p, {"t", "position", "orientation", "long_way"});
    FlythroughKey key;
    key.t = readNumber(required(k, p, "t", "a time in seconds"), jsonChild(p, "t"));
    if (i > 0 && !(key.t > f.keys.back().t))
      failAt(jsonChild(p, "t"), "must be greater than the previous key's t (" + describeJson(keys[i - 1].at("t")) +
                                    "), got " + describeJson(k.at("t")));
    key.position = readVec3(required(k, p, "position", "[x, y, z]"), jsonChild(p, "position"));
    key.orientation = parseKeyOrientation(required(k, p, "orientation", "a rotation or {\"look_at\": [x, y, z]}"),
                                          jsonChild(p, "orientation"));
    if (const json* v = find(k, "long_way")) {
      if (!v->is_boolean()) failAt(jsonChild(p, "long_way"), "must be true or false, got " + describeJson(*v));
      if (i == 0 && v->get<bool>()) failAt(jsonChild(p, "long_way"), "the first key ends no segment");
      key.longWay = v->get<bool>();
    }
    f.keys.push_back(key);
  }
  return f;
}

}  // namespace

Scene parseScene(const json& doc, const std::string& baseDir) {
  requireObject(doc, "", {"meshes", "camera", "lights", "background", "render", "flythrough"});
  Scene s;
  const json* meshes = find(doc, "meshes");
  if (meshes == nullptr) failAt("meshes", "missing (a scene needs at least one mesh)");
  if (!meshes->is_array()) failAt("meshes", "must be an array of meshes, got " + describeJson(*meshes));
  if (meshes->empty()) failAt("meshes", "is empty: a scene needs at least one mesh");
  for (std::size_t i = 0; i < meshes->size(); ++i)
    s.meshes.push_back(parseMesh((*meshes)[i], jsonIndex("meshes", i), baseDir));
  if (const json* v = find(doc, "camera")) s.camera = parseCamera(*v, "camera");
  if (const json* v = find(doc, "lights")) {
    if (!v->is_array()) failAt("lights", "must be an array of lights, got " + describeJson(*v));
    if (v->size() > kMaxLights)
      failAt("lights",
             "has " + std::to_string(v->size()) + " lights; at most " + std::to_string(kMaxLights) + " are drawn");
    for (std::size_t i = 0; i < v->size(); ++i) s.lights.push_back(parseLight((*v)[i], jsonIndex("lights", i)));
  }
  if (const json* v = find(doc, "background")) {
    const auto c = readColor(*v, "background", true);
    s.background = glm::vec4(c[0], c[1], c[2], c.size() == 4 ? c[3] : 1.0f);
  }
  if (const json* v = find(doc, "render")) s.render = parseRender(*v, "render");
  if (const json* v = find(doc, "flythrough")) s.flythrough = parseFlythrough(*v, "flythrough");
  return s;
}

Scene loadSceneFile(const std::string& path) {
  const std::string text = readUserText(path, "scene file", /*regularOnly=*/true);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": scene file is empty");
  return parseSceneText(text, path, fs::path(path).parent_path().string());
}

Scene parseSceneText(std::string_view text, const std::string& name, const std::string& baseDir) {
  const json doc = parseSceneJson(text, name);
  try {
    return parseScene(doc, baseDir);
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
}

Scene sceneForObj(const std::string& objPath) {
  std::error_code ec;
  const fs::file_status st = fs::status(objPath, ec);
  if (ec || !fs::exists(st)) throw InputError(objPath + ": OBJ file does not exist");
  if (!fs::is_regular_file(st)) throw InputError(objPath + ": is not a regular file, so not an OBJ file");
  Scene s = defaultScene();
  s.meshes = {MeshInstance{}};
  s.meshes.front().source = objPath;
  s.flythrough.reset();
  return s;
}

}  // namespace orbit::scene
