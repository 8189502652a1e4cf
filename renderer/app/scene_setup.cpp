#include "app/scene_setup.hpp"

#include <chrono>
#include <cstdio>
#include <exception>
#include <future>

#include "app/scene_loading.hpp"

namespace orbit::app {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

void printTimings(const StageTimings& rows) {
  double total = 0.0;
  for (const auto& [name, ms] : rows) total += ms;
  std::fprintf(stderr, "timings (ms):\n");
  for (const auto& [name, ms] : rows) std::fprintf(stderr, "  %-48s %8.1f\n", name.c_str(), ms);
  std::fprintf(stderr, "  %-48s %8.1f\n", "total", total);
}

SceneSetup setUpScene(const scene::Scene& scene, const gpu::ContextOptions& options, StageTimings* timings) {
  return setUpScene(scene, [&options] { return std::make_unique<gpu::Context>(options); }, timings);
}

SceneSetup setUpScene(const scene::Scene& scene, const ContextFactory& makeContext, StageTimings* timings) {
  const auto record = [timings](std::string name, double ms) {
    if (timings) timings->emplace_back(std::move(name), ms);
  };
  SceneSetup setup;
  auto start = Clock::now();
  double meshMs = 0.0;
  std::future<LoadedMeshes> pendingMeshes = std::async(std::launch::async, [&scene, &meshMs] {
    const auto begin = Clock::now();
    LoadedMeshes meshes = loadMeshes(scene);
    meshMs = msSince(begin);
    return meshes;
  });
  std::exception_ptr contextError;
  const auto contextStart = Clock::now();
  try {
    setup.context = makeContext();
  } catch (...) {
    contextError = std::current_exception();
  }
  const double contextMs = msSince(contextStart);
  LoadedMeshes loaded = pendingMeshes.get();
  if (contextError) std::rethrow_exception(contextError);
  char overlapped[96];
  std::snprintf(overlapped, sizeof overlapped, "mesh loading | instance and device (%.0f | %.0f)", meshMs, contextMs);
  record(overlapped, msSince(start));

  start = Clock::now();
  setup.extent = sceneExtent(scene, loaded.meshes, 0.0);
  setup.swept = sweptExtent(scene, loaded.meshes);
  record("framing", msSince(start));

  start = Clock::now();
  setup.geometry = std::make_unique<gpu::SceneGeometry>(*setup.context, geometryObjects(scene, loaded));
  record("geometry and texture upload", msSince(start));
  setup.warnings = std::move(loaded.warnings);
  return setup;  // `loaded` goes here, before the caller's renderer allocates its targets
}

}  // namespace orbit::app
