#include "camera/node_pose.hpp"

#include <cmath>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "base/error.hpp"

namespace orbit::camera {

Pose nodeCameraPose(const math::Mat4& world, const std::string& what) {
  const auto fail = [&what](const std::string& message) { throw InputError(what + ": " + message); };
  glm::dmat3 r(world);
  for (int c = 0; c < 3; ++c) {
    const double n = glm::length(r[c]);
    if (!(n > 0.0)) fail("the camera's matrix is singular");
    r[c] /= n;
  }
  if (glm::determinant(r) < 0.0) fail("the camera's matrix mirrors: no rotation turns a camera that way");
  const glm::dmat3 squares = glm::transpose(r) * r;  // the identity for a rotation
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k)
      if (std::abs(squares[c][k] - (c == k ? 1.0 : 0.0)) > 1e-6)
        fail("the camera's matrix shears (a non-uniform scale above a turned camera): no rotation does that");
  Pose pose;
  pose.orientation = glm::normalize(glm::quat_cast(r));
  pose.position = glm::dvec3(world[3]);
  return pose;
}

}  // namespace orbit::camera
