// The rotation library checked formula by formula against the course notes
// (../shared/seed/000_b45686d2564fd445.txt). Each formula of the notes is typed out below as
// plain doubles, independently of the library, and compared with what the library computes.
//
// The notes write most of their matrices for row vectors (v' = v M); the project uses column
// vectors (v' = R v, DESIGN.md "Conventions"). So the notes' Euler product, axis/angle matrix
// and quaternion matrix must equal the TRANSPOSES of ours, and every such test also checks that
// the untransposed comparison fails: a library that adopted the notes' row-vector layout would
// fail these tests. Two slides write their matrices for column vectors instead (the direct
// matrix representation and the gimbal-lock example); their tests say so.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <glm/matrix.hpp>

#include "math/axis_angle.hpp"
#include "math/convert.hpp"
#include "math/euler.hpp"
#include "math/frame.hpp"
#include "math/interpolation.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace {

using orbit::math::AxisAngle;
using orbit::math::EulerAngles;
using orbit::math::EulerSequence;
using orbit::math::kPi;
using orbit::math::Mat3;
using orbit::math::Quat;
using orbit::math::Vec3;
using orbit::testing::RandomRotations;

constexpr int kSamples = 1000;
constexpr double kTol = 1e-12;
// A transposition that mattered moves some entry by far more than this over kSamples draws.
constexpr double kClearlyDifferent = 0.1;

/// A 3x3 matrix exactly as the notes print it: rows[r][c] is row r, column c.
using Rows = std::array<std::array<double, 3>, 3>;
using Triple = std::array<double, 3>;

// ---- The notes' formulas, typed from the slides (no library calls) -------------------------

// "Matrix for Euler Angles": the three elementary matrices, written for row vectors.
Rows notesRx(double x) {
  const double c = std::cos(x), s = std::sin(x);
  return {{{1, 0, 0}, {0, c, s}, {0, -s, c}}};
}
Rows notesRy(double y) {
  const double c = std::cos(y), s = std::sin(y);
  return {{{c, 0, -s}, {0, 1, 0}, {s, 0, c}}};
}
Rows notesRz(double z) {
  const double c = std::cos(z), s = std::sin(z);
  return {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}};
}

// "Matrix for Euler Angles": the expanded product Rx Ry Rz.
Rows notesEulerIjk(double x, double y, double z) {
  const double cx = std::cos(x), sx = std::sin(x);
  const double cy = std::cos(y), sy = std::sin(y);
  const double cz = std::cos(z), sz = std::sin(z);
  return {{{cy * cz, cy * sz, -sy},
           {sx * sy * cz - cx * sz, sx * sy * sz + cx * cz, sx * cy},
           {cx * sy * cz + sx * sz, cx * sy * sz - sx * cz, cx * cy}}};
}

// "Axis/Angle (OpenGL) Rotation Matrix", for a unit axis a and angle t.
Rows notesAxisAngle(const Triple& a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  const double ax = a[0], ay = a[1], az = a[2];
  return {{{ax * ax + c * (1 - ax * ax), ax * ay * (1 - c) + az * s, ax * az * (1 - c) - ay * s},
           {ax * ay * (1 - c) - az * s, ay * ay + c * (1 - ay * ay), ay * az * (1 - c) + ax * s},
           {ax * az * (1 - c) + ay * s, ay * az * (1 - c) - ax * s, az * az + c * (1 - az * az)}}};
}

// "Unit Quaternion to Matrix", for q = s + i q1 + j q2 + k q3.
Rows notesQuatMatrix(double s, double q1, double q2, double q3) {
  return {{{1 - 2 * q2 * q2 - 2 * q3 * q3, 2 * q1 * q2 + 2 * s * q3, 2 * q1 * q3 - 2 * s * q2},
           {2 * q1 * q2 - 2 * s * q3, 1 - 2 * q1 * q1 - 2 * q3 * q3, 2 * q2 * q3 + 2 * s * q1},
           {2 * q1 * q3 + 2 * s * q2, 2 * q2 * q3 - 2 * s * q1, 1 - 2 * q1 * q1 - 2 * q2 * q2}}};
}

