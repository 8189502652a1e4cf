// Fuzz target: glTF 2.0 files, JSON or binary (scene/gltf_loader.hpp): tinygltf's parse, then
// every accessor read with the loader's own checks, the node graph walked, the mesh assembled and
// validated. Any bytes either are refused with an InputError or give a valid mesh. External
// buffers and images resolve in a folder that does not exist.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "scene/gltf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const orbit::scene::LoadedMesh loaded =
        orbit::scene::parseGltf(std::span(data, size), "fuzz.gltf", "/nonexistent/orbit-fuzz");
    orbit::fuzz::requireValidMesh(loaded.mesh);
  } catch (const orbit::InputError&) {
  }
  return 0;
}
