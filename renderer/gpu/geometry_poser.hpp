#pragma once
// Posing a SceneGeometry for a frame: every object's vertices moved by its transform into the
// geometry's posed buffer, on the GPU with the batched compute pass, or on the CPU with the
// float reference path (to prove they agree) and then uploaded.

#include <memory>
#include <vector>

#include "gpu/commands.hpp"
#include "gpu/context.hpp"
#include "gpu/rotate_pass.hpp"
#include "gpu/scene_geometry.hpp"
#include "math/vertex_transform.hpp"

namespace orbit::gpu {

enum class Posing {
  Gpu,  ///< shaders/rotate.comp, batched: one transform per object
  Cpu,  ///< math::poseVertices, then uploaded
};

class GeometryPoser {
 public:
  GeometryPoser(const Context& context, const SceneGeometry& geometry, Posing posing);

  /// Writes the geometry's posed() with `transforms` (one per object, in scene order) and waits
  /// for it, unless it holds them already (SceneGeometry::posedWith). Throws InternalError when
  /// the transforms do not match the objects.
  void pose(CommandRunner& runner, const std::vector<math::AffineTransform>& transforms);

 private:
  const Context* context_;
  const SceneGeometry* geometry_;
  Posing posing_;
  std::unique_ptr<RotatePass> rotate_;        // Posing::Gpu only
  std::vector<math::PackedVertex> cpuPosed_;  // Posing::Cpu only
};

}  // namespace orbit::gpu
