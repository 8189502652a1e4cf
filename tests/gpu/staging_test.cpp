// The discrete-GPU memory path on lavapipe: device buffers the host cannot map, filled and
// read back through staging buffers and transfers, under the validation layer.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/rotate_pass.hpp"
#include "math/vertex_transform.hpp"

namespace staging_test {

using namespace orbit;

TEST(Staging, UploadRotateDownloadWithoutMapping) {
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = true;
  options.forceStaging = true;
  const gpu::Context context(options);

  std::vector<math::PackedVertex> in(10007);
  for (std::size_t i = 0; i < in.size(); ++i) {
    const float f = static_cast<float>(i);
    in[i].position = glm::vec4(f, -0.5f * f, 0.25f, 1.0f);
    in[i].normal = glm::vec4(0.0f, 1.0f, 0.0f, 0.0f);
  }
  const VkDeviceSize bytes = in.size() * sizeof(math::PackedVertex);
  gpu::Buffer src(context, bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  gpu::Buffer dst(context, bytes, gpu::kVertexStreamUsage, gpu::MemoryUse::Device);
  ASSERT_EQ(src.mapped(), nullptr);  // really the staging path
  ASSERT_EQ(dst.mapped(), nullptr);
  gpu::upload(context, src, in.data(), bytes);

  const math::RigidTransform t = math::checked({math::Quat(0.5, 0.5, 0.5, 0.5), math::Vec3(1, 2, 3), 2.0});
  gpu::RotatePass pass(context);
  gpu::CommandRunner(context).run([&](VkCommandBuffer cmd) { pass.record(cmd, src, dst, in.size(), t); });
  std::vector<math::PackedVertex> out(in.size());
  gpu::download(context, dst, out.data(), bytes);

  math::PoseError worst;
  for (std::size_t i = 0; i < in.size(); ++i) worst.merge(math::poseError(t, in[i], out[i]));
  EXPECT_LE(worst.worst(), 4.0);
  // The input came back unchanged through a second download too.
  std::vector<math::PackedVertex> back(in.size());
  gpu::download(context, src, back.data(), bytes);
  EXPECT_EQ(std::memcmp(back.data(), in.data(), bytes), 0);
  EXPECT_EQ(context.instance().validationMessages(), 0u);
}

}  // namespace staging_test
