#include "scene/point_cloud.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "base/error.hpp"
#include "scene/obj_loader.hpp"
#include "scene/text_file.hpp"

namespace orbit::scene {
namespace {

bool isObjPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".obj";
}

/// The numbers of one line, separated by spaces or tabs (at most 7: one more than allowed).
std::vector<double> numbersOf(std::string_view line, const std::string& where) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < line.size() && out.size() < 7) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i == line.size()) break;
    std::size_t end = i;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + end, v);
    if (ec != std::errc() || ptr != line.data() + end)
      throw InputError(where + ": '" + std::string(line.substr(i, end - i)) + "' is not a number");
    if (!(std::abs(v) <= 3.4028234663852886e38))  // registration works in float too
      throw InputError(where + ": '" + std::string(line.substr(i, end - i)) + "' is not finite or past a float's range");
    out.push_back(v);
    i = end;
  }
  return out;
}

}  // namespace

PointCloud parsePointText(const std::string& text, const std::string& what) {
  PointCloud out;
  std::size_t lineNumber = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++lineNumber;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') continue;
    const std::string where = what + ": line " + std::to_string(lineNumber);
    const std::vector<double> v = numbersOf(line, where);
    if (v.size() != 3 && v.size() != 6)
      throw InputError(where + ": expected x y z or x y z nx ny nz, got " + std::to_string(v.size()) + " numbers");
    const bool withNormal = v.size() == 6;
    if (!out.points.empty() && withNormal != !out.normals.empty())
      throw InputError(where + ": every point has a normal or none does");
    out.points.emplace_back(v[0], v[1], v[2]);
    if (withNormal) {
      const math::Vec3 n(v[3], v[4], v[5]);
      const double len = glm::length(n);
      if (!(len > 0.0)) throw InputError(where + ": the normal is zero");
      out.normals.push_back(n / len);
    }
  }
  if (out.points.empty()) throw InputError(what + ": no points");
  return out;
}

PointCloud loadPointCloud(const std::string& path) {
  if (isObjPath(path)) {
    ObjPoints obj = loadObjPoints(path);
    if (obj.positions.empty()) throw InputError("OBJ '" + path + "': no vertices");
    for (std::size_t i = 0; i < obj.positions.size(); ++i)
      for (int k = 0; k < 3; ++k)
        if (!std::isfinite(obj.positions[i][k]))  // tinyobjloader reads floats: 1e39 is inf
          throw InputError("OBJ '" + path + "': vertex " + std::to_string(i + 1) +
                           " is not finite or past a float's range");
    return {std::move(obj.positions), std::move(obj.normals), std::move(obj.triangles)};
  }
  return parsePointText(readUserText(path, "point file", true), path);
}

}  // namespace orbit::scene
