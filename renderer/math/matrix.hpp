#pragma once
// Rotation matrices. Convention: column vectors, v' = R v (GLM storage, column-major). The
// course notes write the same rotations for row vectors (v' = v M): their matrices are the
// transposes of these.

#include "math/types.hpp"

namespace orbit::math {

/// A matrix counts as "close to a rotation" when every entry of MᵀM - I is within this
/// tolerance (and det M > 0); such a matrix is projected onto the nearest rotation. Anything
/// further off is refused: it was not meant as a rotation. 1e-2 accepts matrices typed with
/// two or three significant digits and still refuses a 1% scale or shear.
inline constexpr double kOrthonormalTolerance = 1e-2;

/// Elementary rotations about the coordinate axes (counter-clockwise seen from the axis tip).
Mat3 rotationX(double angle);
Mat3 rotationY(double angle);
Mat3 rotationZ(double angle);

/// The rotation matrix of q (need not be unit: scaled by 2/|q|²). Throws InputError for a zero
/// or non-finite q.
Mat3 toMat3(const Quat& q);

/// toMat3(q) as a homogeneous 4x4 matrix with no translation.
Mat4 toMat4(const Quat& q);

/// Largest entry of |MᵀM - I|: zero for an exact rotation or reflection.
double orthonormalityError(const Mat3& m);

/// The rotation nearest to m in the Frobenius norm (the orthogonal polar factor of m).
/// Throws InputError when m is not finite, is a reflection (det < 0) or is degenerate (det ≈ 0).
Mat3 nearestRotation(const Mat3& m);

/// Checks that m is a rotation within kOrthonormalTolerance and returns its nearest exact
/// rotation; throws InputError naming what is wrong otherwise.
Mat3 checkedRotation(const Mat3& m);

/// The unit quaternion (w >= 0) of a rotation matrix, by Shepperd's method: it solves for the
/// largest of |w|, |x|, |y|, |z| first, so it keeps full precision at every angle, 180°
/// included. m goes through checkedRotation() first.
Quat toQuat(const Mat3& m);

/// toQuat of the upper-left 3x3 block. The bottom row must be (0, 0, 0, 1) (an affine
/// transform); the translation column is ignored. Throws InputError otherwise.
Quat toQuat(const Mat4& m);

}  // namespace orbit::math
