#include "scene/default_scene.hpp"

#include "scene/scene_json.hpp"

namespace orbit::scene {
namespace {

// Y up. The camera sits on the +Z, +X side (azimuth 30), so +X is to the right and the torus
// on -X to the left. Each mesh is posed with another rotation form: the teapot turned -30°
// about +Y (quaternion), the torus tilted 60° about +X toward the camera (axis/angle), the
// cube turned by intrinsic XYZ Euler angles, so that three of its faces show.
constexpr std::string_view kDefaultScene = R"json({
  "meshes": [
    {"mesh": "builtin:teapot", "position": [0, 0, 0], "scale": 1.4,
     "orientation": {"quat_wxyz": [0.96592582628906831, 0, -0.25881904510252074, 0]},
     "color": [0.92, 0.58, 0.22],
     "spin": {"axis": [0, 1, 0], "deg_per_s": 30}},
    {"mesh": "builtin:torus", "position": [-2.5, 0.3, -0.6], "scale": 0.8,
     "orientation": {"axis_angle": {"axis": [1, 0, 0], "angle_deg": 60}},
     "color": [0.25, 0.5, 0.9]},
    {"mesh": "builtin:cube", "position": [2.5, -0.35, 0.2], "scale": 0.6,
     "orientation": {"euler": {"seq": "XYZ", "angles_deg": [20, 35, 0]}},
     "color": [0.85, 0.22, 0.2]},
    {"mesh": "builtin:sphere", "position": [-1.2, -0.65, 1.8], "scale": 0.4,
     "color": [0.3, 0.75, 0.4]}
  ],
  "camera": {"target": "auto", "distance": "auto", "azimuth_deg": 30, "elevation_deg": 20,
             "fov_deg": 45, "up": [0, 1, 0]},
  "lights": [
    {"direction": [0.6, -1, -0.8], "color": [1, 0.97, 0.92], "intensity": 1.0},
    {"direction": [-1, -0.3, -0.2], "color": [0.7, 0.8, 1], "intensity": 0.35}
  ],
  "background": [0.1, 0.1, 0.12, 1.0],
  "render": {"width": 1024, "height": 768, "samples": 4},
  "flythrough": {"interp": "slerp", "position_interp": "catmull-rom",
    "keys": [{"t": 0, "position": [0, 1.5, 9], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 2, "position": [7, 3, 5], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 4, "position": [8, 1, -4], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 6, "position": [0, 5, -8], "orientation": {"look_at": [0, 0, 0]}}]}
}
)json";

}  // namespace

std::string_view defaultSceneJson() { return kDefaultScene; }

Scene defaultScene() { return parseSceneText(kDefaultScene, "the built-in default scene", ""); }

}  // namespace orbit::scene
