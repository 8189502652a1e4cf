#include "math/frame.hpp"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "base/error.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

Vec3 unit(const Vec3& v, const char* what) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
    throw InputError(std::string(what) + " is not finite");
  const double n = std::hypot(v.x, std::hypot(v.y, v.z));
  if (n == 0.0) throw InputError(std::string(what) + " is zero");
  return v / n;
}

}  // namespace

Mat3 frameFromAxes(const Vec3& x, const Vec3& y, const Vec3& z) {
  const Mat3 m(x, y, z);  // GLM takes columns
  if (!(orthonormalityError(m) <= kOrthonormalTolerance))
    throw InputError("frame axes are not unit length and mutually orthogonal");
  if (glm::determinant(m) < 0.0) throw InputError("frame axes are left-handed (x × y = -z)");
  return nearestRotation(m);
}

Quat lookRotation(const Vec3& forward, const Vec3& up) {
  const Vec3 f = unit(forward, "look direction");
  const Vec3 u = unit(up, "up vector");
  const Vec3 side = glm::cross(f, u);
  const double sideLength = glm::length(side);
  if (sideLength < 1e-12) return rotationBetween(Vec3(0.0, 0.0, -1.0), f);
  // cross(f, u) is perpendicular to f only to rounding / sin(angle between them); remove what
  // is left along f, or the nearest-rotation projection below would tilt the view off forward.
  const Vec3 r0 = side / sideLength;
  const Vec3 right = glm::normalize(r0 - glm::dot(r0, f) * f);
  const Vec3 cameraUp = glm::cross(right, f);
  // Columns: camera +X (right), +Y (up), +Z (backwards, since the camera looks down -Z).
  return toQuat(Mat3(right, cameraUp, -f));
}

Quat lookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  if (eye == target) throw InputError("look-at: eye and target are the same point");
  return lookRotation(target - eye, up);
}

}  // namespace orbit::math
