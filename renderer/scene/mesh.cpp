#include "scene/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

#include <meshoptimizer.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "base/error.hpp"

namespace orbit::scene {

Material colorMaterial(std::string name, glm::vec3 diffuse) {
  Material m;
  m.name = std::move(name);
  m.diffuse = diffuse;
  return m;
}

Material defaultMaterial() { return colorMaterial("default", glm::vec3(0.8f)); }

void Bounds::add(const glm::vec3& p) {
  min = glm::min(min, p);
  max = glm::max(max, p);
}

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  add(b.min);
  add(b.max);
}

glm::vec3 Bounds::center() const { return empty() ? glm::vec3(0.0f) : 0.5f * (min + max); }

float Bounds::radius() const { return empty() ? 0.0f : 0.5f * glm::length(max - min); }

Bounds Mesh::bounds() const {
  Bounds b;
  for (const glm::vec3& p : positions) b.add(p);
  return b;
}

std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions,
                                     const std::vector<std::uint32_t>& indices) {
  // Accumulate in double: a vertex shared by thousands of thin triangles keeps its digits.
  std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::dvec3 a(positions[indices[t]]), b(positions[indices[t + 1]]), c(positions[indices[t + 2]]);
    const glm::dvec3 n = glm::cross(b - a, c - a);  // length = twice the area
    for (int k = 0; k < 3; ++k) sum[indices[t + k]] += n;
  }
  std::vector<glm::vec3> normals(positions.size());
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const double len = glm::length(sum[i]);
    normals[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

bool isClosed(std::span<const std::uint32_t> triangles, std::size_t vertexCount) {
  // Outgoing edges of each vertex, compressed: targets[offset[v] .. offset[v + 1]).
  std::vector<std::uint32_t> offset(vertexCount + 1, 0);
  const auto degenerate = [&](std::size_t t) {
    const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
    return a == b || b == c || a == c;
  };
  std::size_t used = 0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    if (degenerate(t)) continue;
    ++used;
    for (int k = 0; k < 3; ++k) ++offset[triangles[t + k] + 1];
  }
  if (used == 0) return false;
  for (std::size_t v = 0; v < vertexCount; ++v) offset[v + 1] += offset[v];
  std::vector<std::uint32_t> targets(offset[vertexCount]);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    if (degenerate(t)) continue;
    for (int k = 0; k < 3; ++k) targets[fill[triangles[t + k]]++] = triangles[t + (k + 1) % 3];
  }
  const auto count = [&](std::uint32_t from, std::uint32_t to) {
    return std::count(targets.begin() + offset[from], targets.begin() + offset[from + 1], to);
  };
  for (std::uint32_t a = 0; a < vertexCount; ++a)
    for (std::uint32_t i = offset[a]; i < offset[a + 1]; ++i)
      if (count(a, targets[i]) != 1 || count(targets[i], a) != 1) return false;
  return true;
}

bool isClosed(const Mesh& mesh) {
  // Weld on a grid a millionth of the mesh's size: generated seams meet up to rounding
  // (sin 2π is not 0), and -0 equals 0. A pair that straddles a grid line stays apart, which
  // only makes the answer "open", the safe one.
  const Bounds b = mesh.bounds();
  const float extent = b.empty() ? 1.0f : std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z, 1e-30f});
  const double cell = 1e-6 * extent;
  std::map<std::tuple<long long, long long, long long>, std::uint32_t> idOf;
  std::vector<std::uint32_t> weld(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    // Measured from the box's corner, so that a mesh far from the origin stays within range.
    const glm::vec3 d = p - b.min;
    const std::tuple<long long, long long, long long> key{std::llround(d.x / cell), std::llround(d.y / cell),
                                                          std::llround(d.z / cell)};
    weld[i] = idOf.try_emplace(key, static_cast<std::uint32_t>(idOf.size())).first->second;
  }
  std::vector<std::uint32_t> triangles(mesh.indices.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) triangles[i] = weld[mesh.indices[i]];
  return isClosed(triangles, idOf.size());
}

void validate(const Mesh& mesh, const std::string& what) {
  const std::size_t n = mesh.positions.size();
  if (mesh.normals.size() != n || mesh.uvs.size() != n || (!mesh.colors.empty() && mesh.colors.size() != n))
    throw InputError(what + ": attribute arrays differ in length");
  if (mesh.indices.size() % 3 != 0) throw InputError(what + ": index count is not a multiple of 3");
  for (std::uint32_t i : mesh.indices)
    if (i >= n) throw InputError(what + ": vertex index " + std::to_string(i) + " is out of range");
  const auto finite = [](const auto& v) {
    for (int k = 0; k < v.length(); ++k)
      if (!std::isfinite(v[k])) return false;
    return true;
  };
  for (const glm::vec3& p : mesh.positions)
    if (!finite(p)) throw InputError(what + ": a vertex position is not finite");
  for (const glm::vec3& normal : mesh.normals)
    if (!finite(normal)) throw InputError(what + ": a vertex normal is not finite");
  for (const glm::vec2& uv : mesh.uvs)
    if (!finite(uv)) throw InputError(what + ": a texture coordinate is not finite");
  for (const glm::vec4& c : mesh.colors)
    if (!finite(c)) throw InputError(what + ": a vertex colour is not finite");
  if (mesh.materials.empty()) throw InputError(what + ": no material");
  if (mesh.triangleMaterial.size() != mesh.triangleCount())
    throw InputError(what + ": one material per triangle expected");
  for (std::uint32_t m : mesh.triangleMaterial)
    if (m >= mesh.materials.size()) throw InputError(what + ": material index out of range");
}

void optimizeTriangleOrder(Mesh& mesh) {
  const std::size_t triangles = mesh.triangleCount();
  std::vector<std::uint32_t> order(triangles);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return mesh.triangleMaterial[a] < mesh.triangleMaterial[b];
  });
  std::vector<std::uint32_t> indices(mesh.indices.size()), materials(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    std::copy_n(mesh.indices.begin() + 3 * order[t], 3, indices.begin() + 3 * t);
    materials[t] = mesh.triangleMaterial[order[t]];
  }
  for (std::size_t first = 0; first < triangles;) {
    std::size_t last = first;
    while (last < triangles && materials[last] == materials[first]) ++last;
    const std::size_t count = 3 * (last - first);
    std::uint32_t* range = indices.data() + 3 * first;
    meshopt_optimizeVertexCache(range, range, count, mesh.positions.size());
    first = last;
  }
  mesh.indices = std::move(indices);
  mesh.triangleMaterial = std::move(materials);
}

}  // namespace orbit::scene
