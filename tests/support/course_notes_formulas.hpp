#pragma once
// The course notes' formulas (../shared/seed/000_b45686d2564fd445.txt), typed out from the
// slides as plain doubles with no call into the rotation library, and the plain helpers that
// compare them with it. Used by course_notes_matrices_test.cpp and
// course_notes_quaternions_test.cpp. Matrices are kept as the notes print them (Rows: row r,
// column c); most are written for row vectors (v' = v M), see the tests for which.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace orbit::testing::notes {

// What the tests compare the formulas with, so that `using namespace orbit::testing::notes`
// brings all they need: the library's types, and the distances and random draws of
// rotation_testing.hpp.
using math::AxisAngle;
using math::EulerAngles;
using math::EulerSequence;
using math::kPi;
using math::Mat3;
using math::Quat;
using math::Vec3;
using orbit::testing::maxAbsDiff;
using orbit::testing::RandomRotations;
using orbit::testing::rotationDiff;

inline constexpr int kSamples = 1000;
inline constexpr double kTol = 1e-12;
// A transposition that mattered moves some entry by far more than this over kSamples draws.
inline constexpr double kClearlyDifferent = 0.1;

/// A 3x3 matrix exactly as the notes print it: rows[r][c] is row r, column c.
using Rows = std::array<std::array<double, 3>, 3>;
using Triple = std::array<double, 3>;

// ---- The notes' formulas, typed from the slides (no library calls) -------------------------

// "Matrix for Euler Angles": the three elementary matrices, written for row vectors.
inline Rows notesRx(double x) {
  const double c = std::cos(x), s = std::sin(x);
  return {{{1, 0, 0}, {0, c, s}, {0, -s, c}}};
}
inline Rows notesRy(double y) {
  const double c = std::cos(y), s = std::sin(y);
  return {{{c, 0, -s}, {0, 1, 0}, {s, 0, c}}};
}
inline Rows notesRz(double z) {
  const double c = std::cos(z), s = std::sin(z);
  return {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}};
}

// "Matrix for Euler Angles": the expanded product Rx Ry Rz.
inline Rows notesEulerIjk(double x, double y, double z) {
  const double cx = std::cos(x), sx = std::sin(x);
  const double cy = std::cos(y), sy = std::sin(y);
  const double cz = std::cos(z), sz = std::sin(z);
  return {{{cy * cz, cy * sz, -sy},
           {sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy},
           {cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy}}};
}

// "Axis/Angle (OpenGL) Rotation Matrix", for a unit axis a and angle t.
inline Rows notesAxisAngle(const Triple& a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  const double ax = a[0], ay = a[1], az = a[2];
  return {{{ax * ax + c * (1 - ax * ax), ax * ay * (1 - c) + az * s, ax * az * (1 - c) - ay * s},
           {ax * ay * (1 - c) - az * s, ay * ay + c * (1 - ay * ay), ay * az * (1 - c) + ax * s},
           {ax * az * (1 - c) + ay * s, ay * az * (1 - c) - ax * s, az * az + c * (1 - az * az)}}};
}

// "Unit Quaternion to Matrix", for q = s + i q1 + j q2 + k q3.
inline Rows notesQuatMatrix(double s, double q1, double q2, double q3) {
  return {{{1 - 2 * q2 * q2 - 2 * q3 * q3, 2 * q1 * q2 + 2 * s * q3, 2 * q1 * q3 - 2 * s * q2},
           {2 * q1 * q2 - 2 * s * q3, 1 - 2 * q1 * q1 - 2 * q3 * q3, 2 * q2 * q3 + 2 * s * q1},
           {2 * q1 * q3 + 2 * s * q2, 2 * q2 * q3 - 2 * s * q1, 1 - 2 * q1 * q1 - 2 * q2 * q2}}};
}

