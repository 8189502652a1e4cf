// Fuzz target: the OBJ path, from text to a framed camera: tinyobjloader, triangulation, the
// vertex dedupe, smooth normals, the closed-mesh test, validation (scene/obj_loader.hpp), then
// the scene's extent and the "auto" camera that frames it (render/frame_setup.hpp). Any text either
// is refused with an InputError or gives a valid mesh and a finite camera.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "base/error.hpp"
#include "fuzz_checks.hpp"
#include "grow_mutator.hpp"
#include "render/frame_setup.hpp"
#include "scene/obj_loader.hpp"

namespace {

using orbit::fuzz::finite;
using orbit::fuzz::require;
using orbit::fuzz::requireUnit;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // mtllib names resolve in a folder that does not exist: a missing .mtl is a warning.
    const orbit::scene::LoadedMesh loaded =
        orbit::scene::parseObj(std::move(text), "/nonexistent/orbit-fuzz", "fuzz.obj");
    orbit::fuzz::requireValidMesh(loaded.mesh);

    orbit::scene::Scene scene;
    scene.meshes = {orbit::scene::MeshInstance{}};
    scene.meshes.front().source = "fuzz.obj";
    orbit::render::LoadedMeshes meshes;
    meshes.meshes.emplace("fuzz.obj", loaded.mesh);
    const orbit::render::SceneExtent extent = orbit::render::sceneExtent(
        orbit::render::geometryObjects(scene, meshes), orbit::render::ScenePosing(scene, meshes).transforms(0.0));
    require(finite(extent.center) && std::isfinite(extent.radius) && extent.radius >= 0.0, "a non-finite extent");
    const orbit::render::CameraView view = orbit::render::resolveCamera(scene.camera, extent, 4.0 / 3.0);
    requireUnit(view.pose.orientation, "a non-unit camera orientation");
    require(finite(view.pose.position), "a non-finite camera position");
    require(view.depth.near > 0.0 && view.depth.far > view.depth.near && std::isfinite(view.depth.far),
            "a depth range that is empty or not finite");
  } catch (const orbit::InputError&) {
  }
  return 0;
}
