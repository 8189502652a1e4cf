#include "scene/teapot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/types.hpp"

namespace orbit::scene {
namespace {

using glm::dvec2;
using glm::dvec3;

/// A cubic Bézier segment: a point, first and second derivative at parameter t in [0, 1].
/// at(0) and at(1) are exactly the end points, so segments that share an end point produce
/// identical vertices there.
template <class V>
struct Cubic {
  V p0, p1, p2, p3;

  V at(double t) const {
    const double s = 1.0 - t;
    return (s * s * s) * p0 + (3.0 * s * s * t) * p1 + (3.0 * s * t * t) * p2 + (t * t * t) * p3;
  }
  V d1(double t) const {
    const double s = 1.0 - t;
    return (3.0 * s * s) * (p1 - p0) + (6.0 * s * t) * (p2 - p1) + (3.0 * t * t) * (p3 - p2);
  }
  V d2(double t) const { return (6.0 * (1.0 - t)) * (p2 - 2.0 * p1 + p0) + (6.0 * t) * (p3 - 2.0 * p2 + p1); }
};

template <class V>
Cubic<V> line(const V& a, const V& b) {
  return {a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b};
}

// The profile in (r, y) design units: r the distance from the axis, y the height. It runs from
// the bottom's centre counter-clockwise to the knob's top, so that (dy, -dr) points outwards.
// Joins are smooth (tangents parallel) except at the rim bead and the lid's groove, which are
// creases: each segment gets its own vertices, so the normals stay exact on both sides.
const std::array<Cubic<dvec2>, 8> kProfile{{
    line(dvec2(0.0, 0.0), dvec2(1.05, 0.0)),                   // flat bottom
    {{1.05, 0.0}, {1.30, 0.0}, {1.50, 0.45}, {1.50, 0.95}},    // rounded foot to the belly
    {{1.50, 0.95}, {1.50, 1.50}, {1.30, 1.95}, {1.05, 2.10}},  // shoulder
    {{1.05, 2.10}, {1.13, 2.14}, {1.14, 2.24}, {1.02, 2.26}},  // rim bead (crease below)
    line(dvec2(1.02, 2.26), dvec2(0.90, 2.24)),                // groove into the lid
    {{0.90, 2.24}, {0.80, 2.46}, {0.41, 2.54}, {0.17, 2.60}},  // lid dome (crease before)
    {{0.17, 2.60}, {0.09, 2.62}, {0.09, 2.70}, {0.20, 2.78}},  // knob neck
    {{0.20, 2.78}, {0.31, 2.86}, {0.24, 3.00}, {0.00, 3.00}},  // knob top, flat at the pole
}};

// Centre lines in the z = 0 plane (design units), and their cross-section radii as functions
// of s in [0, 1] along the whole path: along N = B x T (in the plane) and along B = +Z.
const std::array<Cubic<dvec3>, 1> kSpout{{
    {{1.00, 0.75, 0.0}, {2.10, 0.75, 0.0}, {2.00, 1.85, 0.0}, {2.75, 2.25, 0.0}},
}};
dvec2 spoutRadii(double s) {
  const double r = 0.17 + 0.28 * (1.0 - s) * (1.0 - s) + 0.05 * std::pow(s, 8.0);  // tapers, flares at the tip
  return {r, r};
}

const std::array<Cubic<dvec3>, 2> kHandle{{
    {{-1.10, 1.80, 0.0}, {-1.95, 2.05, 0.0}, {-2.40, 1.85, 0.0}, {-2.35, 1.30, 0.0}},
    {{-2.35, 1.30, 0.0}, {-2.30, 0.75, 0.0}, {-2.00, 0.45, 0.0}, {-1.20, 0.55, 0.0}},  // tangent continues the first
}};
dvec2 handleRadii(double) { return {0.13, 0.16}; }

glm::vec3 toFloat(const dvec3& v) { return glm::vec3(v); }

/// Two counter-clockwise triangles per cell of a (rows + 1) x (columns + 1) vertex grid starting
/// at `base`, columns along u and rows along v with the outward normal along du x dv. Cells that
/// collapse at a pole lose their degenerate triangle.
void gridTriangles(Mesh& m, std::uint32_t base, unsigned rows, unsigned columns) {
  const unsigned stride = columns + 1;
  auto emit = [&m](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3 &pa = m.positions[a], &pb = m.positions[b], &pc = m.positions[c];
    if (pa == pb || pb == pc || pc == pa) return;
    m.indices.insert(m.indices.end(), {a, b, c});
  };
  for (unsigned r = 0; r < rows; ++r) {
    for (unsigned c = 0; c < columns; ++c) {
      const std::uint32_t a = base + r * stride + c, b = a + 1, d = a + stride, e = d + 1;
      emit(a, b, e);
      emit(a, e, d);
    }
  }
}

void addBody(Mesh& m, unsigned rowsPerSegment, unsigned around) {
  // v follows the profile's arc length, sampled at the rows themselves.
  std::vector<double> arc{0.0};
  dvec2 previous = kProfile.front().at(0.0);
  for (const Cubic<dvec2>& seg : kProfile) {
    for (unsigned i = 1; i <= rowsPerSegment; ++i) {
      const dvec2 p = seg.at(static_cast<double>(i) / rowsPerSegment);
      arc.push_back(arc.back() + glm::length(p - previous));
      previous = p;
    }
  }
  const double total = arc.back();
  for (std::size_t k = 0; k < kProfile.size(); ++k) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (unsigned i = 0; i <= rowsPerSegment; ++i) {
      const double t = static_cast<double>(i) / rowsPerSegment;
      const dvec2 p = kProfile[k].at(t);
      const dvec2 d = kProfile[k].d1(t);
      const dvec2 n = glm::normalize(dvec2(d.y, -d.x));
      const double v = arc[k * rowsPerSegment + i] / total;
      for (unsigned j = 0; j <= around; ++j) {
        // phi grows counter-clockwise seen from +Y (a right-handed turn about +Y), so that
        // d/dphi x d/dt points outwards.
        const double phi = 2.0 * math::kPi * (j % around) / around;  // the seam repeats column 0 exactly
        const double c = std::cos(phi), s = std::sin(phi);
        m.positions.push_back(toFloat(dvec3(p.x * c, p.y, -p.x * s)));
        m.normals.push_back(toFloat(dvec3(n.x * c, n.y, -n.x * s)));
        m.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(around), static_cast<float>(v));
      }
    }
    gridTriangles(m, base, rowsPerSegment, around);
  }
}