// "Gimbal Lock": the three factors, written there for column vectors, and their printed product.
Rows notesGimbalRx(double alpha) {
  const double c = std::cos(alpha), s = std::sin(alpha);
  return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
Rows notesGimbalRyQuarterTurn() { return {{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}}; }
Rows notesGimbalRz(double gamma) {
  const double c = std::cos(gamma), s = std::sin(gamma);
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}
Rows notesGimbalProduct(double alpha, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  return {{{0, 0, 1},
           {sa * cg + ca * sg, -sa * sg + ca * cg, 0},
           {-ca * cg + sa * sg, ca * sg + sa * cg, 0}}};
}

/// A quaternion <s, v> as the notes write it.
struct NotesQuat {
  double s;
  Triple v;
};

double notesDot(const Triple& a, const Triple& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Triple notesCross(const Triple& a, const Triple& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// "Unit Quaternions as Rotations": <cos θ/2, a sin θ/2>.
NotesQuat notesFromAxisAngle(const Triple& a, double t) {
  const double s = std::sin(t / 2);
  return {std::cos(t / 2), {a[0] * s, a[1] * s, a[2] * s}};
}

// "Conjugation Performs Rotation": q⁻¹ = <cos θ/2, -a sin θ/2>.
NotesQuat notesInverse(const Triple& a, double t) {
  const double s = std::sin(t / 2);
  return {std::cos(t / 2), {-a[0] * s, -a[1] * s, -a[2] * s}};
}

// "Quaternion Multiplication": q q' = <s s' - v·v', s v' + s' v + v × v'>.
NotesQuat notesProduct(const NotesQuat& q, const NotesQuat& p) {
  const Triple x = notesCross(q.v, p.v);
  return {q.s * p.s - notesDot(q.v, p.v),
          {q.s * p.v[0] + p.s * q.v[0] + x[0], q.s * p.v[1] + p.s * q.v[1] + x[1],
           q.s * p.v[2] + p.s * q.v[2] + x[2]}};
}

// "Spherical Linear Interpolation": sin((1-t)θ)/sin θ a + sin(tθ)/sin θ b, θ = acos(a·b), for
// unit 4-vectors a and b given as (s, q1, q2, q3).
std::array<double, 4> notesSlerp(double t, const std::array<double, 4>& a,
                                 const std::array<double, 4>& b) {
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

Rows product(const Rows& a, const Rows& b) {
  Rows out{};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c)
      for (std::size_t k = 0; k < 3; ++k) out[r][c] += a[r][k] * b[k][c];
  return out;
}

double maxDiff(const Rows& a, const Rows& b) {
  double worst = 0.0;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a[r][c] - b[r][c]));
  return worst;
}

/// Largest entry-wise difference between the notes' matrix and m, row r column c against row r
/// column c (GLM indexes column first: m[c][r]).
double maxDiff(const Rows& notes, const Mat3& m) {
  double worst = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(notes[r][c] - m[c][r]));
  return worst;
}

/// The notes' row-vector product v M.
Vec3 rowTimes(const Vec3& v, const Rows& m) {
  return {v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
          v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
          v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2]};
}

/// The column-vector product M v, for a matrix printed as the notes print it.
Vec3 timesColumn(const Rows& m, const Vec3& v) {
  return {m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
          m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
          m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z};
}

