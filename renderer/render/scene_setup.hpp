#pragma once
// The part every rendering command shares, before its first frame: the scene's meshes loaded on
// a second thread while this one creates the Vulkan instance and device (on lavapipe each takes
// tens of milliseconds and neither needs the other; this way round every driver object is made
// and destroyed on the main thread), the scene's extents measured, and its geometry uploaded.
// Bad input wins over a missing device: a mesh error is reported even when the device failed.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gpu/context.hpp"
#include "gpu/scene_geometry.hpp"
#include "render/frame_setup.hpp"
#include "render/scene_loading.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

/// Wall time per stage, in order, for --timings.
using StageTimings = std::vector<std::pair<std::string, double>>;

/// The table --timings prints on stderr: each stage, then their total.
void printTimings(const StageTimings& timings);

/// What a scene's buffers and images take on the device (estimated from the meshes before any is
/// allocated), and the heap they must fit.
struct MemoryNeed {
  gpu::GeometryBytes geometry;
  std::uint64_t targets = 0;  ///< the frame's colour, depth and readback at the scene's size, and
                              ///< the surface pass's target when it is on
  std::uint64_t heap = 0;
  std::uint64_t total() const { return geometry.total() + targets; }
};

/// "GPU memory (MiB): 795.1 needed of 2048.0 (posed vertices 783.3, meshes 0.7, ...)", and with
/// `resident` the process's resident and peak memory, for --timings.
std::string describeMemory(const MemoryNeed& need, bool resident);

struct SceneSetup {
  // Destruction order matters: the geometry's buffers before the device that owns them.
  std::unique_ptr<gpu::Context> context;
  std::unique_ptr<gpu::SceneGeometry> geometry;
  SceneExtent extent;  ///< the posed scene at the framing time (0 unless `orbit render --time`)
  SceneExtent swept;   ///< holds the scene at every time (depth range of animated sequences)
  ScenePosing posing;  ///< each object's transform at a time
  MemoryNeed memory;
  std::vector<std::string> warnings;  ///< from loading (a missing .mtl or texture), to print once done
};

/// Loads, measures and uploads `scene` on a context made with `options` (the device, and for
/// the viewer the window's surface), and refuses a scene whose buffers and images cannot fit the
/// device's heap before any is allocated (std::runtime_error: how much it needs, how much there
/// is), and
/// frees the host copies of the meshes before returning, so that the driver's targets reuse
/// memory already touched (heap_tuning.hpp). Appends its stages to `timings` when given.
/// `surfacePass`: the frames will also draw the surface pass (gpu/surface_target.hpp), whose
/// target counts in the estimate. `framingTime`: the scene time `extent` is measured at.
SceneSetup setUpScene(const scene::Scene& scene, const gpu::ContextOptions& options, StageTimings* timings = nullptr,
                      MeshUse use = MeshUse::OneFrame, bool surfacePass = false, double framingTime = 0.0);

/// The same with the context made by `makeContext`, on this thread while the meshes load (the
/// viewer opens its window there, so that a bad mesh is reported, exit status 2, even when no
/// window can open).
using ContextFactory = std::function<std::unique_ptr<gpu::Context>()>;
SceneSetup setUpScene(const scene::Scene& scene, const ContextFactory& makeContext, StageTimings* timings = nullptr,
                      MeshUse use = MeshUse::OneFrame, bool surfacePass = false, double framingTime = 0.0);

/// Prints each of the set-up's warnings (a missing .mtl, an unreadable texture) once, as an
/// "orbit: warning: ..." line on stderr: what every command does when it is done.
void printWarnings(const SceneSetup& setup);

}  // namespace orbit::render
