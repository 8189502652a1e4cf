#pragma once
// Orthonormal frames and look-at orientations. Convention: column vectors; a frame's matrix has
// the frame's axes as columns, so it maps local coordinates to world coordinates. Its
// transpose, whose rows are the axes, is the course notes' "direct matrix representation": it
// rotates the axes onto x, y and z.

#include "math/types.hpp"

namespace orbit::math {

/// The rotation whose columns are the given axes: it takes (1,0,0) to x, (0,1,0) to y and
/// (0,0,1) to z. The axes must be unit, mutually orthogonal and right-handed (x × y = z)
/// within kOrthonormalTolerance; otherwise throws InputError.
Mat3 frameFromAxes(const Vec3& x, const Vec3& y, const Vec3& z);

/// Camera-to-world orientation C of a camera looking along `forward` with `up` as close to
/// its up as possible: C·(0,0,-1) = forward/|forward|, C·(0,1,0) in the plane of forward and
/// up. When up is parallel to forward, the shortest rotation from (0,0,-1) onto forward is
/// used. Throws InputError when forward or up is zero or not finite.
Quat lookRotation(const Vec3& forward, const Vec3& up);

/// lookRotation(target - eye, up). Throws InputError when eye == target.
Quat lookAt(const Vec3& eye, const Vec3& target, const Vec3& up);

}  // namespace orbit::math
