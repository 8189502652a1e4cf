#include "gpu/rotate_pass.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "gpu/embedded_shaders.hpp"
#include "gpu/vulkan_error.hpp"
#include "math/matrix.hpp"

namespace orbit::gpu {
namespace {

constexpr VkDeviceSize kVertexBytes = sizeof(math::PackedVertex);

void barrier(VkCommandBuffer cmd, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess,
             VkPipelineStageFlags dstStage, VkAccessFlags dstAccess) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 1, &b, 0, nullptr, 0, nullptr);
}

}  // namespace

GpuTransform toGpu(const math::RigidTransform& transform) {
  const math::RigidTransform t = math::checked(transform);
  const math::Mat3 r = math::toMat3(t.rotation);
  GpuTransform g{};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      g.position[row][col] = static_cast<float>(t.scale * math::at(r, row, col));
      g.normal[row][col] = static_cast<float>(math::at(r, row, col));
    }
    g.position[row][3] = static_cast<float>(t.translation[row]);
    g.normal[row][3] = 0.0f;
  }
  return g;
}

RotatePass::RotatePass(const Context& context, RotateKernel kernel, RotateTuning tuning)
    : context_(&context),
      kernel_(kernel),
      tuning_(kernel == RotateKernel::Baseline ? RotateTuning{64, 1} : tuning),
      dummyObjects_(context, sizeof(GpuTransform), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Device) {
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  if (tuning_.localSize == 0 || tuning_.localSize > limits.maxComputeWorkGroupSize[0] ||
      tuning_.localSize > limits.maxComputeWorkGroupInvocations || tuning_.verticesPerInvocation == 0)
    throw GpuError("rotate pass: unsupported tuning (local size " + std::to_string(tuning_.localSize) + ")");
  // Ranges start at multiples of 4096 vertices (128 KiB), which satisfies any
  // minStorageBufferOffsetAlignment a device may report.
  perRange_ = std::max<std::uint64_t>(4096, (limits.maxStorageBufferRange / kVertexBytes) / 4096 * 4096);
  maxGroups_ = limits.maxComputeWorkGroupCount[0];

  for (int batched = 0; batched < 2; ++batched) {
    for (int tail = 0; tail < 2; ++tail) {
      if (kernel_ == RotateKernel::Baseline && (batched || tail)) continue;  // single, bounds-checked
      const std::array<std::uint32_t, 3> spec{tuning_.localSize, tail ? 1u : tuning_.verticesPerInvocation,
                                              static_cast<std::uint32_t>(batched)};
      ComputePipelineDesc desc;
      desc.spirv = kernel_ == RotateKernel::Baseline ? shaders::rotateBaseline() : shaders::rotate();
      desc.storageBuffers = 3;
      desc.pushConstantBytes = sizeof(Push);
      if (kernel_ == RotateKernel::Fast) desc.specialization = spec;
      pipelines_[batched][tail] = std::make_unique<ComputePipeline>(context, desc);
    }
  }
  descriptors_ = std::make_unique<StorageDescriptorPool>(context, 4, 3);
}

void RotatePass::record(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                        const math::RigidTransform& transform) {
  Push push{};
  push.single = toGpu(transform);
  push.objectCount = 1;
  recordRanges(cmd, in, out, count, dummyObjects_, false, push);
}

void RotatePass::recordBatched(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                               const Buffer& objects, std::uint32_t objectCount) {
  if (kernel_ == RotateKernel::Baseline) throw GpuError("the baseline rotate kernel has no batched form");
  if (objectCount == 0 || objects.size() < objectCount * sizeof(GpuTransform))
    throw GpuError("rotate pass: the objects buffer is smaller than its object count");
  Push push{};
  push.single = toGpu({});
  push.objectCount = objectCount;
  recordRanges(cmd, in, out, count, objects, true, push);
}

void RotatePass::recordRanges(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                              const Buffer& objects, bool batched, Push push) {
  if (in.size() < count * kVertexBytes || out.size() < count * kVertexBytes)
    throw GpuError("rotate pass: a buffer is smaller than " + std::to_string(count) + " vertices");
  if (count == 0) return;
  const std::uint64_t ranges = (count + perRange_ - 1) / perRange_;
  if (ranges > descriptors_->capacity()) {
    descriptors_ = std::make_unique<StorageDescriptorPool>(*context_, static_cast<std::uint32_t>(ranges), 3);
  } else {
    descriptors_->reset();
  }

  // Writes by the host or by transfers (uploads) must be visible to the shader.
  barrier(cmd, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);

  const std::uint64_t vpi = tuning_.verticesPerInvocation, local = tuning_.localSize;
  for (std::uint64_t start = 0; start < count; start += perRange_) {
    const std::uint64_t n = std::min(perRange_, count - start);
    const std::array<VkDescriptorBufferInfo, 3> infos{
        VkDescriptorBufferInfo{in.get(), start * kVertexBytes, n * kVertexBytes},
        VkDescriptorBufferInfo{out.get(), start * kVertexBytes, n * kVertexBytes},
        VkDescriptorBufferInfo{objects.get(), 0, VK_WHOLE_SIZE}};
    const VkDescriptorSet set = descriptors_->allocate(pipelines_[batched][0]->setLayout(), infos);

    // The whole invocations, then (fast kernel) the remainder one vertex per invocation.
    const std::uint64_t whole = kernel_ == RotateKernel::Fast ? n / vpi * vpi : n;
    const std::array<std::uint64_t, 2> pieces{whole, n - whole};
    std::uint64_t first = 0;
    for (int tail = 0; tail < 2; ++tail) {
      if (pieces[tail] == 0) continue;
      const ComputePipeline& pipeline = *pipelines_[batched][tail];
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set, 0, nullptr);
      const std::uint64_t perInvocation = tail ? 1 : vpi;
      const std::uint64_t perDispatch = maxGroups_ * local * perInvocation;
      for (std::uint64_t done = 0; done < pieces[tail]; done += perDispatch) {
        const std::uint64_t m = std::min(perDispatch, pieces[tail] - done);
        push.first = static_cast<std::uint32_t>(first + done);
        push.count = static_cast<std::uint32_t>(m);
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        const std::uint64_t invocations = (m + perInvocation - 1) / perInvocation;
        vkCmdDispatch(cmd, static_cast<std::uint32_t>((invocations + local - 1) / local), 1, 1);
      }
      first += pieces[tail];
    }
  }

  // The posed vertices feed the raster pass as vertex input, and transfers, the host and later
  // compute passes read them.
  barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
          VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT |
              VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT |
              VK_ACCESS_SHADER_READ_BIT);
}

}  // namespace orbit::gpu
