#pragma once
// Axis/angle and rotation vectors. Convention: a rotation by `angle` radians counter-clockwise
// (right-hand rule) about `axis`; as a quaternion <cos(angle/2), axis sin(angle/2)>. A rotation
// vector is axis * angle (radians), the quaternion logarithm doubled.

#include "math/types.hpp"

namespace orbit::math {

struct AxisAngle {
  Vec3 axis{1.0, 0.0, 0.0};  ///< unit length when produced by this library
  double angle = 0.0;        ///< radians
};

/// A rotation vector: direction = axis, length = angle in radians.
struct RotationVector {
  Vec3 v{0.0, 0.0, 0.0};
};

/// <cos(θ/2), a sin(θ/2)> with a = axis / |axis|. A zero axis is allowed only with a zero
/// angle (the identity); otherwise, and for non-finite input, throws InputError.
Quat toQuat(const AxisAngle& aa);

/// The rotation of unit quaternion q as a unit axis and an angle in [0, π] (the canonical
/// quaternion w >= 0). The identity has axis (1, 0, 0) and angle 0.
AxisAngle toAxisAngle(const Quat& q);

/// The rotation matrix of an axis/angle by Rodrigues' formula
/// R = cos θ I + sin θ [a]× + (1 - cos θ) a aᵀ, computed directly (not through a quaternion).
/// Same input rules as toQuat(AxisAngle).
Mat3 toMat3(const AxisAngle& aa);

/// exp(v/2) as a quaternion; the zero vector is the identity. Throws InputError when not finite.
Quat toQuat(const RotationVector& rv);

/// The rotation vector of q with length in [0, π] (the canonical quaternion w >= 0).
RotationVector toRotationVector(const Quat& q);

}  // namespace orbit::math
