#include "scene/mesh.hpp"

#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "math/error.hpp"

namespace orbit::scene {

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

std::vector<glm::vec3> smoothNormals(const std::vector<glm::vec3>& positions, const std::vector<std::uint32_t>& indices) {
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

void validate(const Mesh& mesh, const std::string& what) {
  const std::size_t n = mesh.positions.size();
  if (mesh.normals.size() != n || mesh.uvs.size() != n)
    throw InputError(what + ": attribute arrays differ in length");
  if (mesh.indices.size() % 3 != 0) throw InputError(what + ": index count is not a multiple of 3");
  for (std::uint32_t i : mesh.indices)
    if (i >= n) throw InputError(what + ": vertex index " + std::to_string(i) + " is out of range");
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(what + ": a vertex position is not finite");
  if (mesh.materials.empty()) throw InputError(what + ": no material");
  if (mesh.triangleMaterial.size() != mesh.triangleCount())
    throw InputError(what + ": one material per triangle expected");
  for (std::uint32_t m : mesh.triangleMaterial)
    if (m >= mesh.materials.size()) throw InputError(what + ": material index out of range");
}

}  // namespace orbit::scene
