#include "math/axis_angle.hpp"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "math/quaternion.hpp"

namespace orbit::math {
namespace {

double length(const Vec3& v) { return std::hypot(v.x, std::hypot(v.y, v.z)); }
bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// The unit axis of aa (zero for the identity), after enforcing the input rules.
Vec3 unitAxis(const AxisAngle& aa, const char* what) {
  if (!finite(aa.axis) || !std::isfinite(aa.angle)) throw InputError(std::string(what) + ": axis/angle is not finite");
  const double n = length(aa.axis);
  if (n == 0.0) {
    if (aa.angle != 0.0) throw InputError(std::string(what) + ": axis is zero but the angle is not");
    return Vec3(0.0);
  }
  return aa.axis / n;
}

}  // namespace

Quat toQuat(const AxisAngle& aa) {
  const Vec3 a = unitAxis(aa, "axis/angle");
  const double s = std::sin(0.5 * aa.angle);
  return Quat(std::cos(0.5 * aa.angle), a.x * s, a.y * s, a.z * s);
}

AxisAngle toAxisAngle(const Quat& q) {
  const Quat c = canonical(normalize(q));
  const Vec3 v(c.x, c.y, c.z);
  const double vn = length(v);
  if (vn == 0.0) return AxisAngle{Vec3(1.0, 0.0, 0.0), 0.0};
  return AxisAngle{v / vn, 2.0 * std::atan2(vn, c.w)};
}

Mat3 toMat3(const AxisAngle& aa) {
  const Vec3 a = unitAxis(aa, "axis/angle");
  const double c = std::cos(aa.angle), s = std::sin(aa.angle), k = 1.0 - c;
  // R = c I + s [a]x + (1 - c) a aᵀ, written row by row.
  return mat3FromRows({{{c + k * a.x * a.x, k * a.x * a.y - s * a.z, k * a.x * a.z + s * a.y},
                        {k * a.y * a.x + s * a.z, c + k * a.y * a.y, k * a.y * a.z - s * a.x},
                        {k * a.z * a.x - s * a.y, k * a.z * a.y + s * a.x, c + k * a.z * a.z}}});
}

Quat toQuat(const RotationVector& rv) {
  if (!finite(rv.v)) throw InputError("rotation vector is not finite");
  const double angle = length(rv.v);
  if (angle == 0.0) return Quat(1.0, 0.0, 0.0, 0.0);
  return toQuat(AxisAngle{rv.v / angle, angle});
}

RotationVector toRotationVector(const Quat& q) {
  const AxisAngle aa = toAxisAngle(q);
  return RotationVector{aa.angle == 0.0 ? Vec3(0.0) : aa.axis * aa.angle};
}

}  // namespace orbit::math
