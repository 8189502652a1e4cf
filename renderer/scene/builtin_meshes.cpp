#include "scene/builtin_meshes.hpp"

#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/types.hpp"

namespace orbit::scene {
namespace {

constexpr std::array<std::string_view, 4> kNames{"cube", "sphere", "torus", "teapot"};

Mesh withDefaultMaterial(Mesh m) {
  m.materials = {defaultMaterial()};
  m.triangleMaterial.assign(m.triangleCount(), 0);
  return m;
}

/// Indices of a (rows + 1) x (columns + 1) vertex grid, two counter-clockwise triangles a cell
/// when the grid's u runs along columns and v along rows with the surface normal = du x dv.
void gridTriangles(Mesh& m, unsigned rows, unsigned columns) {
  const unsigned stride = columns + 1;
  for (unsigned r = 0; r < rows; ++r) {
    for (unsigned c = 0; c < columns; ++c) {
      const std::uint32_t a = r * stride + c, b = a + 1, d = a + stride, e = d + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
  }
}

}  // namespace

std::span<const std::string_view> builtinMeshNames() { return kNames; }

Mesh builtinMesh(std::string_view name) {
  const auto withClosedness = [](Mesh m) {
    m.closed = isClosed(m);
    return m;
  };
  if (name == "cube") return withClosedness(makeCube());
  if (name == "sphere") return withClosedness(makeSphere());
  if (name == "torus") return withClosedness(makeTorus());
  if (name == "teapot") return withClosedness(makeTeapot());
  std::string known;
  for (std::string_view n : kNames) known += (known.empty() ? "" : ", ") + std::string(n);
  throw InputError("unknown built-in mesh '" + std::string(name) + "' (known: " + known + ")");
}

Mesh makeCube() {
  Mesh m;
  // Each face: its normal n and two in-plane axes u, v with u x v = n.
  const std::array<std::array<glm::vec3, 3>, 6> faces{{{glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0)},
                                                       {glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 1, 0)},
                                                       {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1)},
                                                       {glm::vec3(0, -1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)},
                                                       {glm::vec3(0, 0, 1), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                                                       {glm::vec3(0, 0, -1), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0)}}};
  for (const auto& [n, u, v] : faces) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const std::array<glm::vec2, 4> corners{glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)};
    for (const glm::vec2& c : corners) {
      m.positions.push_back(n + c.x * u + c.y * v);
      m.normals.push_back(n);
      m.uvs.push_back(0.5f * (c + 1.0f));
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  return withDefaultMaterial(std::move(m));
}

Mesh makeSphere(unsigned rings, unsigned segments) {
  if (rings < 2 || segments < 3) throw InputError("sphere: at least 2 rings and 3 segments");
  Mesh m;
  for (unsigned r = 0; r <= rings; ++r) {
    const double theta = math::kPi * r / rings;  // from the south pole (-Y) up
    for (unsigned s = 0; s <= segments; ++s) {
      const double phi = 2.0 * math::kPi * s / segments;
      // Longitude runs so that d/dphi x d/dtheta points outwards.
      const glm::vec3 p(static_cast<float>(-std::sin(theta) * std::sin(phi)), static_cast<float>(-std::cos(theta)),
                        static_cast<float>(-std::sin(theta) * std::cos(phi)));
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(segments),
                         static_cast<float>(r) / static_cast<float>(rings));
    }
  }
  gridTriangles(m, rings, segments);
  return withDefaultMaterial(std::move(m));
}

Mesh makeTorus(float major, float minor, unsigned rings, unsigned sides) {
  if (!(major > minor && minor > 0.0f) || rings < 3 || sides < 3)
    throw InputError("torus: need major > minor > 0 and at least 3 rings and sides");
  Mesh m;
  const float scale = 1.0f / (major + minor);  // largest extent 2
  for (unsigned r = 0; r <= sides; ++r) {
    const double a = 2.0 * math::kPi * r / sides;  // around the tube
    for (unsigned s = 0; s <= rings; ++s) {
      const double b = 2.0 * math::kPi * s / rings;  // around the axis
      const glm::vec3 dir(static_cast<float>(std::cos(b)), 0.0f, static_cast<float>(-std::sin(b)));
      const glm::vec3 n =
          static_cast<float>(std::cos(a)) * dir + glm::vec3(0.0f, static_cast<float>(std::sin(a)), 0.0f);
      m.positions.push_back(scale * (major * dir + minor * n));
      m.normals.push_back(n);
      m.uvs.emplace_back(static_cast<float>(s) / static_cast<float>(rings),
                         static_cast<float>(r) / static_cast<float>(sides));
    }
  }
  gridTriangles(m, sides, rings);
  return withDefaultMaterial(std::move(m));
}

}  // namespace orbit::scene
