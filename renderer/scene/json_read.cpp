#include "scene/json_read.hpp"

#include <algorithm>
#include <cmath>

#include "base/error.hpp"

namespace orbit::scene {
namespace {

using nlohmann::json;

std::string typeName(const json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "an array";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  return "a number";
}

}  // namespace

void failAt(const std::string& path, const std::string& what) {
  throw InputError((path.empty() ? std::string("top level") : path) + ": " + what);
}

std::vector<double> readNumbers(const json& j, const std::string& path, std::size_t n) {
  if (!j.is_array() || j.size() != n)
    failAt(path, "must be an array of " + std::to_string(n) + " numbers, got " + describeJson(j));
  std::vector<double> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(readNumber(j[i], jsonIndex(path, i)));
  return out;
}

std::string jsonChild(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string jsonIndex(const std::string& path, std::size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string describeJson(const json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    const double v = j.get<double>();
    return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  }
  std::string text = j.dump();
  constexpr std::size_t kMax = 40;
  if (text.size() > kMax) text = text.substr(0, kMax - 3) + "...";
  return text;
}

void requireObject(const json& j, const std::string& path, std::initializer_list<std::string_view> allowed) {
  if (!j.is_object()) failAt(path, "must be an object, got " + typeName(j) + " " + describeJson(j));
  for (const auto& [key, value] : j.items()) {
    bool known = false;
    for (std::string_view a : allowed) known = known || key == a;
    if (known) continue;
    std::string list;
    for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    failAt(jsonChild(path, key),
           "unknown key (allowed in " + (path.empty() ? std::string("the top level") : path) + ": " + list + ")");
  }
}

double readNumber(const json& j, const std::string& path) {
  if (!j.is_number()) failAt(path, "must be a number, got " + typeName(j) + " " + describeJson(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) failAt(path, "must be a finite number, got " + describeJson(j));
  return v;
}

math::Vec3 readVec3(const json& j, const std::string& path) {
  const auto v = readNumbers(j, path, 3);
  return {v[0], v[1], v[2]};
}

math::Vec3 readDirection(const json& j, const std::string& path) {
  const math::Vec3 v = readVec3(j, path);
  // Scaled first so that tiny or huge (finite) components do not under- or overflow.
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0.0) failAt(path, "must be a non-zero vector (a direction), got " + describeJson(j));
  const math::Vec3 s = v / m;
  return s / std::sqrt(s.x * s.x + s.y * s.y + s.z * s.z);
}

std::string readString(const json& j, const std::string& path) {
  if (!j.is_string()) failAt(path, "must be a string, got " + typeName(j) + " " + describeJson(j));
  return j.get<std::string>();
}

}  // namespace orbit::scene
