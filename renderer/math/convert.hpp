#pragma once
// Conversions between every pair of rotation representations: unit quaternion, 3x3 matrix,
// 4x4 matrix, axis/angle, rotation vector and Euler angles (24 conventions). The unit
// quaternion is the hub: each generic form below goes through toQuat(), and the direct
// formulas (Rodrigues, Euler products) are the overloads in the representation headers.
// Conventions: see types.hpp.

#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"

namespace orbit::math {

/// A unit quaternion, unchanged in direction: the identity conversion of the hub.
inline Quat toQuat(const Quat& q) { return normalize(q); }

template <class From>
Mat3 toMat3(const From& r) {
  return toMat3(toQuat(r));
}
template <class From>
Mat4 toMat4(const From& r) {
  return toMat4(toQuat(r));
}
template <class From>
AxisAngle toAxisAngle(const From& r) {
  return toAxisAngle(toQuat(r));
}
template <class From>
RotationVector toRotationVector(const From& r) {
  return toRotationVector(toQuat(r));
}
template <class From>
EulerAngles toEuler(const From& r, EulerSequence seq) {
  return toEuler(toQuat(r), seq);
}

}  // namespace orbit::math
