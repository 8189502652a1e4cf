#pragma once
// Quaternion algebra. Convention: q = (w, x, y, z) = <s, v> with scalar s = w first; Hamilton
// product, so multiply(a, b) rotates by b first, then by a; a unit quaternion rotates a vector
// by v' = q v q*. q and -q are the same rotation.

#include "math/types.hpp"

namespace orbit::math {

/// Hamilton product <sa sb - va·vb, sa vb + sb va + va × vb>: the rotation b, then a.
Quat multiply(const Quat& a, const Quat& b);

/// The conjugate <s, -v>; for a unit quaternion, the inverse rotation.
Quat conjugate(const Quat& q);

/// Four-dimensional dot product.
double dot(const Quat& a, const Quat& b);

/// Euclidean norm sqrt(w² + x² + y² + z²), computed without overflow or underflow.
double norm(const Quat& q);

/// True when all four components are finite.
bool isFinite(const Quat& q);

/// q / |q|. Throws InputError when q is zero or not finite: such a quaternion has no rotation.
Quat normalize(const Quat& q);

/// The multiplicative inverse q* / |q|². Throws InputError when q is zero or not finite.
Quat inverse(const Quat& q);

/// The same rotation with w >= 0; when w == 0, the first non-zero of x, y, z is made positive,
/// so that every rotation has exactly one canonical unit quaternion.
Quat canonical(const Quat& q);

/// Rotates v by the unit quaternion q as the quaternion product q <0, v> q*.
Vec3 rotate(const Quat& q, const Vec3& v);

/// Rotates v by the unit quaternion q with the cheaper cross-product form
/// v + w t + u × t, t = 2 u × v (u the vector part). Equal to rotate() up to rounding.
Vec3 rotateFast(const Quat& q, const Vec3& v);

/// Quaternion exponential e^s (cos|v|, v/|v| sin|v|), for any quaternion.
Quat exp(const Quat& q);

/// Quaternion logarithm (ln|q|, v/|v| · atan2(|v|, s)), the inverse of exp on the principal
/// branch. For a unit quaternion it is the pure quaternion (0, axis · angle/2). Throws
/// InputError for a zero or non-finite q.
Quat log(const Quat& q);

/// q^t = exp(t log q): for a unit quaternion, the rotation about the same axis by t times the
/// angle of q (following q, not -q: the angle of q is taken in [0, 2π]).
Quat pow(const Quat& q, double t);

/// The angle in [0, π] of the rotation that takes rotation a onto rotation b (so q and -q are
/// zero apart). Inputs need not be unit; zero inputs throw InputError.
double angleBetween(const Quat& a, const Quat& b);

/// The shortest rotation taking the direction `from` onto the direction `to` (neither need be
/// unit). For opposite directions it is a half turn about an axis perpendicular to `from`.
/// Throws InputError when either vector is zero or not finite.
Quat rotationBetween(const Vec3& from, const Vec3& to);

/// A unit vector perpendicular to the non-zero vector v.
Vec3 anyPerpendicular(const Vec3& v);

}  // namespace orbit::math
