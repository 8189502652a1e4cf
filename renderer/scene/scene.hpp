#pragma once
// A scene as plain data: what a scene file (docs/design.md, "Scenes") says, with every default
// filled in and every path resolved, before any mesh is loaded. Conventions: docs/design.md
// (quaternions (w, x, y, z), rotations of column vectors, angles in degrees where the name says
// so, colours sRGB in 0..1). Parsing lives in scene_json.hpp.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "math/types.hpp"

namespace orbit::scene {

/// A constant rotation about `axis` (unit length) at `degPerSecond`, applied after the
/// orientation: at time t the object's rotation is spin(t) * orientation.
struct Spin {
  math::Vec3 axis{0.0, 1.0, 0.0};
  double degPerSecond = 0.0;
};

struct MeshInstance {
  /// "builtin:NAME", or the path of an OBJ file (resolved against the scene file's folder).
  std::string source;
  math::Vec3 position{0.0, 0.0, 0.0};
  math::Quat orientation{1.0, 0.0, 0.0, 0.0};  ///< unit
  double scale = 1.0;                          ///< > 0
  /// Overrides the mesh's own material colours when given (sRGB, 0..1).
  std::optional<glm::vec3> color;
  std::optional<Spin> spin;
  /// A glTF file's scene to show (default: the file's default scene, else its first).
  std::optional<int> gltfScene;
  /// A glTF file's animation to play: its name, its index ("2") or "none" (default: the first).
  std::optional<std::string> animation;
};

/// What the loaded meshes are kept under: the source, and for a glTF scene chosen by number that
/// number ("model.glb#scene=2"), so that two entries showing two scenes of one file get a mesh
/// each (one entry naming the default scene's number and one naming none load the file twice).
inline std::string meshKey(const MeshInstance& instance) {
  return instance.gltfScene ? instance.source + "#scene=" + std::to_string(*instance.gltfScene) : instance.source;
}

struct CameraSettings {
  std::optional<math::Vec3> target;  ///< empty: "auto", the centre of the scene's bounds
  std::optional<double> distance;    ///< empty: "auto", fit the bounding sphere in the view
  double azimuthDeg = 30.0;
  double elevationDeg = 20.0;
  double fovDeg = 45.0;          ///< vertical, in (0, 180)
  math::Vec3 up{0.0, 1.0, 0.0};  ///< unit length
  /// The camera-to-world rotation C given directly ("orientation" in the file, or the command
  /// line's override); when set it replaces azimuth and elevation.
  std::optional<math::Quat> orientation;
};

/// The most lights a scene may have (the mesh shader's light array; gpu/mesh_pipeline.hpp).
inline constexpr std::size_t kMaxLights = 4;

/// A directional light: light travels along `direction` (unit length, world space).
struct Light {
  math::Vec3 direction{-1.0, -1.0, -1.0};
  glm::vec3 color{1.0f, 1.0f, 1.0f};  ///< sRGB, 0..1
  float intensity = 1.0f;             ///< >= 0
};

struct RenderSettings {
  std::uint32_t width = 1024;
  std::uint32_t height = 768;
  std::uint32_t samples = 4;  ///< 1 or 4
  /// The post-process edge filter on the one-sample picture (`--aa edge`, `"aa": "edge"`).
  bool edgeFilter = false;
};

/// A fly-through key's orientation: a rotation, or a point to look at from the key's position.
struct LookAtPoint {
  math::Vec3 point;
};
using KeyOrientation = std::variant<math::Quat, LookAtPoint>;

struct FlythroughKey {
  double t = 0.0;  ///< seconds, strictly increasing over the keys
  math::Vec3 position{0.0, 0.0, 0.0};
  KeyOrientation orientation = math::Quat(1.0, 0.0, 0.0, 0.0);
  /// "long_way": the segment that ends at this key turns the long way round (camera/flythrough_path.hpp).
  bool longWay = false;
};

struct Flythrough {
  std::string interp = "slerp";                ///< "slerp", "squad" or "euler:SEQ"
  std::string positionInterp = "catmull-rom";  ///< "linear" or "catmull-rom"
  std::vector<FlythroughKey> keys;
};

struct Scene {
  std::vector<MeshInstance> meshes;  ///< at least one
  CameraSettings camera;
  /// Empty means a headlight, which the renderer adds (render/frame_setup.cpp).
  std::vector<Light> lights;
  glm::vec4 background{0.1f, 0.1f, 0.12f, 1.0f};  ///< sRGB colour, alpha 0..1
  RenderSettings render;
  std::optional<Flythrough> flythrough;
};

}  // namespace orbit::scene