// "Gimbal Lock": the three factors, written there for column vectors, and their printed product.
inline Rows notesGimbalRx(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
inline Rows notesGimbalRyQuarterTurn() { return {{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}}; }
inline Rows notesGimbalRz(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}
inline Rows notesGimbalProduct(double alpha, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  return {{{0, 0, 1}, {sa * cg + ca * sg, -sa * sg + ca * cg, 0}, {-ca * cg + sa * sg, ca * sg + sa * cg, 0}}};
}

/// A quaternion <s, v> as the notes write it.
struct NotesQuat {
  double s;
  Triple v;
};

inline double notesDot(const Triple& a, const Triple& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Triple notesCross(const Triple& a, const Triple& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// "Unit Quaternions as Rotations": <cos θ/2, a sin θ/2>.
inline NotesQuat notesFromAxisAngle(const Triple& a, double t) {
  const double s = std::sin(t / 2);
  return {std::cos(t / 2), {a[0] * s, a[1] * s, a[2] * s}};
}

// "Conjugation Performs Rotation": q⁻¹ = <cos θ/2, -a sin θ/2>.
inline NotesQuat notesInverse(const Triple& a, double t) {
  const double s = std::sin(t / 2);
  return {std::cos(t / 2), {-a[0] * s, -a[1] * s, -a[2] * s}};
}

// "Quaternion Multiplication": q q' = <s s' - v·v', s v' + s' v + v × v'>.
inline NotesQuat notesProduct(const NotesQuat& q, const NotesQuat& p) {
  const Triple x = notesCross(q.v, p.v);
  return {q.s * p.s - notesDot(q.v, p.v),
          {q.s * p.v[0] + p.s * q.v[0] + x[0], q.s * p.v[1] + p.s * q.v[1] + x[1], q.s * p.v[2] + p.s * q.v[2] + x[2]}};
}

// "Spherical Linear Interpolation": sin((1-t)θ)/sin θ a + sin(tθ)/sin θ b, θ = acos(a·b), for
// unit 4-vectors a and b given as (s, q1, q2, q3).
inline std::array<double, 4> notesSlerp(double t, const std::array<double, 4>& a, const std::array<double, 4>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < 4; ++i) d += a[i] * b[i];
  const double theta = std::acos(std::clamp(d, -1.0, 1.0));  // clamp: rounding may leave |d| > 1
  const double ka = std::sin((1 - t) * theta) / std::sin(theta);
  const double kb = std::sin(t * theta) / std::sin(theta);
  std::array<double, 4> out{};
  for (std::size_t i = 0; i < 4; ++i) out[i] = ka * a[i] + kb * b[i];
  return out;
}

// ---- Plain helpers ---------------------------------------------------------------------------

inline Rows product(const Rows& a, const Rows& b) {
  Rows out{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 3; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

/// The same matrix in GLM's layout, which indexes column first: row r, column c is m[c][r].
inline Mat3 fromRows(const Rows& rows) {
  Mat3 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = rows[r][c];
  return m;
}

inline double maxDiff(const Rows& a, const Rows& b) { return maxAbsDiff(fromRows(a), fromRows(b)); }

/// Largest entry-wise difference between the notes' matrix and m, row r column c against row r
/// column c.
inline double maxDiff(const Rows& notes, const Mat3& m) { return maxAbsDiff(fromRows(notes), m); }

/// The notes' row-vector product v M.
inline Vec3 rowTimes(const Vec3& v, const Rows& m) {
  return {v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0], v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
          v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2]};
}

/// The column-vector product M v, for a matrix printed as the notes print it.
inline Vec3 timesColumn(const Rows& m, const Vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z, m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

/// Component-wise difference, not up to sign: the formulas pick a definite representative.
inline double maxDiff(const NotesQuat& n, const Quat& q) {
  return std::max({std::abs(n.s - q.w), std::abs(n.v[0] - q.x), std::abs(n.v[1] - q.y), std::abs(n.v[2] - q.z)});
}

inline double maxDiff(const std::array<double, 4>& n, const Quat& q) {
  return std::max({std::abs(n[0] - q.w), std::abs(n[1] - q.x), std::abs(n[2] - q.y), std::abs(n[3] - q.z)});
}

inline Triple triple(const Vec3& v) { return {v.x, v.y, v.z}; }
inline NotesQuat notesQuat(const Quat& q) { return {q.w, {q.x, q.y, q.z}}; }
inline std::array<double, 4> sxyz(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline Quat negated(const Quat& q) { return Quat(-q.w, -q.x, -q.y, -q.z); }

inline EulerAngles euler(const char* seq, double a, double b, double c) {
  return EulerAngles{EulerSequence::parse(seq), {a, b, c}, false};
}

}  // namespace orbit::testing::notes
