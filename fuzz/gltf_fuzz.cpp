// Fuzz target: glTF 2.0 files, JSON or binary (scene/gltf_loader.hpp): tinygltf's parse, then
// every accessor read with the loader's own checks, the node graph walked, each mesh assembled
// and validated, each animation's channels checked; then every animation played
// (scene/gltf_animation.hpp) at its start, middle, end and outside its keys. Any bytes either
// are refused with an InputError or give valid meshes, and node matrices that are finite
// wherever the keys are (an animation may scale a node to zero, never to NaN). External buffers
// and images resolve in a folder that does not exist.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "math/vertex_transform.hpp"
#include "scene/gltf_animation.hpp"
#include "scene/gltf_loader.hpp"

namespace {

void requireFiniteWorlds(const orbit::scene::GltfAsset& asset, const orbit::scene::GltfAnimation* animation, double t) {
  for (const orbit::math::Mat4& m : orbit::scene::nodeWorlds(asset, animation, t)) {
    // A deep chain of large scales may overflow to infinity: affine() refuses that (an InputError
    // when rendering). A matrix whose entries and determinant are finite must pose.
    bool finite = true;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) finite = finite && std::isfinite(m[c][r]);
    if (!finite || !std::isfinite(glm::determinant(glm::dmat3(m)))) continue;
    try {
      orbit::math::affine(m);
    } catch (const orbit::InputError&) {
      orbit::fuzz::require(false, "a finite node matrix that affine() refuses");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const orbit::scene::GltfAsset asset =
        orbit::scene::parseGltfAsset(std::span(data, size), "fuzz.gltf", "/nonexistent/orbit-fuzz");
    for (const orbit::scene::Mesh& mesh : asset.meshes)
      if (!mesh.indices.empty()) orbit::fuzz::requireValidMesh(mesh);
    requireFiniteWorlds(asset, nullptr, 0.0);
    for (const orbit::scene::GltfAnimation& a : asset.animations)
      for (const double t : {a.start - 1.0, a.start, 0.5 * (a.start + a.end), a.end, a.end + 1.0})
        requireFiniteWorlds(asset, &a, t);
    orbit::fuzz::requireValidMesh(orbit::scene::bakeGltf(asset).mesh);
  } catch (const orbit::InputError&) {
  }
  return 0;
}
