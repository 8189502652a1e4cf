#include "math/vertex_transform.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

/// The inner loop, written as plain float arithmetic on restrict pointers so that the compiler
/// vectorizes it (this file is built with -O3). Same rows, same order of operations as the
/// shader's applyRows, but without fused multiply-adds (not in the baseline x86-64 ISA).
void poseRange(const PackedVertex* __restrict in, PackedVertex* __restrict out, std::size_t count,
               const PosingRows& rows) {
  const auto& p = rows.position;
  const auto& n = rows.normal;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec4 a = in[i].position, b = in[i].normal;
    out[i].position = glm::vec4(p[0][0] * a.x + (p[0][1] * a.y + (p[0][2] * a.z + p[0][3])),
                                p[1][0] * a.x + (p[1][1] * a.y + (p[1][2] * a.z + p[1][3])),
                                p[2][0] * a.x + (p[2][1] * a.y + (p[2][2] * a.z + p[2][3])), 1.0f);
    out[i].normal =
        glm::vec4(n[0][0] * b.x + (n[0][1] * b.y + n[0][2] * b.z), n[1][0] * b.x + (n[1][1] * b.y + n[1][2] * b.z),
                  n[2][0] * b.x + (n[2][1] * b.y + n[2][2] * b.z), 0.0f);
  }
}

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

float objectIndexBits(std::uint32_t index) { return std::bit_cast<float>(index); }

RigidTransform checked(const RigidTransform& t) {
  RigidTransform out = t;
  out.rotation = normalize(t.rotation);  // throws for zero, NaN and infinity
  if (!finite(t.translation)) throw InputError("transform: translation is not finite");
  if (!(std::isfinite(t.scale) && t.scale > 0.0)) throw InputError("transform: scale must be finite and positive");
  return out;
}

PosedVertex poseReference(const RigidTransform& t, const PackedVertex& v) {
  const Vec3 p(v.position.x, v.position.y, v.position.z), n(v.normal.x, v.normal.y, v.normal.z);
  return {t.scale * rotate(t.rotation, p) + t.translation, rotate(t.rotation, n)};
}

double floatUlp(double m) {
  m = std::abs(m);
  if (m < 1.1754943508222875e-38) return 1.401298464324817e-45;  // subnormal spacing
  int e = 0;
  std::frexp(m, &e);  // m = f 2^e, f in [0.5, 1): floats there are 2^(e - 24) apart
  return std::ldexp(1.0, e - 24);
}

void PoseError::merge(const PoseError& o) {
  positionUlps = std::max(positionUlps, o.positionUlps);
  normalUlps = std::max(normalUlps, o.normalUlps);
  normalLengthUlps = std::max(normalLengthUlps, o.normalLengthUlps);
}

double PoseError::worst() const { return std::max({positionUlps, normalUlps, normalLengthUlps}); }

PoseError poseError(const RigidTransform& t, const PackedVertex& in, const PackedVertex& out) {
  const PosedVertex ref = poseReference(t, in);
  const Vec3 p(out.position.x, out.position.y, out.position.z), n(out.normal.x, out.normal.y, out.normal.z);
  const Vec3 pin(in.position.x, in.position.y, in.position.z), nin(in.normal.x, in.normal.y, in.normal.z);
  // Float arithmetic rounds at the size of what it handles: the input, the scaled and rotated
  // input and the translation before they add up, and the result. When s·R·p and t nearly
  // cancel, the result is small but its rounding is the size of the terms.
  const double pu = floatUlp(
      std::max({glm::length(pin), t.scale * glm::length(pin), glm::length(t.translation), glm::length(ref.position)}));
  const double nu = floatUlp(std::max(glm::length(nin), glm::length(ref.normal)));
  PoseError e;
  for (int k = 0; k < 3; ++k) {
    e.positionUlps = std::max(e.positionUlps, std::abs(p[k] - ref.position[k]) / pu);
    e.normalUlps = std::max(e.normalUlps, std::abs(n[k] - ref.normal[k]) / nu);
  }
  e.normalLengthUlps = std::abs(glm::length(n) - glm::length(nin)) / floatUlp(1.0);
  if (out.position.w != 1.0f || out.normal.w != 0.0f) e.positionUlps = INFINITY;
  return e;
}