double maxDiff(const Vec3& a, const Vec3& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

/// Component-wise difference, not up to sign: the formulas pick a definite representative.
double maxDiff(const NotesQuat& n, const Quat& q) {
  return std::max({std::abs(n.s - q.w), std::abs(n.v[0] - q.x), std::abs(n.v[1] - q.y),
                   std::abs(n.v[2] - q.z)});
}

double maxDiff(const std::array<double, 4>& n, const Quat& q) {
  return std::max(
      {std::abs(n[0] - q.w), std::abs(n[1] - q.x), std::abs(n[2] - q.y), std::abs(n[3] - q.z)});
}

Triple triple(const Vec3& v) { return {v.x, v.y, v.z}; }
NotesQuat notesQuat(const Quat& q) { return {q.w, {q.x, q.y, q.z}}; }
std::array<double, 4> sxyz(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
Quat negated(const Quat& q) { return Quat(-q.w, -q.x, -q.y, -q.z); }

EulerAngles euler(const char* seq, double a, double b, double c) {
  return EulerAngles{EulerSequence::parse(seq), {a, b, c}, false};
}

}  // namespace

// "Matrix for Euler Angles": each of the notes' elementary matrices is the transpose of ours,
// and the notes' row-vector v Rx(θ) is our column-vector Rx(θ) v.
TEST(CourseNotes, ElementaryRotationsAreTransposesOfOurs) {
  RandomRotations rr(1001u);
  double untransposed = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const Vec3 v = rr.unitVector() * rr.uniform(0.1, 10.0);
    ASSERT_LT(maxDiff(notesRx(t), glm::transpose(orbit::math::rotationX(t))), kTol)
        << "angle " << t;
    ASSERT_LT(maxDiff(notesRy(t), glm::transpose(orbit::math::rotationY(t))), kTol)
        << "angle " << t;
    ASSERT_LT(maxDiff(notesRz(t), glm::transpose(orbit::math::rotationZ(t))), kTol)
        << "angle " << t;
    using orbit::math::Axis;
    ASSERT_LT(maxDiff(notesRx(t), glm::transpose(orbit::math::axisRotation(Axis::X, t))), kTol);
    ASSERT_LT(maxDiff(notesRy(t), glm::transpose(orbit::math::axisRotation(Axis::Y, t))), kTol);
    ASSERT_LT(maxDiff(notesRz(t), glm::transpose(orbit::math::axisRotation(Axis::Z, t))), kTol);
    ASSERT_LT(maxDiff(rowTimes(v, notesRy(t)), orbit::math::rotationY(t) * v), 10 * kTol);
    untransposed = std::max(untransposed, maxDiff(notesRx(t), orbit::math::rotationX(t)));
  }
  EXPECT_GT(untransposed, kClearlyDifferent) << "the notes' Rx equals ours untransposed";
}

// "Matrix for Euler Angles": the printed expansion of Rx Ry Rz is the product of the three
// printed factors (this checks the notes' formulas as typed here, not the library).
TEST(CourseNotes, EulerProductExpansionMatchesItsFactors) {
  RandomRotations rr(1002u);
  for (int i = 0; i < kSamples; ++i) {
    const double x = rr.uniform(-kPi, kPi), y = rr.uniform(-kPi, kPi), z = rr.uniform(-kPi, kPi);
    ASSERT_LT(maxDiff(notesEulerIjk(x, y, z), product(product(notesRx(x), notesRy(y)), notesRz(z))),
              kTol)
        << "angles " << x << ", " << y << ", " << z;
  }
}

// "Matrix for Euler Angles": with row vectors, v Rx Ry Rz turns about x first, then y, then z,
// all about the fixed world axes: our extrinsic xyz (a, b, c) = Rz(c) Ry(b) Rx(a). So the notes'
// ijk matrix is the transpose of ours, by the direct product and through the quaternion.
TEST(CourseNotes, EulerIjkIsTransposeOfExtrinsicXyz) {
  RandomRotations rr(1003u);
  double untransposed = 0.0, intrinsic = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double a = rr.uniform(-kPi, kPi), b = rr.uniform(-kPi, kPi), c = rr.uniform(-kPi, kPi);
    const Rows notes = notesEulerIjk(a, b, c);
    const EulerAngles e = euler("xyz", a, b, c);
    const Mat3 ours = orbit::math::toMat3(e);
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol)
        << "angles " << a << ", " << b << ", " << c;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(orbit::math::toQuat(e)))), kTol)
        << "angles " << a << ", " << b << ", " << c;
    const Vec3 v = rr.unitVector();
    ASSERT_LT(maxDiff(rowTimes(v, notes), ours * v), kTol);
    untransposed = std::max(untransposed, maxDiff(notes, ours));
    intrinsic = std::max(
        intrinsic, maxDiff(notes, glm::transpose(orbit::math::toMat3(euler("XYZ", a, b, c)))));
  }
  EXPECT_GT(untransposed, kClearlyDifferent) << "the notes' ijk matrix equals ours untransposed";
  EXPECT_GT(intrinsic, kClearlyDifferent) << "the notes' ijk matrix matches intrinsic XYZ too";
}

