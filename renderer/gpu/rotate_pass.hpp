#pragma once
// The compute rotation (shaders/rotate.comp): poses `count` vertices of an input buffer into
// an output buffer, p' = A p + t, n' = N n (A = s R and N = R for a rigid transform; any affine
// one for a glTF node: math::AffineTransform), with one transform, or batched with a transform
// per object (position.w of each input vertex holds its object index as uint bits). Any count
// works: 0, counts that are no multiple of the workgroup, counts past the dispatch limit
// (several dispatches) and buffers past maxStorageBufferRange or maxTexelBufferElements (split
// into bound ranges). Create the input and output buffers with kVertexStreamUsage: the fast
// kernel reads its input through a uniform texel buffer view (see shaders/rotate.comp for why),
// and the output can be bound directly as a vertex buffer: the barrier recorded after the
// dispatch makes it readable as vertex input, by transfers, by the host and by later compute
// work.

#include <cstdint>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/buffer.hpp"
#include "gpu/compute_pipeline.hpp"
#include "gpu/context.hpp"
#include "gpu/unique_handle.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

/// A transform as the shaders read it (std430): the rows of [A | t] for positions, then of
/// [N | 0] for normals ([sR | t] and [R | 0] for a rigid one), computed in double and rounded
/// once (see math::posingRows and shaders/rotate_common.glsl for why a matrix).
using GpuTransform = math::PosingRows;

/// Throws InputError for a zero, NaN or infinite quaternion (and bad translation or scale)
/// before anything reaches the GPU.
inline GpuTransform toGpu(const math::RigidTransform& t) { return math::posingRows(t); }
inline GpuTransform toGpu(const math::AffineTransform& t) { return math::posingRows(t); }

enum class RotateKernel {
  Fast,      ///< input through a texel buffer, several vertices per invocation, whole workgroups
             ///< without a bounds check (see shaders/rotate.comp)
  Baseline,  ///< the straightforward shader: one vertex per invocation, local_size_x = 64
};

/// Usage flags for buffers the pass reads and writes (uniform texel: the fast kernel's input).
constexpr VkBufferUsageFlags kVertexStreamUsage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT |
    VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

/// The fast kernel's shape. The defaults are the fastest measured on lavapipe (2 cores, AVX2):
/// bench/rotate_shader_notes.md. Vertex counts that are no multiple of localSize x
/// verticesPerInvocation leave a remainder for a one-vertex-per-invocation tail dispatch.
struct RotateTuning {
  std::uint32_t localSize = 512;
  std::uint32_t verticesPerInvocation = 2;
  /// Vertices bound per descriptor range, a multiple of 4096; 0: as many as the device allows.
  /// Tests set it low to reach the splitting paths with small buffers.
  std::uint64_t rangeVertices = 0;
};

/// One mesh stored once in the input and posed for `instanceCount` objects: instance k's
/// vertices go to out[posedFirst + k * vertexCount, +vertexCount) with transform firstObject + k
/// (gpu/scene_geometry.hpp keeps the objects of one mesh consecutive).
struct InstanceBlock {
  std::uint64_t sourceFirst = 0;
  std::uint64_t vertexCount = 0;
  std::uint64_t posedFirst = 0;
  std::uint32_t instanceCount = 0;
  std::uint32_t firstObject = 0;
};

class RotatePass {
 public:
  explicit RotatePass(const Context& context, RotateKernel kernel = RotateKernel::Fast, RotateTuning tuning = {});
  RotatePass(const RotatePass&) = delete;  // descriptors_ points into layout_
  RotatePass& operator=(const RotatePass&) = delete;

  /// Records the single-transform form. `in` and `out` hold at least count PackedVertex.
  /// The previous recording of this pass must have finished executing (its descriptor sets
  /// and input views are reused or destroyed).
  void record(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
              const math::RigidTransform& transform);

  /// Records the batched form; `objects` holds objectCount GpuTransform (objectCount >= 1).
  void recordBatched(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                     const Buffer& objects, std::uint32_t objectCount);

  /// Records the instanced form: every block of `blocks`, with `transforms` (one per object).
  /// One dispatch per object and part (whole workgroups, the rest), its transform in push
  /// constants. Any vertex count works (a mesh larger than one bound range is posed in pieces);
  /// the blocks' output ranges must not overlap. Fast kernel only.
  void recordInstanced(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::span<const InstanceBlock> blocks,
                       std::span<const GpuTransform> transforms);

  /// Vertices bound per descriptor range (what maxStorageBufferRange and, for the fast kernel,
  /// maxTexelBufferElements allow, rounded down to a multiple of 4096).
  std::uint64_t verticesPerRange() const { return perRange_; }

 private:
  struct Push {
    GpuTransform single;
    std::uint32_t first, count, objectCount;
    std::uint32_t inFirst, outFirst;  // the instanced form's
  };
  static_assert(sizeof(Push) <= 128, "the push constants every device must allow");
  /// A piece of an instanced block that fits one bound range for input and output.
  struct InstancePiece {
    std::uint64_t sourceFirst, vertexCount, posedFirst, stride;
    std::uint32_t instanceCount, firstObject;
  };
  enum Form : std::uint32_t { kSingle = 0, kBatched = 1, kInstanced = 2 };
  void recordRanges(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, std::uint64_t count,
                    const Buffer& objects, bool batched, Push push);
  std::vector<InstancePiece> instancePieces(std::span<const InstanceBlock> blocks) const;
  /// Dispatches `count` vertices from `first` on of the bound ranges with the bound pipeline
  /// (tail: one vertex per invocation), in as many dispatches as maxComputeWorkGroupCount needs.
  void dispatch(VkCommandBuffer cmd, Push& push, std::uint64_t first, std::uint64_t count, bool tail);
  void recordPiece(VkCommandBuffer cmd, const Buffer& in, const Buffer& out, const InstancePiece& piece,
                   std::span<const GpuTransform> transforms);

  const Context* context_;
  RotateKernel kernel_;
  RotateTuning tuning_;
  std::uint64_t perRange_;
  std::uint64_t maxGroups_;
  // Binding 0, the input, is a uniform texel buffer (fast kernel) or a storage buffer
  // (baseline); 1, the output, and 2, the objects, are storage buffers.
  ComputeLayout layout_;
  VkPipeline pipeline(Form form, bool tail);
  // [form][tail]; the tail pipelines handle what whole workgroups leave, one vertex per
  // invocation with a bounds check. The baseline kernel has only [0][0]. Destroyed before
  // layout_ (declared after it).
  UniqueShaderModule module_;
  UniquePipeline pipelines_[3][2];
  DescriptorSets descriptors_;                // one set per bound range, reset at each recording
  std::vector<UniqueBufferView> inputViews_;  // the fast kernel's, one per range of the last recording
  Buffer dummyObjects_;                       // bound at binding 2 by the single-transform form
};

}  // namespace orbit::gpu
