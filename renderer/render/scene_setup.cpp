#include "render/scene_setup.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <future>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include "base/stopwatch.hpp"
#include "gpu/memory.hpp"
#include "gpu/offscreen_target.hpp"
#include "gpu/surface_target.hpp"
#include "render/resident_memory.hpp"
#include "render/scene_loading.hpp"

namespace orbit::render {
namespace {

using base::Clock;

std::string mib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", double(bytes) / double(1 << 20));
  return text;
}

/// "posed vertices 783.3, meshes 0.7, indices 0.3, textures 0.0, frame targets 10.0" (MiB).
std::string breakdown(const MemoryNeed& need) {
  return "posed vertices " + mib(need.geometry.posedVertices) + ", meshes " + mib(need.geometry.meshVertices) +
         ", indices " + mib(need.geometry.indices) + ", textures " + mib(need.geometry.textures) + ", frame targets " +
         mib(need.targets);
}

MemoryNeed checkMemory(const gpu::Context& context, std::span<const gpu::GeometryObject> objects,
                       const scene::RenderSettings& render, bool surfacePass) {
  MemoryNeed need;
  need.geometry = gpu::estimateGeometry(objects);
  need.targets = gpu::OffscreenTarget::bytesFor(render.width, render.height, render.samples);
  if (surfacePass) need.targets += gpu::SurfaceTarget::bytesFor(render.width, render.height);
  need.heap = gpu::deviceLocalHeapSize(context);
  if (need.total() > need.heap)
    throw std::runtime_error("the scene needs " + mib(need.total()) + " MiB of GPU memory for " +
                             std::to_string(objects.size()) + " objects (" + breakdown(need) + " MiB" +
                             "), more than the device's " + mib(need.heap) + " MiB");
  return need;
}

}  // namespace

std::string describeMemory(const MemoryNeed& need, bool resident) {
  std::string text =
      "GPU memory (MiB): " + mib(need.total()) + " needed of " + mib(need.heap) + " (" + breakdown(need) + ")";
  if (resident) {
    if (const std::optional<std::size_t> now = residentBytes()) text += "; resident now " + mib(*now);
    if (const std::optional<std::size_t> peak = peakResidentBytes()) text += ", peak " + mib(*peak);
  }
  return text;
}

void printTimings(const StageTimings& rows) {
  double total = 0.0;
  for (const auto& [name, ms] : rows) total += ms;
  std::fprintf(stderr, "timings (ms):\n");
  for (const auto& [name, ms] : rows) std::fprintf(stderr, "  %-48s %8.1f\n", name.c_str(), ms);
  std::fprintf(stderr, "  %-48s %8.1f\n", "total", total);
}

SceneSetup setUpScene(const scene::Scene& scene, const gpu::ContextOptions& options, StageTimings* timings, MeshUse use,
                      bool surfacePass, double framingTime) {
  return setUpScene(
      scene, [&options] { return std::make_unique<gpu::Context>(options); }, timings, use, surfacePass, framingTime);
}

SceneSetup setUpScene(const scene::Scene& scene, const ContextFactory& makeContext, StageTimings* timings, MeshUse use,
                      bool surfacePass, double framingTime) {
  const auto record = [timings](std::string name, double ms) {
    if (timings) timings->emplace_back(std::move(name), ms);
  };
  SceneSetup setup;
  auto start = Clock::now();
  double meshMs = 0.0;
  std::future<LoadedMeshes> pendingMeshes = std::async(std::launch::async, [&scene, &meshMs, use] {
    const auto begin = Clock::now();
    LoadedMeshes meshes = loadMeshes(scene, use);
    meshMs = base::millisecondsSince(begin);
    return meshes;
  });
  std::exception_ptr contextError;
  const auto contextStart = Clock::now();
  try {
    setup.context = makeContext();
  } catch (...) {
    contextError = std::current_exception();
  }
  const double contextMs = base::millisecondsSince(contextStart);
  LoadedMeshes loaded = pendingMeshes.get();
  if (contextError) std::rethrow_exception(contextError);
  char overlapped[96];
  std::snprintf(overlapped, sizeof overlapped, "mesh loading | instance and device (%.0f | %.0f)", meshMs, contextMs);
  record(overlapped, base::millisecondsSince(start));

  // Before anything per object is gathered or allocated: a scene of 20,000 teapots is refused
  // before anything large is allocated, not after gigabytes.
  start = Clock::now();
  const std::vector<gpu::GeometryObject> objects = geometryObjects(scene, loaded);
  setup.memory = checkMemory(*setup.context, objects, scene.render, surfacePass);
  record("memory estimate", base::millisecondsSince(start));

  start = Clock::now();
  setup.posing = ScenePosing(scene, loaded);
  setup.extent = sceneExtent(objects, setup.posing.transforms(framingTime));
  setup.swept = sweptExtent(scene, objects, setup.posing);
  record("framing", base::millisecondsSince(start));

  start = Clock::now();
  setup.geometry = std::make_unique<gpu::SceneGeometry>(*setup.context, objects);
  record("geometry and texture upload", base::millisecondsSince(start));
  setup.warnings = std::move(loaded.warnings);
  return setup;  // `loaded` goes here, before the caller's renderer allocates its targets
}

void printWarnings(const SceneSetup& setup) {
  for (const std::string& warning : setup.warnings) std::fprintf(stderr, "orbit: warning: %s\n", warning.c_str());
}

}  // namespace orbit::render