AffineTransform affine(const RigidTransform& transform) {
  const RigidTransform t = checked(transform);
  const Mat3 r = toMat3(t.rotation);
  AffineTransform a;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) a.linear[col][row] = t.scale * r[col][row];
  a.translation = t.translation;
  a.normal = r;
  return a;
}

AffineTransform affine(const Mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) throw InputError("transform: a matrix entry is not finite");
  if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
    throw InputError("transform: the matrix's last row is not 0, 0, 0, 1");
  AffineTransform a;
  a.linear = Mat3(m);
  a.translation = Vec3(m[3]);
  // The cofactor matrix, det·A^-T, exists for a singular A too (a node scaled to zero for a
  // while): its columns are cross products of A's.
  const Mat3 cofactor(glm::cross(a.linear[1], a.linear[2]), glm::cross(a.linear[2], a.linear[0]),
                      glm::cross(a.linear[0], a.linear[1]));
  const double det = glm::determinant(a.linear);
  if (!std::isfinite(det)) throw InputError("transform: the matrix is too large");
  if (det != 0.0) {
    a.normal = cofactor * (std::copysign(1.0, det) / std::cbrt(det * det));
  } else {
    double largest = 0.0;
    for (int c = 0; c < 3; ++c) largest = std::max(largest, glm::length(cofactor[c]));
    a.normal = largest > 0.0 ? cofactor / largest : Mat3(1.0);
  }
  return a;
}

AffineTransform compose(const AffineTransform& a, const AffineTransform& b) {
  return {a.linear * b.linear, a.linear * b.translation + a.translation, a.normal * b.normal};
}

PosingRows posingRows(const AffineTransform& t) {
  PosingRows rows{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      rows.position[row][col] = static_cast<float>(t.linear[col][row]);
      rows.normal[row][col] = static_cast<float>(t.normal[col][row]);
    }
    rows.position[row][3] = static_cast<float>(t.translation[row]);
    rows.normal[row][3] = 0.0f;
  }
  for (const auto* block : {&rows.position, &rows.normal})
    for (const auto& r : *block)
      for (const float x : r)
        if (!std::isfinite(x)) throw InputError("transform: an entry does not fit a float (or is not finite)");
  return rows;
}

PosingRows posingRows(const RigidTransform& transform) { return posingRows(affine(transform)); }

PosedVertex poseReference(const AffineTransform& t, const PackedVertex& v) {
  const Vec3 p(v.position.x, v.position.y, v.position.z), n(v.normal.x, v.normal.y, v.normal.z);
  return {t.linear * p + t.translation, t.normal * n};
}

void poseVertices(std::span<const PackedVertex> in, std::span<PackedVertex> out, const AffineTransform& transform,
                  unsigned threads) {
  if (in.size() != out.size()) throw InternalError("poseVertices: input and output sizes differ");
  const PosingRows f = posingRows(transform);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Below ~64k vertices a thread costs more to start than it saves.
  const std::size_t perThread = std::max<std::size_t>(65536, (in.size() + threads - 1) / threads);
  std::vector<std::jthread> workers;
  std::size_t begin = 0;
  for (; begin + perThread < in.size(); begin += perThread)
    workers.emplace_back([&, begin] { poseRange(in.data() + begin, out.data() + begin, perThread, f); });
  poseRange(in.data() + begin, out.data() + begin, in.size() - begin, f);
}

void poseVertices(std::span<const PackedVertex> in, std::span<PackedVertex> out, const RigidTransform& transform,
                  unsigned threads) {
  if (in.size() != out.size()) throw InternalError("poseVertices: input and output sizes differ");
  poseVertices(in, out, affine(transform), threads);
}

}  // namespace orbit::math
