// The rotation library's quaternion algebra checked formula by formula against the course
// notes (../shared/seed/000_b45686d2564fd445.txt): unit norm, conjugation and the inverse, the
// product and the order it composes in, and slerp. Each formula of the notes is typed out as
// plain doubles, independently of the library, in course_notes_formulas.hpp, and compared with
// what the library computes. The notes' quaternion matrix, used here to check rotation and
// composition, is written for row vectors (v' = v M): it is the transpose of ours
// (course_notes_matrices_test.cpp shows that), so its products compose the other way round.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "course_notes_formulas.hpp"
#include "math/axis_angle.hpp"
#include "math/interpolation.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

// The notes' formulas, and with them the library types and test helpers they are compared with.
using namespace orbit::testing::notes;

// "Unit Quaternions as Rotations": <cos θ/2, a sin θ/2> is our axis/angle quaternion, and has
// unit norm whenever a does (the slide's derivation). A non-unit axis is normalized first.
TEST(CourseNotes, AxisAngleQuaternionHasUnitNorm) {
  RandomRotations rr(1007u);
  for (int i = 0; i < kSamples; ++i) {
    const auto [a, t] = rr.axisAngle();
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
    const auto [a, t] = rr.axisAngle();
    const double length = rr.uniform(0.1, 10.0);
    const Vec3 v = rr.unitVector() * length;  // need not be unit, the slide says
    const double tol = kTol * length;
    const Quat q = orbit::math::toQuat(AxisAngle{a, t});

    const Quat inv = orbit::math::inverse(q);
    ASSERT_LT(maxDiff(notesInverse(triple(a), t), inv), kTol) << "angle " << t;
    ASSERT_LT(maxDiff(notesInverse(triple(a), t), orbit::math::conjugate(q)), kTol);

    const Quat turned = orbit::math::multiply(orbit::math::multiply(q, Quat(0.0, v.x, v.y, v.z)), inv);
    const Vec3 w(turned.x, turned.y, turned.z);
    ASSERT_LT(std::abs(turned.w), tol) << "q v q^-1 is not a pure quaternion";
    ASSERT_LT(maxAbsDiff(w, orbit::math::toMat3(q) * v), tol) << "angle " << t;
    ASSERT_LT(maxAbsDiff(w, orbit::math::rotate(q, v)), tol);
    ASSERT_LT(maxAbsDiff(w, orbit::math::rotateFast(q, v)), tol);
    // The notes' row form gives the same vector: v M with M their quaternion matrix.
    ASSERT_LT(maxAbsDiff(w, rowTimes(v, notesQuatMatrix(q.w, q.x, q.y, q.z))), tol);
  }
}

// "Conjugation Performs Rotation": for a quaternion that is not unit, the inverse is the notes'
// <cos θ/2, -a sin θ/2> divided by |q|², i.e. here by k for q scaled by k.
TEST(CourseNotes, InverseOfScaledQuaternionDividesByNormSquared) {
  RandomRotations rr(1009u);
  for (int i = 0; i < kSamples; ++i) {
    const auto [a, t] = rr.axisAngle();
    const double k = rr.uniform(0.1, 10.0);
    const NotesQuat u = notesFromAxisAngle(triple(a), t);
    const Quat scaled(k * u.s, k * u.v[0], k * u.v[1], k * u.v[2]);
    NotesQuat expected = notesInverse(triple(a), t);
    expected.s /= k;
    for (double& c : expected.v) c /= k;
    ASSERT_LT(maxDiff(expected, orbit::math::inverse(scaled)), kTol / k) << "k " << k;
    ASSERT_LT(maxDiff(NotesQuat{1, {0, 0, 0}}, orbit::math::multiply(scaled, orbit::math::inverse(scaled))), kTol);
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
    ASSERT_LT(maxDiff(notesProduct(notesQuat(a), notesQuat(b)), orbit::math::multiply(a, b)), kTol * ka * kb);
  }
}

// "Quaternion Multiplication": a product of rotations does the right one first (docs/design.md:
// multiply(a, b) applies b, then a), for vectors and for our matrices; in the notes' row form
// the matrices therefore compose the other way round, M(ab) = M(b) M(a).
TEST(CourseNotes, ProductAppliesRightFactorFirst) {
  RandomRotations rr(1011u);
  for (int i = 0; i < kSamples; ++i) {
    const Quat a = rr.quat(), b = rr.quat();
    const Quat ab = orbit::math::multiply(a, b);
    const Vec3 v = rr.unitVector();
    ASSERT_LT(maxAbsDiff(orbit::math::rotate(ab, v), orbit::math::rotate(a, orbit::math::rotate(b, v))), kTol);
    ASSERT_LT(maxAbsDiff(orbit::math::toMat3(ab), orbit::math::toMat3(a) * orbit::math::toMat3(b)), kTol);
    ASSERT_LT(maxDiff(notesQuatMatrix(ab.w, ab.x, ab.y, ab.z),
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
  EXPECT_LT(maxAbsDiff(orbit::math::rotate(ab, Vec3(0, 0, 1)), Vec3(1, 0, 0)), kTol);
  EXPECT_LT(maxAbsDiff(orbit::math::rotate(ba, Vec3(0, 0, 1)), Vec3(0, -1, 0)), kTol);
  EXPECT_GT(maxAbsDiff(orbit::math::toMat3(ab), orbit::math::toMat3(ba)), kClearlyDifferent);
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
    ASSERT_LT(maxDiff(notesSlerp(t, sxyz(a), sxyz(b)), orbit::math::slerp(a, b, t, orbit::math::Path::Long)), kTol)
        << "t " << t;
    const Quat sameSide = orbit::math::alignHemisphere(a, b);
    ASSERT_LE(std::acos(std::clamp(orbit::math::dot(a, sameSide), -1.0, 1.0)), kPi / 2);
    const Quat longWay = orbit::math::slerp(a, b, 0.5, orbit::math::Path::Long);
    differs = std::max(differs, rotationDiff(orbit::math::slerp(a, b, 0.5), longWay));
    ++tested;
  }
  EXPECT_GT(tested, kSamples * 9 / 10);
  EXPECT_GT(differs, kClearlyDifferent) << "the short and long ways are the same rotations";
}