// "Local vs. World Coordinates": the world-axis sequence read in reverse about the local axes is
// the same rotation, so the notes' ijk matrix is also the transpose of our intrinsic ZYX (c, b, a).
TEST(CourseNotes, ReversedSequenceIsTheLocalAxisForm) {
  RandomRotations rr(1004u);
  for (int i = 0; i < kSamples; ++i) {
    const double a = rr.uniform(-kPi, kPi), b = rr.uniform(-kPi, kPi), c = rr.uniform(-kPi, kPi);
    ASSERT_LT(
        maxDiff(notesEulerIjk(a, b, c), glm::transpose(orbit::math::toMat3(euler("ZYX", c, b, a)))),
        kTol)
        << "angles " << a << ", " << b << ", " << c;
  }
}

// "Axis/Angle (OpenGL) Rotation Matrix": the notes' matrix is the transpose of our Rodrigues
// matrix, and of the matrix of the axis/angle's quaternion.
TEST(CourseNotes, AxisAngleMatrixIsTransposeOfOurs) {
  RandomRotations rr(1005u);
  double untransposed = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 axis = rr.unitVector();
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const Rows notes = notesAxisAngle(triple(axis), t);
    const AxisAngle aa{axis, t};
    const Mat3 ours = orbit::math::toMat3(aa);
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(orbit::math::toQuat(aa)))), kTol)
        << "angle " << t;
    untransposed = std::max(untransposed, maxDiff(notes, ours));
  }
  EXPECT_GT(untransposed, kClearlyDifferent)
      << "the notes' axis/angle matrix equals ours untransposed";
}

// "Axis/Angle (OpenGL) Rotation Matrix": the angle is counter-clockwise. A quarter turn about +z
// takes +x to +y, in the notes' row form and in our column form alike.
TEST(CourseNotes, AxisAngleTurnsCounterClockwise) {
  const Rows notes = notesAxisAngle({0, 0, 1}, kPi / 2);
  EXPECT_LT(maxDiff(rowTimes(Vec3(1, 0, 0), notes), Vec3(0, 1, 0)), kTol);
  EXPECT_LT(maxDiff(orbit::math::toMat3(AxisAngle{Vec3(0, 0, 1), kPi / 2}) * Vec3(1, 0, 0),
                    Vec3(0, 1, 0)),
            kTol);
}

// "Unit Quaternion to Matrix": the notes' matrix in s, q1, q2, q3 is the transpose of ours, for
// q and for -q.
TEST(CourseNotes, QuaternionMatrixIsTransposeOfOurs) {
  RandomRotations rr(1006u);
  double untransposed = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Quat q = rr.quat();
    const Rows notes = notesQuatMatrix(q.w, q.x, q.y, q.z);
    const Mat3 ours = orbit::math::toMat3(q);
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol)
        << "q " << q.w << " " << q.x << " " << q.y << " " << q.z;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(negated(q)))), kTol);
    untransposed = std::max(untransposed, maxDiff(notes, ours));
  }
  EXPECT_GT(untransposed, kClearlyDifferent)
      << "the notes' quaternion matrix equals ours untransposed";
}

