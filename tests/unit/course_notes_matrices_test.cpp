// The rotation library's matrices checked formula by formula against the course notes
// (../shared/seed/000_b45686d2564fd445.txt): Euler angles, the axis/angle matrix, the quaternion
// matrix, the direct matrix representation and gimbal lock. Each formula of the notes is typed
// out as plain doubles, independently of the library, in course_notes_formulas.hpp, and
// compared with what the library computes.
//
// The notes write most of their matrices for row vectors (v' = v M); the project uses column
// vectors (v' = R v, docs/design.md "Conventions"). So the notes' Euler product, axis/angle matrix
// and quaternion matrix must equal the TRANSPOSES of ours, and every such test also checks that
// the untransposed comparison fails: a library that adopted the notes' row-vector layout would
// fail these tests. Two slides write their matrices for column vectors instead (the direct
// matrix representation and the gimbal-lock example); their tests say so.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/matrix.hpp>

#include "course_notes_formulas.hpp"
#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/frame.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

// The notes' formulas, and with them the library types and test helpers they are compared with.
using namespace orbit::testing::notes;

// "Matrix for Euler Angles": each of the notes' elementary matrices is the transpose of ours,
// and the notes' row-vector v Rx(θ) is our column-vector Rx(θ) v.
TEST(CourseNotes, ElementaryRotationsAreTransposesOfOurs) {
  RandomRotations rr(1001u);
  double untransposed = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double t = rr.uniform(-2 * kPi, 2 * kPi);
    const Vec3 v = rr.unitVector() * rr.uniform(0.1, 10.0);
    ASSERT_LT(maxDiff(notesRx(t), glm::transpose(orbit::math::rotationX(t))), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notesRy(t), glm::transpose(orbit::math::rotationY(t))), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notesRz(t), glm::transpose(orbit::math::rotationZ(t))), kTol) << "angle " << t;
    using orbit::math::Axis;
    ASSERT_LT(maxDiff(notesRx(t), glm::transpose(orbit::math::axisRotation(Axis::X, t))), kTol);
    ASSERT_LT(maxDiff(notesRy(t), glm::transpose(orbit::math::axisRotation(Axis::Y, t))), kTol);
    ASSERT_LT(maxDiff(notesRz(t), glm::transpose(orbit::math::axisRotation(Axis::Z, t))), kTol);
    ASSERT_LT(maxAbsDiff(rowTimes(v, notesRy(t)), orbit::math::rotationY(t) * v), 10 * kTol);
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
    ASSERT_LT(maxDiff(notesEulerIjk(x, y, z), product(product(notesRx(x), notesRy(y)), notesRz(z))), kTol)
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
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol) << "angles " << a << ", " << b << ", " << c;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(orbit::math::toQuat(e)))), kTol)
        << "angles " << a << ", " << b << ", " << c;
    const Vec3 v = rr.unitVector();
    ASSERT_LT(maxAbsDiff(rowTimes(v, notes), ours * v), kTol);
    untransposed = std::max(untransposed, maxDiff(notes, ours));
    intrinsic = std::max(intrinsic, maxDiff(notes, glm::transpose(orbit::math::toMat3(euler("XYZ", a, b, c)))));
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
    ASSERT_LT(maxDiff(notesEulerIjk(a, b, c), glm::transpose(orbit::math::toMat3(euler("ZYX", c, b, a)))), kTol)
        << "angles " << a << ", " << b << ", " << c;
  }
}

// "Axis/Angle (OpenGL) Rotation Matrix": the notes' matrix is the transpose of our Rodrigues
// matrix, and of the matrix of the axis/angle's quaternion.
TEST(CourseNotes, AxisAngleMatrixIsTransposeOfOurs) {
  RandomRotations rr(1005u);
  double untransposed = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const auto [axis, t] = rr.axisAngle();
    const Rows notes = notesAxisAngle(triple(axis), t);
    const AxisAngle aa{axis, t};
    const Mat3 ours = orbit::math::toMat3(aa);
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(orbit::math::toQuat(aa)))), kTol) << "angle " << t;
    untransposed = std::max(untransposed, maxDiff(notes, ours));
  }
  EXPECT_GT(untransposed, kClearlyDifferent) << "the notes' axis/angle matrix equals ours untransposed";
}

