#include "gpu/rotate_pass.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "gpu/embedded_shaders.hpp"
#include "gpu/vulkan_error.hpp"

namespace orbit::gpu {
namespace {

constexpr VkDeviceSize kVertexBytes = sizeof(math::PackedVertex);
// The fast kernel's view of its input: two texels (position, normal) per vertex, bits as stored.
constexpr VkFormat kInputTexelFormat = VK_FORMAT_R32G32B32A32_UINT;
constexpr std::uint64_t kTexelsPerVertex = kVertexBytes / (4 * sizeof(std::uint32_t));

void barrier(VkCommandBuffer cmd, VkPipelineStageFlags srcStage, VkAccessFlags srcAccess, VkPipelineStageFlags dstStage,
             VkAccessFlags dstAccess) {
  VkMemoryBarrier b{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 1, &b, 0, nullptr, 0, nullptr);
}

std::array<VkDescriptorType, 3> bindingsFor(RotateKernel kernel) {
  return {kernel == RotateKernel::Fast ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
          VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER};
}

RotateTuning tuningFor(RotateKernel kernel, RotateTuning requested) {
  return kernel == RotateKernel::Baseline ? RotateTuning{64, 1} : requested;
}

}  // namespace

RotatePass::RotatePass(const Context& context, RotateKernel kernel, RotateTuning tuning)
    : context_(&context),
      kernel_(kernel),
      tuning_(tuningFor(kernel, tuning)),
      layout_(context, bindingsFor(kernel), sizeof(Push)),
      descriptors_(context, layout_, 4),
      dummyObjects_(context, sizeof(GpuTransform), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Device) {
  const VkPhysicalDeviceLimits& limits = context.properties().limits;
  if (tuning_.localSize == 0 || tuning_.localSize > limits.maxComputeWorkGroupSize[0] ||
      tuning_.localSize > limits.maxComputeWorkGroupInvocations || tuning_.verticesPerInvocation == 0)
    throw GpuError("rotate pass: unsupported tuning (local size " + std::to_string(tuning_.localSize) + ")");
  std::uint64_t rangeLimit = limits.maxStorageBufferRange / kVertexBytes;  // vertices
  if (kernel_ == RotateKernel::Fast) {
    // Mandatory in Vulkan for this format; checked so that a driver without it fails clearly.
    VkFormatProperties format{};
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), kInputTexelFormat, &format);
    if (!(format.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT))
      throw GpuError("rotate pass: the device cannot read R32G32B32A32_UINT uniform texel buffers");
    rangeLimit = std::min<std::uint64_t>(rangeLimit, limits.maxTexelBufferElements / kTexelsPerVertex);
  }
  // Ranges start at multiples of 4096 vertices (128 KiB), which satisfies any
  // minStorageBufferOffsetAlignment and minTexelBufferOffsetAlignment a device may report. A
  // range stays below 2^27 vertices (maxStorageBufferRange is 32-bit), so texel indices fit the
  // shader's int.
  perRange_ = std::max<std::uint64_t>(4096, rangeLimit / 4096 * 4096);
  if (tuning_.rangeVertices != 0)
    perRange_ = std::min(perRange_, std::max<std::uint64_t>(4096, tuning_.rangeVertices / 4096 * 4096));
  maxGroups_ = limits.maxComputeWorkGroupCount[0];

  module_ =
      makeShaderModule(context, kernel_ == RotateKernel::Baseline ? shaders::rotateBaseline() : shaders::rotate());
  if (kernel_ == RotateKernel::Baseline)
    pipelines_[0][0] = makeComputePipeline(context, layout_, module_.get(), {});  // single, bounds-checked
}

VkPipeline RotatePass::pipeline(Form form, bool tail) {
  UniquePipeline& slot = pipelines_[form][tail ? 1 : 0];
  if (!slot) {  // made at first use: each costs a shader compile, and a renderer uses one form
    // constant_id 0..4: local size, vertices per invocation, BATCHED, BOUNDS_CHECK, INSTANCED.
    const std::array<std::uint32_t, 5> spec{tuning_.localSize, tail ? 1u : tuning_.verticesPerInvocation,
                                            form == kBatched, tail, form == kInstanced};
    slot = makeComputePipeline(*context_, layout_, module_.get(), spec);
  }
  return slot.get();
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
  push.single = toGpu(math::RigidTransform{});
  push.objectCount = objectCount;
  recordRanges(cmd, in, out, count, objects, true, push);
}

