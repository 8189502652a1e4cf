#pragma once
// One picture of a scene, offscreen, to a PNG file or to stdout, with its surface outputs beside
// it: what `orbit render` does once its options are typed. The outputs are resolved and checked
// (base/output_file.hpp) before any GPU work and again after loading (textures and .mtl files
// are inputs too); everything is encoded before anything is written, and a signal at the one
// frame boundary leaves nothing written.

#include <string>

#include "gpu/offscreen_renderer.hpp"
#include "render/scene_setup.hpp"
#include "render/surface_outputs.hpp"
#include "scene/scene.hpp"

namespace orbit::render {

struct StillOptions {
  std::string output;  ///< the PNG's path, or "-" for stdout (then no surface outputs)
  SurfaceOptions surface;
  std::string device;  ///< the device to pick (gpu::contextOptionsFromEnvironment)
  gpu::Posing posing = gpu::Posing::Gpu;
  double time = 0.0;     ///< scene time, seconds: spins and glTF animations
  bool timings = false;  ///< where the time went, on stderr
};

/// Renders `scene` (its camera already placed) and writes the files atomically. Warnings (a
/// missing .mtl, an unreadable texture) go to stderr once the files are written. `stages`: what
/// the caller already spent (scene parsing), reported first with the timings. Throws InputError
/// (bad input) or runtime errors.
void renderStill(const scene::Scene& scene, const StillOptions& options, StageTimings stages = {});

}  // namespace orbit::render
