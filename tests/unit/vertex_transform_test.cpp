// The CPU side of vertex posing: the float path against the double reference, thread counts,
// the ULP measure itself, and refusal of bad transforms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "base/error.hpp"
#include <glm/gtc/matrix_inverse.hpp>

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

TEST(AffineTransform, NormalsGoByTheInverseTransposeAndRigidOnesKeepTheirRotation) {
  // N = cbrt|det A| · (A^-1)^T, written with GLM's inverseTranspose here; the posed normal is
  // perpendicular to every posed tangent, whatever the shear or mirror.
  std::mt19937 rng(8);
  std::normal_distribution<double> g;
  for (int k = 0; k < 20; ++k) {
    Mat4 m(1.0);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] = g(rng) + (c == r ? (k % 2 ? -2.0 : 2.0) : 0.0);
    m[3] = Vec4(g(rng), g(rng), g(rng), 1.0);
    const AffineTransform a = affine(m);
    const Mat3 linear(m);
    const Mat3 expected = glm::inverseTranspose(linear) * std::cbrt(std::abs(glm::determinant(linear)));
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT(glm::length(a.normal[c] - expected[c]), 1e-12 * glm::length(expected[c])) << k;
      EXPECT_EQ(a.linear[c], linear[c]);
    }
    EXPECT_EQ(a.translation, Vec3(m[3]));
    EXPECT_EQ(mirrors(a), glm::determinant(linear) < 0.0);
    const Vec3 n(0.3, -0.5, 0.8), tangent = glm::cross(n, Vec3(1, 0, 0));
    EXPECT_LT(std::abs(glm::dot(a.normal * n, a.linear * tangent)), 1e-12 * glm::length(a.linear * tangent)) << k;
    // compose(a, b) is the matrix product, its normals the product of the normal matrices.
    const AffineTransform b = affine(RigidTransform{Quat(0.5, 0.5, -0.5, 0.5), Vec3(1, 2, 3), 3.0});
    const AffineTransform ab = compose(a, b);
    const Vec3 p(0.7, -1.1, 0.4);
    EXPECT_LT(glm::length(ab.linear * p + ab.translation - Vec3(m * Vec4(b.linear * p + b.translation, 1.0))), 1e-12);
    EXPECT_LT(glm::length(ab.normal * n - a.normal * (b.normal * n)), 1e-12);
  }
  // A rigid transform's rows are the ones posingRows(RigidTransform) always gave: N = R exactly.
  const RigidTransform r{Quat(0.8, 0.2, -0.4, 0.4), Vec3(1, 2, 3), 1.5};
  const AffineTransform ar = affine(r);
  const Mat3 rotation = glm::mat3_cast(glm::normalize(r.rotation));
  for (int c = 0; c < 3; ++c) EXPECT_LT(glm::length(ar.normal[c] - rotation[c]), 1e-15);
  EXPECT_LT(glm::length(affine(Mat4(ar.linear)).normal[0] - rotation[0]), 1e-14);  // the cofactor route agrees
  // A node scaled to nothing still has a usable normal matrix; a matrix that is not affine or
  // not finite is refused.
  Mat4 flat(1.0);
  flat[2][2] = 0.0;
  const AffineTransform f = affine(flat);
  EXPECT_TRUE(std::isfinite(f.normal[2][2]));
  EXPECT_GT(glm::length(f.normal[2]), 0.0);
  Mat4 projective(1.0);
  projective[0][3] = 0.5;
  EXPECT_THROW(affine(projective), orbit::InputError);
  Mat4 infinite(1.0);
  infinite[1][1] = INFINITY;
  EXPECT_THROW(affine(infinite), orbit::InputError);
  Mat4 huge(1.0);
  huge[0][0] = 1e300;
  EXPECT_THROW(posingRows(affine(huge)), orbit::InputError);  // no float holds it
}

}  // namespace vertex_transform_test
