#pragma once
// What every fuzz target checks beyond "no crash, no sanitizer report": a parser either refuses
// its input with an InputError (the one kind of failure bad input may cause) or returns values
// that keep the documented invariants. A broken invariant stops the run the way a crash does,
// so libFuzzer saves the input.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <glm/geometric.hpp>

#include "math/types.hpp"
#include "scene/mesh.hpp"

namespace orbit::fuzz {

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

inline void require(bool condition, const char* what) {
  if (!condition) fail(what);
}

inline bool finite(const math::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// A rotation the program hands on: finite and of unit length (to the precision of a double
/// normalization).
inline void requireUnit(const math::Quat& q, const char* what) {
  const double norm2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
  if (!(std::abs(norm2 - 1.0) < 1e-9)) fail(what);
}

/// A mesh the loaders hand on: whole triangles, attribute arrays of one length, indices and
/// materials in range, finite positions and normals.
inline void requireValidMesh(const scene::Mesh& mesh) {
  const std::size_t n = mesh.positions.size();
  require(n > 0 && !mesh.indices.empty() && mesh.indices.size() % 3 == 0, "a mesh without whole triangles");
  require(mesh.normals.size() == n && mesh.uvs.size() == n, "attribute arrays of different lengths");
  require(mesh.triangleMaterial.size() * 3 == mesh.indices.size(), "a material count unlike the triangles'");
  for (std::uint32_t i : mesh.indices) require(i < n, "an index out of range");
  for (std::uint32_t m : mesh.triangleMaterial) require(m < mesh.materials.size(), "a material out of range");
  for (std::size_t v = 0; v < n; ++v) {
    const glm::vec3& p = mesh.positions[v];
    const glm::vec3& normal = mesh.normals[v];
    require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "a non-finite position");
    require(std::isfinite(normal.x) && std::isfinite(normal.y) && std::isfinite(normal.z), "a non-finite normal");
  }
}

}  // namespace orbit::fuzz