/// A point of the swept tube and the two partial derivatives there: t along segment `seg`
/// (one of `count`), angle a around the centre line.
struct TubeSample {
  dvec3 position, dA, dT;
};

template <std::size_t N>
TubeSample tubeSample(const std::array<Cubic<dvec3>, N>& path, dvec2 (*radii)(double), std::size_t seg, double t,
                      double a) {
  const Cubic<dvec3>& c = path[seg];
  const dvec3 b(0.0, 0.0, 1.0);  // the path lies in z = 0
  const dvec3 d1 = c.d1(t), d2 = c.d2(t);
  const double speed = glm::length(d1);
  const dvec3 tangent = d1 / speed;
  const dvec3 normal = glm::cross(b, tangent);
  const dvec3 tangentRate = (d2 - tangent * glm::dot(tangent, d2)) / speed;  // dT/dt
  const dvec3 normalRate = glm::cross(b, tangentRate);
  // Radii are functions of s over the whole path; their rate per t by a central difference.
  const double s = (static_cast<double>(seg) + t) / static_cast<double>(N);
  const double h = 1e-5;
  const dvec2 r = radii(s);
  const dvec2 rRate = (radii(s + h) - radii(s - h)) / (2.0 * h * static_cast<double>(N));
  const double ca = std::cos(a), sa = std::sin(a);
  TubeSample out;
  out.position = c.at(t) + (r.x * ca) * normal + (r.y * sa) * b;
  out.dA = (-r.x * sa) * normal + (r.y * ca) * b;
  out.dT = d1 + (rRate.x * ca) * normal + (rRate.y * sa) * b + (r.x * ca) * normalRate;
  return out;
}

