#pragma once
// `orbit view --align SOURCE TARGET`: the viewer shows the target (grey) and the source
// (orange) where registration has put it so far; N runs one more ICP iteration
// (align/icp.hpp's IcpRun, posing on the CPU's float path), and the readout shows the iteration,
// the RMSE, the fitness and the rotation and translation found.

#include <string>
#include <vector>

#include "align/icp.hpp"
#include "math/vertex_transform.hpp"
#include "scene/point_cloud.hpp"
#include "scene/scene.hpp"

namespace orbit::viewer {

/// The scene `--align` shows: the target (entry 0) and the source (entry 1), both OBJ meshes (the
/// caller checks), with the default scene's camera, lights and background.
scene::Scene alignmentScene(const std::string& source, const std::string& target);

class Alignment {
 public:
  /// Reads both files' points (scene/point_cloud.hpp), to register by `method`.
  Alignment(const std::string& source, const std::string& target, align::Method method);

  /// One more iteration; false once ICP has stopped.
  bool step();
  /// Where the source is now (the scene's entry 1).
  math::RigidTransform placement() const;
  /// The readout's lines.
  std::vector<std::string> lines() const;

  static constexpr std::size_t kSourceEntry = 1;

 private:
  scene::PointCloud source_, target_;
  align::IcpRun run_;
};

}  // namespace orbit::viewer
