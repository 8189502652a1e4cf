#pragma once
// The posing that `orbit align` hands ICP (align/icp.hpp) for each iteration: the source points
// stored once on the GPU and posed by the compute pass that poses every mesh (one transform,
// gpu/rotate_pass.hpp), or by the CPU's float path (math::poseVertices) as the reference. Both
// round each point to float, as the renderer's vertices are.

#include <memory>
#include <span>
#include <vector>

#include "align/icp.hpp"
#include "gpu/buffer.hpp"
#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/rotate_pass.hpp"
#include "math/types.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::render {

class GpuPointPoser {
 public:
  /// Uploads `points` (as float vertices) once.
  GpuPointPoser(const gpu::Context& context, std::span<const math::Vec3> points);
  /// Poses the points by `transform` on the GPU and reads them back into `out`.
  void pose(const math::Similarity& transform, std::vector<math::Vec3>& out);
  align::Poser poser() {
    return [this](const math::Similarity& t, std::vector<math::Vec3>& out) { pose(t, out); };
  }

 private:
  const gpu::Context* context_;
  std::uint64_t count_;
  gpu::RotatePass pass_;
  gpu::CommandRunner runner_;
  gpu::Buffer in_, out_;
  std::vector<math::PackedVertex> readback_;
};

/// The CPU's float posing of `points` (math::poseVertices, the reference for the GPU's).
align::Poser cpuFloatPoser(std::span<const math::Vec3> points);

/// The transform as posing takes it (rotation, translation and uniform scale).
inline math::RigidTransform rigid(const math::Similarity& s) { return {s.rotation, s.translation, s.scale}; }

}  // namespace orbit::render
