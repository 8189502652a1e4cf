// The CPU side of vertex posing: the float path against the double reference, thread counts,
// the ULP measure itself, and refusal of bad transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "base/error.hpp"
#include "math/vertex_transform.hpp"

namespace vertex_transform_test {

using namespace orbit::math;

std::vector<PackedVertex> vertices(std::size_t n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), e(-3.0f, 3.0f);
  std::vector<PackedVertex> v(n);
  for (auto& x : v) {
    const float s = std::pow(10.0f, e(rng));
    const glm::vec3 nrm = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0, 0, 1e-3f));
    x = {glm::vec4(s * u(rng), s * u(rng), s * u(rng), 1.0f), glm::vec4(nrm, 0.0f)};
  }
  return v;
}

TEST(FloatUlp, IsTheSpacingOfFloats) {
  EXPECT_EQ(floatUlp(1.0), std::ldexp(1.0, -23));
  EXPECT_EQ(floatUlp(1.5), std::ldexp(1.0, -23));
  EXPECT_EQ(floatUlp(0.75), std::ldexp(1.0, -24));
  EXPECT_EQ(floatUlp(1024.0), std::ldexp(1.0, -13));
  EXPECT_EQ(floatUlp(-2.0), std::ldexp(1.0, -22));
  // Independent check: nextafter in float.
  for (float f : {0.001f, 0.3f, 7.0f, 123456.0f}) EXPECT_EQ(floatUlp(f), std::nextafter(f, 1e30f) - f) << f;
}

TEST(PoseVertices, FloatPathWithinFourUlpsOfTheReference) {
  const auto in = vertices(200000);
  std::vector<PackedVertex> out(in.size());
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  PoseError worst;
  for (int k = 0; k < 20; ++k) {
    const RigidTransform t =
        checked({Quat(g(rng), g(rng), g(rng), g(rng)), Vec3(g(rng), g(rng), g(rng)), std::exp(g(rng))});
    poseVertices(in, out, t, 1);
    for (std::size_t i = 0; i < in.size(); i += 7) worst.merge(poseError(t, in[i], out[i]));
  }
  std::printf("CPU float path, largest error: positions %.2f, normals %.2f ULPs\n", worst.positionUlps,
              worst.normalUlps);
  EXPECT_LE(worst.positionUlps, 4.0);
  EXPECT_LE(worst.normalUlps, 4.0);
  EXPECT_LE(worst.normalLengthUlps, 4.0);
}

TEST(PoseVertices, EveryThreadCountGivesTheSameBits) {
  const auto in = vertices(300001);
  const RigidTransform t{Quat(0.3, -0.5, 0.7, 0.2), Vec3(1, 2, 3), 2.5};
  std::vector<PackedVertex> one(in.size()), many(in.size()), all(in.size());
  poseVertices(in, one, t, 1);
  poseVertices(in, many, t, 7);
  poseVertices(in, all, t, 0);
  EXPECT_EQ(std::memcmp(one.data(), many.data(), one.size() * sizeof(PackedVertex)), 0);
  EXPECT_EQ(std::memcmp(one.data(), all.data(), one.size() * sizeof(PackedVertex)), 0);
  for (std::size_t i = 0; i < in.size(); i += 1000) {
    EXPECT_EQ(one[i].position.w, 1.0f);
    EXPECT_EQ(one[i].normal.w, 0.0f);
  }
}

TEST(PoseVertices, RefusesBadTransformsAndMismatchedSizes) {
  std::vector<PackedVertex> a(4), b(5);
  EXPECT_THROW(poseVertices(a, b, RigidTransform{}), orbit::InternalError);  // a caller's bug, not bad input
  for (const RigidTransform& bad :
       {RigidTransform{Quat(0, 0, 0, 0), Vec3(0), 1.0}, RigidTransform{Quat(NAN, 0, 0, 1), Vec3(0), 1.0},
        RigidTransform{Quat(1, 0, 0, 0), Vec3(INFINITY, 0, 0), 1.0}, RigidTransform{Quat(1, 0, 0, 0), Vec3(0), -1.0},
        RigidTransform{Quat(1, 0, 0, 0), Vec3(0), 0.0}})
    EXPECT_THROW(checked(bad), orbit::InputError);
  EXPECT_NO_THROW(poseVertices(std::span<const PackedVertex>(), std::span<PackedVertex>(), RigidTransform{}));
}

TEST(PoseVertices, ReferenceKnownValue) {
  // 90° about z, scale 2, translate (1, 0, 0): (1, 0, 0) -> (1, 2, 0); normal x -> y.
  const RigidTransform t = checked({Quat(std::sqrt(0.5), 0, 0, std::sqrt(0.5)), Vec3(1, 0, 0), 2.0});
  const PosedVertex p = poseReference(t, {glm::vec4(1, 0, 0, 1), glm::vec4(1, 0, 0, 0)});
  EXPECT_NEAR(p.position.x, 1.0, 1e-15);
  EXPECT_NEAR(p.position.y, 2.0, 1e-15);
  EXPECT_NEAR(p.normal.y, 1.0, 1e-15);
}

}  // namespace vertex_transform_test