// "Unit Quaternions as Rotations": <cos θ/2, a sin θ/2> is our axis/angle quaternion, and has
// unit norm whenever a does (the slide's derivation). A non-unit axis is normalized first.
TEST(CourseNotes, AxisAngleQuaternionHasUnitNorm) {
  RandomRotations rr(1007u);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 a = rr.unitVector();
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const Quat q = orbit::math::toQuat(AxisAngle{a, t});
    const NotesQuat n = notesFromAxisAngle(triple(a), t);
    ASSERT_LT(maxDiff(n, q), kTol) << "angle " << t;
    ASSERT_NEAR(orbit::math::norm(q), 1.0, kTol);
    ASSERT_NEAR(std::sqrt(n.s * n.s + notesDot(n.v, n.v)), 1.0, kTol);
    ASSERT_LT(maxDiff(n, orbit::math::toQuat(AxisAngle{a * rr.uniform(0.1, 10.0), t})), kTol);
  }
}

// "Conjugation Performs Rotation": q <0, v> q⁻¹ is the pure quaternion of the rotated vector,
// equal to our matrix times v and to both rotate functions; the notes' q⁻¹ is our inverse.
TEST(CourseNotes, ConjugationPerformsRotation) {
  RandomRotations rr(1008u);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 a = rr.unitVector();
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const double length = rr.uniform(0.1, 10.0);
    const Vec3 v = rr.unitVector() * length;  // need not be unit, the slide says
    const double tol = kTol * length;
    const Quat q = orbit::math::toQuat(AxisAngle{a, t});

    const Quat inv = orbit::math::inverse(q);
    ASSERT_LT(maxDiff(notesInverse(triple(a), t), inv), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notesInverse(triple(a), t), orbit::math::conjugate(q)), kTol);

    const Quat turned =
        orbit::math::multiply(orbit::math::multiply(q, Quat(0.0, v.x, v.y, v.z)), inv);
    const Vec3 w(turned.x, turned.y, turned.z);
    ASSERT_LT(std::abs(turned.w), tol) << "q v q^-1 is not a pure quaternion";
    ASSERT_LT(maxDiff(w, orbit::math::toMat3(q) * v), tol) << "angle " << t;
    ASSERT_LT(maxDiff(w, orbit::math::rotate(q, v)), tol);
    ASSERT_LT(maxDiff(w, orbit::math::rotateFast(q, v)), tol);
    // The notes' row form gives the same vector: v M with M their quaternion matrix.
    ASSERT_LT(maxDiff(w, rowTimes(v, notesQuatMatrix(q.w, q.x, q.y, q.z))), tol);
  }
}

// "Conjugation Performs Rotation": for a quaternion that is not unit, the inverse is the notes'
// <cos θ/2, -a sin θ/2> divided by |q|², i.e. here by k for q scaled by k.
TEST(CourseNotes, InverseOfScaledQuaternionDividesByNormSquared) {
  RandomRotations rr(1009u);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 a = rr.unitVector();
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const double k = rr.uniform(0.1, 10.0);
    const NotesQuat u = notesFromAxisAngle(triple(a), t);
    const Quat scaled(k * u.s, k * u.v[0], k * u.v[1], k * u.v[2]);
    NotesQuat expected = notesInverse(triple(a), t);
    expected.s /= k;
    for (double& c : expected.v) c /= k;
    ASSERT_LT(maxDiff(expected, orbit::math::inverse(scaled)), kTol / k) << "k " << k;
    ASSERT_LT(maxDiff(NotesQuat{1, {0, 0, 0}},
                      orbit::math::multiply(scaled, orbit::math::inverse(scaled))),
              kTol);
  }
}

// "Quaternion Multiplication": the notes' <s s' - v·v', s v' + s' v + v × v'> is our multiply,
// for any quaternions, unit or not.
TEST(CourseNotes, ProductFormulaIsOurMultiply) {
  RandomRotations rr(1010u);
  for (int i = 0; i < kSamples; ++i) {
    const double ka = rr.uniform(0.1, 3.0), kb = rr.uniform(0.1, 3.0);
    const Quat qa = rr.quat(), qb = rr.quat();
    const Quat a(ka * qa.w, ka * qa.x, ka * qa.y, ka * qa.z);
    const Quat b(kb * qb.w, kb * qb.x, kb * qb.y, kb * qb.z);
    ASSERT_LT(maxDiff(notesProduct(notesQuat(a), notesQuat(b)), orbit::math::multiply(a, b)),
              kTol * ka * kb);
  }
}

