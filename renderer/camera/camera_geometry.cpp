#include "camera/camera_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"

namespace orbit::camera {

math::Quat upFrame(const math::Vec3& up) {
  const math::Vec3 y{0.0, 1.0, 0.0};
  const math::Vec3 u = glm::normalize(up);
  const double c = glm::dot(y, u);
  if (c < -1.0 + 1e-12) return math::toQuat(math::AxisAngle{{1.0, 0.0, 0.0}, math::kPi});
  // q = (1 + c, y × u) normalized: half the angle between y and u, about their normal.
  return glm::normalize(math::Quat(1.0 + c, glm::cross(y, u)));
}

math::Quat orbitOrientation(double azimuth, double elevation, const math::Vec3& up) {
  const math::Quat ry = math::toQuat(math::AxisAngle{{0.0, 1.0, 0.0}, azimuth});
  const math::Quat rx = math::toQuat(math::AxisAngle{{1.0, 0.0, 0.0}, -elevation});
  return glm::normalize(upFrame(up) * ry * rx);
}

math::Vec3 Pose::forward() const { return orientation * math::Vec3(0.0, 0.0, -1.0); }
math::Vec3 Pose::up() const { return orientation * math::Vec3(0.0, 1.0, 0.0); }
math::Vec3 Pose::right() const { return orientation * math::Vec3(1.0, 0.0, 0.0); }

Pose orbitPose(const math::Vec3& target, double distance, const math::Quat& orientation) {
  return Pose{orientation, target + orientation * math::Vec3(0.0, 0.0, distance)};
}

double fitDistance(double radius, double fovY, double aspect, double margin) {
  const double fovX = 2.0 * std::atan(std::tan(fovY / 2.0) * aspect);
  const double narrow = std::min(fovY, fovX);
  return margin * radius / std::sin(narrow / 2.0);
}

math::Mat4 viewMatrix(const Pose& pose) {
  // World-to-camera: R = Cᵀ, t = -Cᵀ·position.
  const math::Mat3 rt = glm::transpose(glm::mat3_cast(pose.orientation));
  math::Mat4 view(rt);
  view[3] = math::Vec4(-(rt * pose.position), 1.0);
  return view;
}

math::Mat4 perspective(double fovY, double aspect, double near, double far) {
  const double f = 1.0 / std::tan(fovY / 2.0);
  math::Mat4 p(0.0);  // column-major: p[column][row]
  p[0][0] = f / aspect;
  p[1][1] = -f;  // view +Y up -> clip -Y, the top row of the image
  p[2][2] = far / (near - far);
  p[2][3] = -1.0;
  p[3][2] = near * far / (near - far);
  return p;
}

DepthRange depthRange(const Pose& pose, const math::Vec3& center, double radius) {
  const double along = glm::dot(center - pose.position, pose.forward());
  const double far = std::max(along + radius * 1.01, 1e-3);
  const double near = std::max(along - radius * 1.01, far * 1e-4);
  return {near, far};
}

}  // namespace orbit::camera
