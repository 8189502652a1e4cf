#include "math/vertex_transform.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "math/error.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

/// The float form of a checked transform, laid out for the inner loop.
struct FloatTransform {
  float qx, qy, qz, qw, tx, ty, tz, s;
};

/// The inner loop, written as plain float arithmetic on restrict pointers so that the compiler
/// vectorizes it (this file is built with -O3).
void poseRange(const PackedVertex* __restrict in, PackedVertex* __restrict out, std::size_t count,
               const FloatTransform f) {
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec4 p = in[i].position, n = in[i].normal;
    // t = 2 u × p; p' = p + w t + u × t (the cross-product form of q p q*).
    const float tpx = 2.0f * (f.qy * p.z - f.qz * p.y), tpy = 2.0f * (f.qz * p.x - f.qx * p.z),
                tpz = 2.0f * (f.qx * p.y - f.qy * p.x);
    const float rpx = p.x + f.qw * tpx + (f.qy * tpz - f.qz * tpy);
    const float rpy = p.y + f.qw * tpy + (f.qz * tpx - f.qx * tpz);
    const float rpz = p.z + f.qw * tpz + (f.qx * tpy - f.qy * tpx);
    const float tnx = 2.0f * (f.qy * n.z - f.qz * n.y), tny = 2.0f * (f.qz * n.x - f.qx * n.z),
                tnz = 2.0f * (f.qx * n.y - f.qy * n.x);
    out[i].position = glm::vec4(f.s * rpx + f.tx, f.s * rpy + f.ty, f.s * rpz + f.tz, 1.0f);
    out[i].normal = glm::vec4(n.x + f.qw * tnx + (f.qy * tnz - f.qz * tny), n.y + f.qw * tny + (f.qz * tnx - f.qx * tnz),
                              n.z + f.qw * tnz + (f.qx * tny - f.qy * tnx), 0.0f);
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
  const double pu = floatUlp(std::max(glm::length(pin), glm::length(ref.position)));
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

void poseVertices(std::span<const PackedVertex> in, std::span<PackedVertex> out, const RigidTransform& transform,
                  unsigned threads) {
  if (in.size() != out.size()) throw InputError("poseVertices: input and output sizes differ");
  const RigidTransform t = checked(transform);
  const FloatTransform f{static_cast<float>(t.rotation.x), static_cast<float>(t.rotation.y),
                         static_cast<float>(t.rotation.z), static_cast<float>(t.rotation.w),
                         static_cast<float>(t.translation.x), static_cast<float>(t.translation.y),
                         static_cast<float>(t.translation.z), static_cast<float>(t.scale)};
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  // Below ~64k vertices a thread costs more to start than it saves.
  const std::size_t perThread = std::max<std::size_t>(65536, (in.size() + threads - 1) / threads);
  std::vector<std::jthread> workers;
  std::size_t begin = 0;
  for (; begin + perThread < in.size(); begin += perThread)
    workers.emplace_back([&, begin] { poseRange(in.data() + begin, out.data() + begin, perThread, f); });
  poseRange(in.data() + begin, out.data() + begin, in.size() - begin, f);
}

}  // namespace orbit::math