// "Quaternion Multiplication": a product of rotations does the right one first (DESIGN.md:
// multiply(a, b) applies b, then a), for vectors and for our matrices; in the notes' row form
// the matrices therefore compose the other way round, M(ab) = M(b) M(a).
TEST(CourseNotes, ProductAppliesRightFactorFirst) {
  RandomRotations rr(1011u);
  for (int i = 0; i < kSamples; ++i) {
    const Quat a = rr.quat(), b = rr.quat();
    const Quat ab = orbit::math::multiply(a, b);
    const Vec3 v = rr.unitVector();
    ASSERT_LT(
        maxDiff(orbit::math::rotate(ab, v), orbit::math::rotate(a, orbit::math::rotate(b, v))),
        kTol);
    ASSERT_LT(orbit::testing::maxAbsDiff(orbit::math::toMat3(ab),
                                         orbit::math::toMat3(a) * orbit::math::toMat3(b)),
              kTol);
    ASSERT_LT(
        maxDiff(notesQuatMatrix(ab.w, ab.x, ab.y, ab.z),
                product(notesQuatMatrix(b.w, b.x, b.y, b.z), notesQuatMatrix(a.w, a.x, a.y, a.z))),
        kTol);
    ASSERT_NEAR(orbit::math::norm(ab), 1.0, kTol) << "unit times unit is not unit";
  }
}

// "Quaternion Multiplication": the product is not commutative. With the quarter turns
// a = Rx(90°) and b = Ry(90°), ab = (½, ½, ½, ½) and ba = (½, ½, ½, -½); ab takes +z to +x
// (b first), ba takes +z to -y (a first).
TEST(CourseNotes, ProductIsNotCommutative) {
  const double h = std::sqrt(0.5);
  const Quat a(h, h, 0, 0), b(h, 0, h, 0);
  const Quat ab = orbit::math::multiply(a, b), ba = orbit::math::multiply(b, a);
  EXPECT_LT(maxDiff(NotesQuat{0.5, {0.5, 0.5, 0.5}}, ab), kTol);
  EXPECT_LT(maxDiff(NotesQuat{0.5, {0.5, 0.5, -0.5}}, ba), kTol);
  EXPECT_LT(maxDiff(orbit::math::rotate(ab, Vec3(0, 0, 1)), Vec3(1, 0, 0)), kTol);
  EXPECT_LT(maxDiff(orbit::math::rotate(ba, Vec3(0, 0, 1)), Vec3(0, -1, 0)), kTol);
  EXPECT_GT(orbit::testing::maxAbsDiff(orbit::math::toMat3(ab), orbit::math::toMat3(ba)),
            kClearlyDifferent);
}

