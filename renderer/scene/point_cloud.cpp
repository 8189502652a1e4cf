#include "scene/point_cloud.hpp"

#include <algorithm>
#include <array>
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

/// Up to 7 numbers of one line (one more than allowed), separated by spaces or tabs.
struct LineNumbers {
  std::array<double, 7> v{};
  std::size_t count = 0;
};

/// `where` names the line in an error; it is only built when one is thrown.
template <class Where>
LineNumbers numbersOf(std::string_view line, const Where& where) {
  LineNumbers out;
  std::size_t i = 0;
  while (i < line.size() && out.count < out.v.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i == line.size()) break;
    std::size_t end = i;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '\r') ++end;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(line.data() + i, line.data() + end, v);
    if (ec != std::errc() || ptr != line.data() + end)
      throw InputError(where() + ": '" + std::string(line.substr(i, end - i)) + "' is not a number");
    if (!(std::abs(v) <= 3.4028234663852886e38))  // registration works in float too
      throw InputError(where() + ": '" + std::string(line.substr(i, end - i)) +
                       "' is not finite or past a float's range");
    out.v[out.count++] = v;
    i = end;
  }
  return out;
}

}  // namespace

namespace {

/// Point lines, one at a time.
class PointLines {
 public:
  explicit PointLines(const std::string& what) : what_(what) {}
  void add(std::string_view line) {
    ++lineNumber_;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#') return;
    const auto where = [this] { return what_ + ": line " + std::to_string(lineNumber_); };
    const LineNumbers numbers = numbersOf(line, where);
    const auto& v = numbers.v;
    if (numbers.count != 3 && numbers.count != 6)
      throw InputError(where() + ": expected x y z or x y z nx ny nz, got " + std::to_string(numbers.count) +
                       " numbers");
    const bool withNormal = numbers.count == 6;
    if (!out_.points.empty() && withNormal != !out_.normals.empty())
      throw InputError(where() + ": every point has a normal or none does");
    out_.points.emplace_back(v[0], v[1], v[2]);
    if (withNormal) {
      // Scaled to its largest component first: the length of (0, 0, 1e-160) is not representable.
      const double largest = std::max({std::abs(v[3]), std::abs(v[4]), std::abs(v[5])});
      if (!(largest > 0.0)) throw InputError(where() + ": the normal is zero");
      const math::Vec3 n = math::Vec3(v[3], v[4], v[5]) / largest;
      out_.normals.push_back(n / glm::length(n));
    }
  }
  PointCloud finish() {
    if (out_.points.empty()) throw InputError(what_ + ": no points");
    return std::move(out_);
  }

 private:
  const std::string& what_;
  std::size_t lineNumber_ = 0;
  PointCloud out_;
};

}  // namespace

PointCloud parsePointText(const std::string& text, const std::string& what) {
  PointLines lines(what);
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    lines.add(std::string_view(text.data() + start, end - start));
    start = end + 1;
  }
  return lines.finish();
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
  PointLines lines(path);
  forEachUserLine(path, "point file", [&lines](std::string_view line) { lines.add(line); });
  return lines.finish();
}

}  // namespace orbit::scene
