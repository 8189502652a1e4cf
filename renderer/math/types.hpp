#pragma once
// Value types of the rotation library, and the conventions every math header follows
// (docs/design.md, "Conventions"; binding):
//   - right-handed world, column vectors: v' = R v; matrices are GLM's (column-major, so
//     m[c][r] is row r, column c); anything a person reads is written row by row;
//   - quaternions q = (w, x, y, z), scalar first. glm::dquat's constructor takes w first but
//     stores x, y, z, w: convert with wxyz()/quatFromWxyz(), never by copying memory;
//   - Hamilton product: a * b applies b first, then a; a unit quaternion rotates v by q v q*;
//   - angles are radians everywhere in the C++ API (degrees only at the CLI/JSON edge).
// Everything is double precision: this library is the reference the GPU is checked against.

#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace orbit::math {

using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Quat = glm::dquat;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

inline constexpr double kPi = 3.141592653589793238462643383279502884;

/// Degrees to radians.
constexpr double radians(double degrees) { return degrees * (kPi / 180.0); }
/// Radians to degrees.
constexpr double degrees(double radians) { return radians * (180.0 / kPi); }

/// The quaternion (w, x, y, z), scalar first.
inline Quat quatFromWxyz(double w, double x, double y, double z) { return Quat(w, x, y, z); }
inline Quat quatFromWxyz(const std::array<double, 4>& wxyz) { return Quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]); }
/// The components of q in the user-facing order [w, x, y, z].
inline std::array<double, 4> wxyz(const Quat& q) { return {q.w, q.x, q.y, q.z}; }

/// Row r, column c of a GLM matrix (GLM indexes column first).
inline double& at(Mat3& m, int r, int c) { return m[c][r]; }
inline double at(const Mat3& m, int r, int c) { return m[c][r]; }

/// The matrix whose rows are the given arrays: rows[r][c] is row r, column c.
Mat3 mat3FromRows(const std::array<std::array<double, 3>, 3>& rows);
/// The rows of m, as a person reads them.
std::array<std::array<double, 3>, 3> rowsOf(const Mat3& m);

}  // namespace orbit::math