// "Direct Matrix Representation": for a right-handed orthonormal a, b, c, the matrix with rows
// a, b, c takes a to x, b to y and c to z. That holds when it multiplies column vectors (row i
// dotted with a is 1 for i = 0, else 0): unlike the notes' other matrices, this one is written
// for column vectors. It is the transpose of our frameFromAxes(a, b, c), whose columns are the
// axes and which takes x to a; read as a row-vector matrix the notes' matrix does the same.
TEST(CourseNotes, DirectMatrixIsTransposeOfFrame) {
  RandomRotations rr(1012u);
  const Vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  for (int i = 0; i < kSamples; ++i) {
    const Vec3 a = rr.unitVector();
    const Vec3 u = rr.unitVector();
    const Vec3 p = u - notesDot(triple(u), triple(a)) * a;
    const Vec3 b = p / std::sqrt(notesDot(triple(p), triple(p)));
    const Triple cc = notesCross(triple(a), triple(b));
    const Vec3 c(cc[0], cc[1], cc[2]);
    // The slide's conditions on the frame.
    const Triple bxc = notesCross(triple(b), triple(c)), cxa = notesCross(triple(c), triple(a));
    ASSERT_LT(maxDiff(Vec3(bxc[0], bxc[1], bxc[2]), a), kTol);
    ASSERT_LT(maxDiff(Vec3(cxa[0], cxa[1], cxa[2]), b), kTol);

    const Rows notes{{{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}}};
    ASSERT_LT(maxDiff(timesColumn(notes, a), x), kTol);
    ASSERT_LT(maxDiff(timesColumn(notes, b), y), kTol);
    ASSERT_LT(maxDiff(timesColumn(notes, c), z), kTol);

    const Mat3 frame = orbit::math::frameFromAxes(a, b, c);
    ASSERT_LT(maxDiff(notes, glm::transpose(frame)), kTol);
    ASSERT_LT(maxDiff(frame * x, a), kTol);
    ASSERT_LT(maxDiff(frame * y, b), kTol);
    ASSERT_LT(maxDiff(frame * z, c), kTol);
    ASSERT_LT(maxDiff(glm::transpose(frame) * a, x), kTol);
    ASSERT_LT(maxDiff(glm::transpose(frame) * b, y), kTol);
    ASSERT_LT(maxDiff(glm::transpose(frame) * c, z), kTol);
    ASSERT_LT(maxDiff(rowTimes(x, notes), a), kTol);
    ASSERT_LT(maxDiff(orbit::math::rotate(orbit::math::toQuat(frame), x), a), kTol);
  }
}

// "Gimbal Lock": the slide's factors are written for column vectors, so they are exactly our
// rotationX(α), the quarter turn rotationY(90°) and rotationZ(γ), and its printed product is our
// intrinsic XYZ (α, 90°, γ) untransposed.
TEST(CourseNotes, GimbalLockExampleIsIntrinsicXyz) {
  RandomRotations rr(1013u);
  for (int i = 0; i < kSamples; ++i) {
    const double alpha = rr.uniform(-kPi, kPi), gamma = rr.uniform(-kPi, kPi);
    ASSERT_LT(maxDiff(notesGimbalRx(alpha), orbit::math::rotationX(alpha)), kTol);
    ASSERT_LT(maxDiff(notesGimbalRyQuarterTurn(), orbit::math::rotationY(kPi / 2)), kTol);
    ASSERT_LT(maxDiff(notesGimbalRz(gamma), orbit::math::rotationZ(gamma)), kTol);
    const Rows notes = notesGimbalProduct(alpha, gamma);
    ASSERT_LT(maxDiff(notes, product(product(notesGimbalRx(alpha), notesGimbalRyQuarterTurn()),
                                     notesGimbalRz(gamma))),
              kTol);
    ASSERT_LT(maxDiff(notes, orbit::math::toMat3(euler("XYZ", alpha, kPi / 2, gamma))), kTol)
        << "alpha " << alpha << " gamma " << gamma;
  }
}

