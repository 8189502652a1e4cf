// The compute rotation against the double-precision CPU reference: every vertex count the
// issue names, awkward quaternions, both kernels, the batched form, and refusal of bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "base/error.hpp"
#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/rotate_pass.hpp"
#include "gpu_fixture.hpp"
#include "math/quaternion.hpp"
#include "math/vertex_transform.hpp"

namespace rotate_test {

using namespace orbit;
using math::PackedVertex;
using math::Quat;
using math::RigidTransform;
using math::Vec3;

std::vector<PackedVertex> randomVertices(std::size_t n, unsigned seed, std::uint32_t objects = 0) {
  std::mt19937_64 rng(seed);
  // Uniform floats from the top 24 bits of each draw (libstdc++'s uniform_real_distribution
  // computes a long double logarithm per number, a tenth of this file's time for 5M vertices).
  // Every draw is a statement of its own: the order in which a call's arguments are evaluated
  // is unspecified, and gcc and clang would otherwise test different vertices.
  const auto uniform = [&rng](float lo, float hi) { return lo + (hi - lo) * float(rng() >> 40) * 0x1p-24f; };
  const auto u = [&uniform] { return uniform(-1.0f, 1.0f); };
  std::vector<PackedVertex> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float s = std::pow(10.0f, uniform(-3.0f, 3.0f));  // magnitudes from 1e-3 to 1e3
    const float nx = u(), ny = u(), nz = u();
    glm::vec4 nrm(nx, ny, nz, 0.0f);
    const float len = std::sqrt(nrm.x * nrm.x + nrm.y * nrm.y + nrm.z * nrm.z);
    nrm = len > 1e-3f ? nrm / len : glm::vec4(0, 0, 1, 0);
    const float w = objects ? math::objectIndexBits(static_cast<std::uint32_t>(rng() % objects)) : 1.0f;
    const float px = u(), py = u(), pz = u();
    v[i] = {glm::vec4(s * px, s * py, s * pz, w), nrm};
  }
  return v;
}

/// The transforms the issue asks for: identity, half turns, tiny angles, non-unit and random.
std::vector<RigidTransform> awkwardTransforms() {
  std::vector<RigidTransform> t;
  t.push_back({Quat(1, 0, 0, 0), Vec3(0), 1.0});
  t.push_back({Quat(0, 0, 1, 0), Vec3(0), 1.0});                 // 180° about y
  t.push_back({Quat(0, 0.6, 0, -0.8), Vec3(1, 2, 3), 2.0});      // 180° about an oblique axis
  t.push_back({Quat(1, 1e-7, 0, 0), Vec3(0), 1.0});              // 2e-7 rad
  t.push_back({Quat(1, 3e-9, -2e-9, 1e-9), Vec3(0), 0.5});       // a few nanoradians
  t.push_back({Quat(3, -4, 12, 0.5), Vec3(-5, 0.25, 40), 1.0});  // not normalized (|q| = 13.4)
  t.push_back({Quat(-0.01, 0.002, 0.3, -0.2), Vec3(100, -100, 7), 3.5});
  std::mt19937_64 rng(99);
  std::normal_distribution<double> g;
  for (int i = 0; i < 5; ++i)
    t.push_back({Quat(g(rng), g(rng), g(rng), g(rng)), Vec3(g(rng), g(rng), g(rng)) * 10.0, std::exp(g(rng))});
  return t;
}

/// Largest error of `out` against the double reference; in.position.w names the object when
/// batched.
math::PoseError compare(const std::vector<PackedVertex>& in, const std::vector<PackedVertex>& out,
                        const std::vector<RigidTransform>& transforms, bool batched) {
  std::vector<RigidTransform> checkedTransforms;
  for (const RigidTransform& t : transforms) checkedTransforms.push_back(math::checked(t));
  math::PoseError worst;
  for (std::size_t i = 0; i < in.size(); ++i) {
    std::uint32_t object = 0;
    if (batched) std::memcpy(&object, &in[i].position.w, sizeof object);
    worst.merge(math::poseError(checkedTransforms.at(object), in[i], out[i]));
  }
  return worst;
}

