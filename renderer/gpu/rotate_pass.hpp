#pragma once
// The compute rotation (shaders/rotate.comp): poses `count` vertices of an input buffer into
// an output buffer, p' = s R p + t, n' = R n, with one transform, or batched with a transform
// per object (position.w of each input vertex holds its object index as uint bits). Any count
// works: 0, counts that are no multiple of the workgroup, counts past the dispatch limit
// (several dispatches) and buffers past maxStorageBufferRange (split into bound ranges).
// The output buffer can be bound directly as a vertex buffer: create it with outputUsage()
// and the barrier recorded after the dispatch makes it readable as vertex input, by transfers,
// by the host and by later compute work.

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

/// A transform as the shaders read it (std430): the rows of [sR | t] for positions, then of
/// [R | 0] for normals, R the matrix of the unit quaternion. Computed in double and rounded to
/// float once, which keeps the GPU within 2 float ULPs of the double reference (the quaternion
/// formula evaluated in float reaches 5.4; see shaders/rotate_common.glsl). Built only by
/// toGpu(), which checks and normalizes.
struct GpuTransform {
  float position[3][4];
  float normal[3][4];
};
static_assert(sizeof(GpuTransform) == 96);

/// Throws InputError for a zero, NaN or infinite quaternion (and bad translation or scale)
/// before anything reaches the GPU.
GpuTransform toGpu(const math::RigidTransform& t);

enum class RotateKernel {
  Fast,      ///< several vertices per invocation, no per-vertex bounds check
  Baseline,  ///< the straightforward shader: one vertex per invocation, local_size_x = 64
};

/// Usage flags for buffers the pass reads and writes.
constexpr VkBufferUsageFlags kVertexStreamUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
                                                  VK_BUFFER_USAGE_TRANSFER_SRC_BIT |
                                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT;

struct RotateTuning {
  std::uint32_t localSize = 64;
  std::uint32_t verticesPerInvocation = 4;
};

class RotatePass {
 public:
  explicit RotatePass(const Context& context, RotateKernel kernel = RotateKernel::Fast,
                      RotateTuning tuning = {});

  /// Records the single-transform form. `in` and `out` hold at least count PackedVertex.
  /// The previous recording of this pass must have finished executing (descriptor sets are
  /// reused).
  void record(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
              const math::RigidTransform& transform);

  /// Records the batched form; `objects` holds objectCount GpuTransform (objectCount >= 1).
  void recordBatched(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                     const Buffer& objects, std::uint32_t objectCount);

  /// Vertices bound per descriptor range (maxStorageBufferRange / 32, rounded down).
  std::uint64_t verticesPerRange() const { return perRange_; }

 private:
  struct Push {
    GpuTransform single;
    std::uint32_t first, count, objectCount, pad;
  };
  void recordRanges(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                    const Buffer& objects, bool batched, Push push);

  const Context* context_;
  RotateKernel kernel_;
  RotateTuning tuning_;
  std::uint64_t perRange_;
  std::uint64_t maxGroups_;
  // Pipelines: [batched][tail]; the tail pipelines handle count % verticesPerInvocation.
  std::unique_ptr<ComputePipeline> pipelines_[2][2];
  std::unique_ptr<StorageDescriptorPool> descriptors_;
  Buffer dummyObjects_;  // bound at binding 2 by the single-transform form
};

}  // namespace orbit::gpu