// "Axis/Angle (OpenGL) Rotation Matrix": the angle is counter-clockwise. A quarter turn about +z
// takes +x to +y, in the notes' row form and in our column form alike.
TEST(CourseNotes, AxisAngleTurnsCounterClockwise) {
  const Rows notes = notesAxisAngle({0, 0, 1}, kPi / 2);
  EXPECT_LT(maxAbsDiff(rowTimes(Vec3(1, 0, 0), notes), Vec3(0, 1, 0)), kTol);
  EXPECT_LT(maxAbsDiff(orbit::math::toMat3(AxisAngle{Vec3(0, 0, 1), kPi / 2}) * Vec3(1, 0, 0), Vec3(0, 1, 0)), kTol);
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
    ASSERT_LT(maxDiff(notes, glm::transpose(ours)), kTol) << "q " << q.w << " " << q.x << " " << q.y << " " << q.z;
    ASSERT_LT(maxDiff(notes, glm::transpose(orbit::math::toMat3(negated(q)))), kTol);
    untransposed = std::max(untransposed, maxDiff(notes, ours));
  }
  EXPECT_GT(untransposed, kClearlyDifferent) << "the notes' quaternion matrix equals ours untransposed";
}

// "Direct Matrix Representation": for a right-handed orthonormal a, b, c, the matrix with rows
// a, b, c takes a to x, b to y and c to z. That holds when it multiplies column vectors (row i
// dotted with a is 1 for i = 0, else 0): unlike the notes' other matrices, this one is written
// for column vectors. It is the transpose of our frameFromAxes(a, b, c), whose columns are the
// axes and which takes x to a. Read with row vectors instead (x M), the notes' matrix would take
// x to a as our frame does, i.e. the inverse of what the slide says.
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
    ASSERT_LT(maxAbsDiff(Vec3(bxc[0], bxc[1], bxc[2]), a), kTol);
    ASSERT_LT(maxAbsDiff(Vec3(cxa[0], cxa[1], cxa[2]), b), kTol);

    const Rows notes{{{a.x, a.y, a.z}, {b.x, b.y, b.z}, {c.x, c.y, c.z}}};
    ASSERT_LT(maxAbsDiff(timesColumn(notes, a), x), kTol);
    ASSERT_LT(maxAbsDiff(timesColumn(notes, b), y), kTol);
    ASSERT_LT(maxAbsDiff(timesColumn(notes, c), z), kTol);

    const Mat3 frame = orbit::math::frameFromAxes(a, b, c);
    ASSERT_LT(maxDiff(notes, glm::transpose(frame)), kTol);
    ASSERT_LT(maxAbsDiff(frame * x, a), kTol);
    ASSERT_LT(maxAbsDiff(frame * y, b), kTol);
    ASSERT_LT(maxAbsDiff(frame * z, c), kTol);
    ASSERT_LT(maxAbsDiff(glm::transpose(frame) * a, x), kTol);
    ASSERT_LT(maxAbsDiff(glm::transpose(frame) * b, y), kTol);
    ASSERT_LT(maxAbsDiff(glm::transpose(frame) * c, z), kTol);
    ASSERT_LT(maxAbsDiff(rowTimes(x, notes), a), kTol);
    ASSERT_LT(maxAbsDiff(orbit::math::rotate(orbit::math::toQuat(frame), x), a), kTol);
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
    ASSERT_LT(maxDiff(notes, product(product(notesGimbalRx(alpha), notesGimbalRyQuarterTurn()), notesGimbalRz(gamma))),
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
    ASSERT_LT(maxAbsDiff(m, other), kTol) << "alpha " << alpha << " gamma " << gamma;
    ASSERT_LT(maxDiff(notesGimbalProduct(alpha + gamma, 0.0), m), kTol);

    for (const Quat& q : {orbit::math::toQuat(euler("XYZ", alpha, kPi / 2, gamma)), orbit::math::toQuat(m)}) {
      const EulerAngles e = orbit::math::toEuler(q, xyz);
      ASSERT_TRUE(e.gimbalLock) << "alpha " << alpha << " gamma " << gamma;
      ASSERT_EQ(e.angles[2], 0.0);
      ASSERT_NEAR(e.angles[1], kPi / 2, kTol);
      ASSERT_NEAR(std::remainder(e.angles[0] - (alpha + gamma), 2 * kPi), 0.0, kTol);
      ASSERT_LE(std::abs(e.angles[0]), kPi);
      ASSERT_LT(maxAbsDiff(orbit::math::toMat3(e), m), kTol);
    }
  }
}