class Rotate : public orbit::testing::GpuTest {
 protected:
  /// `in` uploaded once, with an output buffer, for running several passes and transforms over
  /// the same vertices (each new buffer of millions of vertices costs its pages' first touch).
  class Rig {
   public:
    Rig(const gpu::Context& context, const std::vector<PackedVertex>& in)
        : context_(context),
          count_(in.size()),
          bytes_(in.size() * sizeof(PackedVertex)),
          src_(context, bytes_, gpu::kVertexStreamUsage, gpu::MemoryUse::Device),
          dst_(context, bytes_, gpu::kVertexStreamUsage, gpu::MemoryUse::Device),
          out_(in.size()) {
      gpu::upload(context_, src_, in.data(), bytes_);
    }
    const std::vector<PackedVertex>& run(gpu::RotatePass& pass, const RigidTransform& t) {
      gpu::CommandRunner(context_).run([&](VkCommandBuffer cmd) { pass.record(cmd, src_, dst_, count_, t); });
      gpu::download(context_, dst_, out_.data(), bytes_);
      return out_;
    }

   private:
    const gpu::Context& context_;
    std::uint64_t count_;
    VkDeviceSize bytes_;
    gpu::Buffer src_, dst_;
    std::vector<PackedVertex> out_;
  };

  /// Runs the pass over `in` and returns the output.
  std::vector<PackedVertex> run(gpu::RotatePass& pass, const std::vector<PackedVertex>& in, const RigidTransform& t) {
    const VkDeviceSize bytes = in.size() * sizeof(PackedVertex);
    gpu::Buffer src(context(), bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
    gpu::Buffer dst(context(), bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
    gpu::upload(context(), src, in.data(), bytes);
    gpu::CommandRunner(context()).run([&](VkCommandBuffer cmd) { pass.record(cmd, src, dst, in.size(), t); });
    std::vector<PackedVertex> out(in.size());
    gpu::download(context(), dst, out.data(), bytes);
    return out;
  }
};

TEST_F(Rotate, MatchesTheDoublePrecisionReferenceAtEveryVertexCount) {
  gpu::RotatePass fast(context());
  gpu::RotatePass baseline(context(), gpu::RotateKernel::Baseline);
  const std::uint64_t beyondOneRange = fast.verticesPerRange() + 77;
  math::PoseError worst;
  const std::uint64_t counts[] = {0, 1, 2, 3, 5, 63, 64, 65, 1000003, beyondOneRange};
  for (std::uint64_t count : counts) {
    const auto in = randomVertices(count, static_cast<unsigned>(count));
    Rig rig(context(), in);
    const auto transforms = awkwardTransforms();
    // Large counts: a few transforms suffice; small ones see them all.
    const std::size_t used = count > 100000 ? 2 : transforms.size();
    for (std::size_t k = 0; k < used; ++k) {
      for (gpu::RotatePass* pass : {&fast, &baseline}) {
        const auto& out = rig.run(*pass, transforms[k]);
        const math::PoseError e = compare(in, out, {transforms[k]}, false);
        ASSERT_LE(e.positionUlps, 4.0) << "count " << count << " transform " << k;
        ASSERT_LE(e.normalUlps, 4.0) << "count " << count << " transform " << k;
        ASSERT_LE(e.normalLengthUlps, 4.0) << "count " << count << " transform " << k;
        worst.merge(e);
      }
    }
  }
  std::printf("largest GPU error: positions %.2f ULPs, normals %.2f ULPs, normal length %.2f ULPs\n",
              worst.positionUlps, worst.normalUlps, worst.normalLengthUlps);
}

TEST_F(Rotate, CountsBeyondOneDispatchAreSplit) {
  // One vertex per invocation and 16 per workgroup: maxComputeWorkGroupCount[0] x 16 vertices
  // per dispatch, so this count takes more than one.
  gpu::RotatePass pass(context(), gpu::RotateKernel::Fast, {16, 1});
  const std::uint64_t perDispatch = std::uint64_t{context().properties().limits.maxComputeWorkGroupCount[0]} * 16;
  const auto in = randomVertices(perDispatch + 1234, 5);
  const RigidTransform t{Quat(0.9, 0.1, -0.3, 0.2), Vec3(1, -2, 3), 1.5};
  const math::PoseError e = compare(in, run(pass, in, t), {t}, false);
  EXPECT_LE(e.positionUlps, 4.0);
  EXPECT_LE(e.normalUlps, 4.0);
}

TEST_F(Rotate, BatchedFormEqualsThePerObjectForm) {
  gpu::RotatePass pass(context());
  const auto transforms = awkwardTransforms();
  const auto objects = static_cast<std::uint32_t>(transforms.size());
  const auto in = randomVertices(100003, 7, objects);

  std::vector<gpu::GpuTransform> gpuTransforms;
  for (const RigidTransform& t : transforms) gpuTransforms.push_back(gpu::toGpu(t));
  gpu::Buffer objectBuffer(context(), gpuTransforms.size() * sizeof(gpu::GpuTransform),
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                           gpu::MemoryUse::Device);
  gpu::upload(context(), objectBuffer, gpuTransforms.data(), objectBuffer.size());
  const VkDeviceSize bytes = in.size() * sizeof(PackedVertex);
  gpu::Buffer src(context(), bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::Buffer dst(context(), bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::upload(context(), src, in.data(), bytes);
  gpu::CommandRunner(context()).run(
      [&](VkCommandBuffer cmd) { pass.recordBatched(cmd, src, dst, in.size(), objectBuffer, objects); });
  std::vector<PackedVertex> batched(in.size());
  gpu::download(context(), dst, batched.data(), bytes);

  const math::PoseError e = compare(in, batched, transforms, true);
  EXPECT_LE(e.positionUlps, 4.0);
  EXPECT_LE(e.normalUlps, 4.0);
  // Each object's vertices equal, bit for bit, the single-transform form of the same shader.
  for (std::uint32_t k = 0; k < objects; ++k) {
    const auto single = run(pass, in, transforms[k]);
    for (std::size_t i = 0; i < in.size(); ++i) {
      std::uint32_t object = 0;
      std::memcpy(&object, &in[i].position.w, sizeof object);
      if (object != k) continue;
      ASSERT_EQ(std::memcmp(&single[i], &batched[i], sizeof(PackedVertex)), 0) << "vertex " << i << " object " << k;
    }
  }
}

TEST_F(Rotate, InstancedFormPosesEachMeshOnceStoredForEveryObject) {
  // Meshes stored once at offsets that are no multiple of the binding alignment, posed for
  // several objects each (rotate_pass.hpp): every output vertex within 4 ULPs of the double
  // reference and bit for bit the single-transform form of the same shader; vertices outside
  // the blocks untouched. A 4096-vertex bound range makes the 1000-vertex mesh share ranges
  // four instances at a time and the 10,000-vertex mesh go in chunks.
  const auto transforms = awkwardTransforms();
  struct Mesh {
    std::uint64_t first, count;
    std::vector<std::uint32_t> objects;
  };
  const std::vector<Mesh> meshes = {
      {0, 1000, {0, 1, 2, 3, 4, 5, 6}}, {1003, 10000, {7, 8}}, {11010, 3, {9}}, {11013, 517, {10, 11}}};
  const auto source = randomVertices(11530, 11);
  std::vector<gpu::InstanceBlock> blocks;
  std::vector<gpu::GpuTransform> rows;
  std::uint64_t posed = 5;  // a gap before the first block, and one after each
  for (const Mesh& m : meshes) {
    blocks.push_back({m.first, m.count, posed, static_cast<std::uint32_t>(m.objects.size()),
                      static_cast<std::uint32_t>(rows.size())});
    for (const std::uint32_t o : m.objects) rows.push_back(gpu::toGpu(transforms.at(o)));
    posed += m.count * m.objects.size() + 3;
  }
  gpu::Buffer src(context(), source.size() * sizeof(PackedVertex), gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::upload(context(), src, source.data(), src.size());
  const std::vector<PackedVertex> sentinel(posed, PackedVertex{glm::vec4(7.0f), glm::vec4(-7.0f)});
  gpu::Buffer dst(context(), posed * sizeof(PackedVertex), gpu::kVertexStreamUsage, gpu::MemoryUse::Device);

  for (const std::uint64_t range : {std::uint64_t{0}, std::uint64_t{4096}}) {
    SCOPED_TRACE("range " + std::to_string(range));
    gpu::RotatePass pass(context(), gpu::RotateKernel::Fast, {512, 2, range});
    gpu::upload(context(), dst, sentinel.data(), dst.size());
    gpu::CommandRunner(context()).run([&](VkCommandBuffer cmd) { pass.recordInstanced(cmd, src, dst, blocks, rows); });
    std::vector<PackedVertex> out(posed);
    gpu::download(context(), dst, out.data(), dst.size());

    std::vector<bool> written(posed, false);
    for (std::size_t b = 0; b < meshes.size(); ++b) {
      const std::vector<PackedVertex> mesh(source.begin() + meshes[b].first,
                                           source.begin() + meshes[b].first + meshes[b].count);
      for (std::size_t k = 0; k < meshes[b].objects.size(); ++k) {
        const RigidTransform& t = transforms.at(meshes[b].objects[k]);
        const std::size_t at = blocks[b].posedFirst + k * meshes[b].count;
        const std::vector<PackedVertex> mine(out.begin() + at, out.begin() + at + meshes[b].count);
        const math::PoseError e = compare(mesh, mine, {t}, false);
        EXPECT_LE(e.positionUlps, 4.0) << "mesh " << b << " instance " << k;
        EXPECT_LE(e.normalUlps, 4.0) << "mesh " << b << " instance " << k;
        const std::vector<PackedVertex> single = run(pass, mesh, t);
        ASSERT_EQ(std::memcmp(single.data(), mine.data(), mine.size() * sizeof(PackedVertex)), 0)
            << "mesh " << b << " instance " << k << " differs from the single-transform form";
        std::fill(written.begin() + at, written.begin() + at + meshes[b].count, true);
      }
    }
    for (std::size_t i = 0; i < posed; ++i)
      if (!written[i]) {
        ASSERT_EQ(std::memcmp(&out[i], &sentinel[i], sizeof(PackedVertex)), 0) << "vertex " << i << " overwritten";
      }
  }
}

TEST_F(Rotate, AffineTransformsOfGltfNodesArePosedAsTheDoubleReference) {
  // A glTF node's world matrix composed with its mesh entry's placement (math::compose): non-
  // uniform scale, shear, a mirror, a zero scale, a large translation. The instanced form poses
  // with it, and so does the CPU's float path; both within 4 float ULPs of the double reference
  // A p + t and N n (N the scaled cofactor matrix), ULPs of the largest magnitude the arithmetic
  // meets (|A|·|p| summed by rows, |t|, the result).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  std::vector<math::AffineTransform> transforms;
  const auto matrix = [&](double sx, double sy, double sz) {
    math::Mat4 m(1.0);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] = 0.3 * g(rng);
    m[0][0] += sx, m[1][1] += sy, m[2][2] += sz;
    m[3] = math::Vec4(10 * g(rng), 10 * g(rng), 10 * g(rng), 1.0);
    return m;
  };
  const math::AffineTransform entry = math::affine(RigidTransform{Quat(0.8, 0.2, -0.4, 0.4), Vec3(1, 2, 3), 1.5});
  transforms.push_back(math::compose(entry, math::affine(matrix(2.0, 0.5, 3.0))));    // non-uniform, sheared
  transforms.push_back(math::compose(entry, math::affine(matrix(-1.0, 1.0, 1.0))));   // a mirror
  transforms.push_back(math::affine(math::Mat4(glm::dmat3(0.0))));                     // scaled to nothing
  transforms.push_back(math::compose(math::affine(RigidTransform{Quat(1, 0, 0, 0), Vec3(5e3, -2e3, 1e3), 1.0}),
                                     math::affine(matrix(0.01, 100.0, 1.0))));
  EXPECT_TRUE(math::mirrors(transforms[1]));
  EXPECT_FALSE(math::mirrors(transforms[0]));
  const auto source = randomVertices(5000, 21);
  std::vector<gpu::InstanceBlock> blocks{{0, source.size(), 0, static_cast<std::uint32_t>(transforms.size()), 0}};
  std::vector<gpu::GpuTransform> rows;
  for (const math::AffineTransform& t : transforms) rows.push_back(gpu::toGpu(t));
  gpu::Buffer src(context(), source.size() * sizeof(PackedVertex), gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::upload(context(), src, source.data(), src.size());
  const std::size_t posed = source.size() * transforms.size();
  gpu::Buffer dst(context(), posed * sizeof(PackedVertex), gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::RotatePass pass(context());
  gpu::CommandRunner(context()).run([&](VkCommandBuffer cmd) { pass.recordInstanced(cmd, src, dst, blocks, rows); });
  std::vector<PackedVertex> gpuOut(posed);
  gpu::download(context(), dst, gpuOut.data(), dst.size());

  const auto ulps = [](const math::AffineTransform& t, const PackedVertex& in, const PackedVertex& out) {
    const math::PosedVertex ref = math::poseReference(t, in);
    const Vec3 p(in.position), n(in.normal);
    double pm = std::max(glm::length(t.translation), glm::length(ref.position)), nm = glm::length(ref.normal);
    for (int r = 0; r < 3; ++r) {
      double rowP = 0, rowN = 0;
      for (int c = 0; c < 3; ++c) rowP += std::abs(t.linear[c][r] * p[c]), rowN += std::abs(t.normal[c][r] * n[c]);
      pm = std::max(pm, rowP);
      nm = std::max(nm, rowN);
    }
    double e = 0;
    for (int k = 0; k < 3; ++k) {
      e = std::max(e, std::abs(out.position[k] - ref.position[k]) / math::floatUlp(pm));
      e = std::max(e, std::abs(out.normal[k] - ref.normal[k]) / math::floatUlp(std::max(nm, 1e-30)));
    }
    return out.position.w == 1.0f && out.normal.w == 0.0f ? e : INFINITY;
  };
  for (std::size_t k = 0; k < transforms.size(); ++k) {
    std::vector<PackedVertex> cpuOut(source.size());
    math::poseVertices(source, cpuOut, transforms[k], 1);
    double worstGpu = 0, worstCpu = 0;
    for (std::size_t i = 0; i < source.size(); ++i) {
      worstGpu = std::max(worstGpu, ulps(transforms[k], source[i], gpuOut[k * source.size() + i]));
      worstCpu = std::max(worstCpu, ulps(transforms[k], source[i], cpuOut[i]));
    }
    EXPECT_LE(worstGpu, 4.0) << "transform " << k;
    EXPECT_LE(worstCpu, 4.0) << "transform " << k;
  }
}

TEST_F(Rotate, RefusesBadQuaternionsBeforeTheGpu) {
  gpu::RotatePass pass(context());
  gpu::Buffer buf(context(), 64 * sizeof(PackedVertex), gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  for (const Quat& bad : {Quat(0, 0, 0, 0), Quat(NAN, 0, 0, 1), Quat(1, INFINITY, 0, 0)}) {
    EXPECT_THROW(gpu::toGpu({bad, Vec3(0), 1.0}), InputError);
    bool recorded = false;
    EXPECT_THROW(gpu::CommandRunner(context()).run([&](VkCommandBuffer cmd) {
      pass.record(cmd, buf, buf, 64, {bad, Vec3(0), 1.0});
      recorded = true;
    }),
                 InputError);
    EXPECT_FALSE(recorded);
  }
  EXPECT_THROW(gpu::toGpu({Quat(1, 0, 0, 0), Vec3(0), 0.0}), InputError);
  EXPECT_THROW(gpu::toGpu({Quat(1, 0, 0, 0), Vec3(NAN, 0, 0), 1.0}), InputError);
}

}  // namespace rotate_test