/// A disk closing the tube at parameter t of segment seg, facing `outward`.
template <std::size_t N>
void addCap(Mesh& m, const std::array<Cubic<dvec3>, N>& path, dvec2 (*radii)(double), std::size_t seg, double t,
            unsigned sides, bool atEnd) {
  const dvec3 d1 = path[seg].d1(t);
  const glm::vec3 outward = toFloat(glm::normalize(atEnd ? d1 : -d1));
  const auto centre = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(toFloat(path[seg].at(t)));
  m.normals.push_back(outward);
  m.uvs.emplace_back(0.5f, 0.5f);
  for (unsigned j = 0; j < sides; ++j) {
    const double a = 2.0 * math::kPi * j / sides;
    m.positions.push_back(toFloat(tubeSample(path, radii, seg, t, a).position));
    m.normals.push_back(outward);
    m.uvs.emplace_back(static_cast<float>(0.5 + 0.5 * std::cos(a)), static_cast<float>(0.5 + 0.5 * std::sin(a)));
  }
  // The ring turns counter-clockwise about the tangent (from N towards B).
  for (unsigned j = 0; j < sides; ++j) {
    const std::uint32_t p = centre + 1 + j, q = centre + 1 + (j + 1) % sides;
    if (atEnd)
      m.indices.insert(m.indices.end(), {centre, p, q});
    else
      m.indices.insert(m.indices.end(), {centre, q, p});
  }
}

template <std::size_t N>
void addTube(Mesh& m, const std::array<Cubic<dvec3>, N>& path, dvec2 (*radii)(double), unsigned rowsPerSegment,
             unsigned sides) {
  for (std::size_t k = 0; k < N; ++k) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    for (unsigned i = 0; i <= rowsPerSegment; ++i) {
      const double t = static_cast<double>(i) / rowsPerSegment;
      for (unsigned j = 0; j <= sides; ++j) {
        const double a = 2.0 * math::kPi * (j % sides) / sides;  // the seam repeats column 0 exactly
        const TubeSample p = tubeSample(path, radii, k, t, a);
        m.positions.push_back(toFloat(p.position));
        m.normals.push_back(toFloat(glm::normalize(glm::cross(p.dA, p.dT))));
        m.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(sides),
                           static_cast<float>((static_cast<double>(k) + t) / static_cast<double>(N)));
      }
    }
    gridTriangles(m, base, rowsPerSegment, sides);
  }
  addCap(m, path, radii, 0, 0.0, sides, false);
  addCap(m, path, radii, N - 1, 1.0, sides, true);
}

}  // namespace

Mesh makeTeapot(unsigned detail) {
  if (detail < 4) throw InputError("teapot: detail must be at least 4 (got " + std::to_string(detail) + ")");
  Mesh m;
  addBody(m, detail, 4 * detail);
  addTube(m, kSpout, spoutRadii, 2 * detail, 2 * detail);
  addTube(m, kHandle, handleRadii, 2 * detail, 2 * detail);

  // Centre the bounds on the origin and scale the largest extent to 2.
  Bounds b = m.bounds();
  const glm::vec3 size = b.max - b.min;
  const float scale = 2.0f / std::max({size.x, size.y, size.z});
  const glm::vec3 centre = b.center();
  for (glm::vec3& p : m.positions) p = (p - centre) * scale;

  m.materials = {defaultMaterial()};
  m.triangleMaterial.assign(m.triangleCount(), 0);
  return m;
}

}  // namespace orbit::scene
