#pragma once
// A camera as transforms.json exports it (NeRF's camera-to-world matrix, OpenGL camera axes, and
// the pinhole intrinsics fl_x, fl_y, cx, cy), for tests that check pixels against geometry.

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace orbit::testing {

/// A camera of transforms.json: pixel (u, v)'s ray through its centre, in world space, scaled
/// so that its component along the optical axis is 1 (axis depth · ray = the point).
struct Camera {
  double fx, fy, cx, cy;
  glm::dvec3 eye, right, up, back;
  glm::dvec3 ray(double u, double v) const {
    const double x = (u + 0.5 - cx) / fx, y = (v + 0.5 - cy) / fy;  // y down in the image
    return x * right - y * up - back;
  }
};

inline Camera cameraOf(const nlohmann::json& nerf, const nlohmann::json& frame) {
  const nlohmann::json& m = frame["transform_matrix"];  // camera-to-world, OpenGL axes
  const auto column = [&m](int c) {
    return glm::dvec3(m[0][c].get<double>(), m[1][c].get<double>(), m[2][c].get<double>());
  };
  return {nerf["fl_x"].get<double>(),
          nerf["fl_y"].get<double>(),
          nerf["cx"].get<double>(),
          nerf["cy"].get<double>(),
          column(3),
          column(0),
          column(1),
          column(2)};
}

}  // namespace orbit::testing