// "Gimbal Lock": at a 90° middle angle only α + γ matters, so two splits of the same sum give
// one matrix; extraction reports the lock, sets the third angle to 0, gives the first the whole
// sum, and reproduces the rotation.
TEST(CourseNotes, GimbalLockDependsOnlyOnTheSum) {
  RandomRotations rr(1014u);
  const EulerSequence xyz = EulerSequence::parse("XYZ");
  for (int i = 0; i < kSamples; ++i) {
    const double alpha = rr.uniform(-kPi, kPi), gamma = rr.uniform(-kPi, kPi);
    const double shift = rr.uniform(-kPi, kPi);
    const Mat3 m = orbit::math::toMat3(euler("XYZ", alpha, kPi / 2, gamma));
    const Mat3 other = orbit::math::toMat3(euler("XYZ", alpha + shift, kPi / 2, gamma - shift));
    ASSERT_LT(orbit::testing::maxAbsDiff(m, other), kTol)
        << "alpha " << alpha << " gamma " << gamma;
    ASSERT_LT(maxDiff(notesGimbalProduct(alpha + gamma, 0.0), m), kTol);

    for (const Quat& q :
         {orbit::math::toQuat(euler("XYZ", alpha, kPi / 2, gamma)), orbit::math::toQuat(m)}) {
      const EulerAngles e = orbit::math::toEuler(q, xyz);
      ASSERT_TRUE(e.gimbalLock) << "alpha " << alpha << " gamma " << gamma;
      ASSERT_EQ(e.angles[2], 0.0);
      ASSERT_NEAR(e.angles[1], kPi / 2, kTol);
      ASSERT_NEAR(std::remainder(e.angles[0] - (alpha + gamma), 2 * kPi), 0.0, kTol);
      ASSERT_LE(std::abs(e.angles[0]), kPi);
      ASSERT_LT(orbit::testing::maxAbsDiff(orbit::math::toMat3(e), m), kTol);
    }
  }
}

// "Spherical Linear Interpolation": for ends on one hemisphere (a·b > 0) the notes' formula is our
// slerp, component for component, and stays on the unit sphere.
TEST(CourseNotes, SlerpFormulaMatchesOnTheShortWay) {
  RandomRotations rr(1015u);
  int tested = 0;
  for (int i = 0; i < kSamples; ++i) {
    const Quat a = rr.quat();
    Quat b = rr.quat();
    if (orbit::math::dot(a, b) < 0.0) b = negated(b);
    if (orbit::math::dot(a, b) > 1.0 - 1e-6) continue;  // acos loses digits next to 1
    const double t = rr.uniform(0.0, 1.0);
    const Quat ours = orbit::math::slerp(a, b, t);
    ASSERT_LT(maxDiff(notesSlerp(t, sxyz(a), sxyz(b)), ours), kTol) << "t " << t;
    ASSERT_NEAR(orbit::math::norm(ours), 1.0, kTol);
    ++tested;
  }
  EXPECT_GT(tested, kSamples * 9 / 10);
}

// "Quaternion Interpolation": when a·b < 0 the short way negates one end first, so our slerp(a, b)
// is the notes' Slerp(a, -b); the notes' formula on a and b as given is the long way round,
// which our slerp gives on request. The short way spans at most 90° on the 4D sphere.
TEST(CourseNotes, SlerpNegatesOneEndWhenTheDotIsNegative) {
  RandomRotations rr(1016u);
  int tested = 0;
  double differs = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const Quat a = rr.quat();
    Quat b = rr.quat();
    if (orbit::math::dot(a, b) > 0.0) b = negated(b);
    if (orbit::math::dot(a, b) < -1.0 + 1e-6) continue;  // acos loses digits next to -1
    const double t = rr.uniform(0.0, 1.0);
    const Quat shortWay = orbit::math::slerp(a, b, t);
    ASSERT_LT(maxDiff(notesSlerp(t, sxyz(a), sxyz(negated(b))), shortWay), kTol) << "t " << t;
    ASSERT_LT(maxDiff(notesSlerp(t, sxyz(a), sxyz(b)),
                      orbit::math::slerp(a, b, t, orbit::math::Path::Long)),
              kTol)
        << "t " << t;
    const Quat sameSide = orbit::math::alignHemisphere(a, b);
    ASSERT_LE(std::acos(std::clamp(orbit::math::dot(a, sameSide), -1.0, 1.0)), kPi / 2);
    differs = std::max(differs, orbit::testing::rotationDiff(
                                    orbit::math::slerp(a, b, 0.5),
                                    orbit::math::slerp(a, b, 0.5, orbit::math::Path::Long)));
    ++tested;
  }
  EXPECT_GT(tested, kSamples * 9 / 10);
  EXPECT_GT(differs, kClearlyDifferent) << "the short and long ways are the same rotations";
}