void RotatePass::recordRanges(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                              const Buffer& objects, bool batched, Push push) {
  if (in.size() < count * kVertexBytes || out.size() < count * kVertexBytes)
    throw GpuError("rotate pass: a buffer is smaller than " + std::to_string(count) + " vertices");
  if (count == 0) return;
  descriptors_.reset(static_cast<std::uint32_t>((count + perRange_ - 1) / perRange_));
  inputViews_.clear();  // the previous recording has finished executing (see record())

  // Writes by the host or by transfers (uploads) must be visible to the shader.
  barrier(cmd, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);

  const std::uint64_t vpi = tuning_.verticesPerInvocation, local = tuning_.localSize;
  for (std::uint64_t start = 0; start < count; start += perRange_) {
    const std::uint64_t n = std::min(perRange_, count - start);
    const std::array<VkDescriptorBufferInfo, 3> buffers{
        VkDescriptorBufferInfo{in.get(), start * kVertexBytes, n * kVertexBytes},
        VkDescriptorBufferInfo{out.get(), start * kVertexBytes, n * kVertexBytes},
        VkDescriptorBufferInfo{objects.get(), 0, VK_WHOLE_SIZE}};
    VkBufferView inputView = VK_NULL_HANDLE;
    if (kernel_ == RotateKernel::Fast) {
      inputViews_.push_back(
          makeBufferView(*context_, in.get(), kInputTexelFormat, buffers[0].offset, buffers[0].range));
      inputView = inputViews_.back().get();
    }
    const VkDescriptorSet set = descriptors_.allocate();
    for (std::uint32_t b = 0; b < buffers.size(); ++b)
      descriptors_.write(set, b, buffers[b], b == 0 ? inputView : VK_NULL_HANDLE);

    // Fast kernel: whole workgroups, then the remainder one vertex per invocation with a bounds
    // check. The baseline checks bounds itself and takes everything in the first piece.
    const std::uint64_t whole = kernel_ == RotateKernel::Fast ? n / (local * vpi) * (local * vpi) : n;
    const std::array<std::uint64_t, 2> pieces{whole, n - whole};
    for (int tail = 0; tail < 2; ++tail) {
      if (pieces[tail] == 0) continue;
      const VkPipeline pipeline = kernel_ == RotateKernel::Baseline
                                      ? pipelines_[0][0].get()
                                      : this->pipeline(batched ? kBatched : kSingle, tail);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline(), 0, 1, &set, 0, nullptr);
      dispatch(cmd, push, tail ? pieces[0] : 0, pieces[tail], tail == 1);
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

void RotatePass::dispatch(VkCommandBuffer cmd, Push& push, std::uint64_t first, std::uint64_t count, bool tail) {
  const std::uint64_t local = tuning_.localSize;
  const std::uint64_t perInvocation = tail ? 1 : tuning_.verticesPerInvocation;
  const std::uint64_t perDispatch = maxGroups_ * local * perInvocation;
  for (std::uint64_t done = 0; done < count; done += perDispatch) {
    const std::uint64_t m = std::min(perDispatch, count - done);
    push.first = static_cast<std::uint32_t>(first + done);
    push.count = static_cast<std::uint32_t>(m);
    vkCmdPushConstants(cmd, layout_.pipeline(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    const std::uint64_t invocations = (m + perInvocation - 1) / perInvocation;
    vkCmdDispatch(cmd, static_cast<std::uint32_t>((invocations + local - 1) / local), 1, 1);
  }
}

// Bound ranges start at a multiple of kAlignVertices vertices (2 KiB), whatever
// minStorageBufferOffsetAlignment and minTexelBufferOffsetAlignment a device reports; the
// push constants say where in the range the piece begins.
constexpr std::uint64_t kAlignVertices = 64;

std::vector<RotatePass::InstancePiece> RotatePass::instancePieces(std::span<const InstanceBlock> blocks) const {
  // A piece's input (one mesh, or a chunk of it) and its output (some instances) must each fit
  // one bound range after the alignment slack.
  const std::uint64_t room = perRange_ - kAlignVertices;
  std::vector<InstancePiece> pieces;
  for (const InstanceBlock& b : blocks) {
    if (b.vertexCount == 0 || b.instanceCount == 0) continue;
    if (b.vertexCount <= room) {  // whole instances, as many per piece as fit
      const std::uint64_t perPiece = room / b.vertexCount;
      for (std::uint64_t k = 0; k < b.instanceCount; k += perPiece) {
        const auto n = static_cast<std::uint32_t>(std::min<std::uint64_t>(perPiece, b.instanceCount - k));
        pieces.push_back({b.sourceFirst, b.vertexCount, b.posedFirst + k * b.vertexCount, b.vertexCount, n,
                          static_cast<std::uint32_t>(b.firstObject + k)});
      }
      continue;
    }
    for (std::uint32_t k = 0; k < b.instanceCount; ++k)  // a mesh larger than a range: chunks of it
      for (std::uint64_t c = 0; c < b.vertexCount; c += room)
        pieces.push_back({b.sourceFirst + c, std::min(room, b.vertexCount - c), b.posedFirst + k * b.vertexCount + c,
                          b.vertexCount, 1, b.firstObject + k});
  }
  return pieces;
}

void RotatePass::recordInstanced(VkCommandBuffer cmd, const Buffer& in, const Buffer& out,
                                 std::span<const InstanceBlock> blocks, std::span<const GpuTransform> transforms) {
  if (kernel_ == RotateKernel::Baseline) throw GpuError("the baseline rotate kernel has no instanced form");
  for (const InstanceBlock& b : blocks)
    if ((b.sourceFirst + b.vertexCount) * kVertexBytes > in.size() ||
        (b.posedFirst + std::uint64_t{b.instanceCount} * b.vertexCount) * kVertexBytes > out.size() ||
        std::uint64_t{b.firstObject} + b.instanceCount > transforms.size())
      throw GpuError("rotate pass: an instance block lies outside its buffers or transforms");
  const std::vector<InstancePiece> pieces = instancePieces(blocks);
  if (pieces.empty()) return;
  descriptors_.reset(static_cast<std::uint32_t>(pieces.size()));
  inputViews_.clear();  // the previous recording has finished executing (see record())
  barrier(cmd, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
          VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  for (const InstancePiece& piece : pieces) recordPiece(cmd, in, out, piece, transforms);
  barrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
          VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT |
              VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
          VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT |
              VK_ACCESS_SHADER_READ_BIT);
}

void RotatePass::recordPiece(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, const InstancePiece& piece,
                             std::span<const GpuTransform> transforms) {
  // Bound ranges: the input from its aligned start to the piece's end; the output likewise,
  // over all the piece's instances (the last instance's vertices end it).
  const std::uint64_t inStart = piece.sourceFirst / kAlignVertices * kAlignVertices;
  const std::uint64_t outStart = piece.posedFirst / kAlignVertices * kAlignVertices;
  const std::uint64_t outEnd = piece.posedFirst + (piece.instanceCount - 1) * piece.stride + piece.vertexCount;
  const std::array<VkDescriptorBufferInfo, 3> buffers{
      VkDescriptorBufferInfo{in.get(), inStart * kVertexBytes,
                             (piece.sourceFirst + piece.vertexCount - inStart) * kVertexBytes},
      VkDescriptorBufferInfo{out.get(), outStart * kVertexBytes, (outEnd - outStart) * kVertexBytes},
      VkDescriptorBufferInfo{dummyObjects_.get(), 0, VK_WHOLE_SIZE}};
  inputViews_.push_back(makeBufferView(*context_, in.get(), kInputTexelFormat, buffers[0].offset, buffers[0].range));
  const VkDescriptorSet set = descriptors_.allocate();
  for (std::uint32_t b = 0; b < buffers.size(); ++b)
    descriptors_.write(set, b, buffers[b], b == 0 ? inputViews_.back().get() : VK_NULL_HANDLE);

  Push push{};
  push.objectCount = 1;
  push.inFirst = static_cast<std::uint32_t>(piece.sourceFirst - inStart);
  // Whole workgroups of each object's vertices, then the rest one vertex per invocation with a
  // bounds check: all objects' first parts, then all their rests, so that each pipeline is bound
  // once per piece.
  const std::uint64_t local = tuning_.localSize, vpi = tuning_.verticesPerInvocation;
  const std::uint64_t whole = piece.vertexCount / (local * vpi) * (local * vpi);
  const std::array<std::uint64_t, 2> parts{whole, piece.vertexCount - whole};
  for (int tail = 0; tail < 2; ++tail) {
    if (parts[tail] == 0) continue;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline(kInstanced, tail == 1));
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_.pipeline(), 0, 1, &set, 0, nullptr);
    for (std::uint32_t k = 0; k < piece.instanceCount; ++k) {
      push.single = transforms[piece.firstObject + k];
      push.outFirst = static_cast<std::uint32_t>(piece.posedFirst - outStart + k * piece.stride);
      dispatch(cmd, push, tail ? whole : 0, parts[tail], tail == 1);
    }
  }
}

}  // namespace orbit::gpu
