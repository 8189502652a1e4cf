#pragma once
// Euler angles in all 24 conventions. Naming as in scipy (docs/design.md): three letters from x, y,
// z, no two neighbours equal; lowercase = extrinsic (about the fixed world axes, applied left
// to right), uppercase = intrinsic (about the moving local axes, each after the previous one).
// With column vectors:
//   extrinsic "xyz" (a, b, c) = Rz(c) Ry(b) Rx(a)
//   intrinsic "XYZ" (a, b, c) = Rx(a) Ry(b) Rz(c)
// so extrinsic ijk (a, b, c) is intrinsic KJI (c, b, a). Sequences whose first and last axes
// are equal (xyx, ...) are proper Euler angles; the others are Tait-Bryan angles.
//
// Extraction returns the first and third angle in [-π, π]; the middle one in [-π/2, π/2]
// (Tait-Bryan) or [0, π] (proper Euler). Gimbal lock: when the middle angle is within
// kGimbalLockTolerance of a singular value (±π/2 Tait-Bryan, 0 or π proper Euler) the first
// and third axes coincide and only their sum or difference is defined; then the third angle is
// set to 0, the first absorbs the rest, and gimbalLock is true.

#include <array>
#include <span>
#include <string>
#include <string_view>

#include "math/types.hpp"

namespace orbit::math {

/// Middle-angle distance (radians) from a singular value within which a rotation is reported
/// as gimbal-locked. Zeroing the third angle there moves the rotation by up to about twice the
/// distance, so the tolerance is kept small: 1e-10 rad keeps every round trip within 2e-10 rad
/// while still catching rotations that are at lock up to rounding (those land within ~1e-15).
/// Outside it the angles come from the quaternion directly and the rotation is exact to rounding
/// however close to lock it is (the first and third angles are then individually ill-conditioned,
/// as the singularity makes them).
inline constexpr double kGimbalLockTolerance = 1e-10;

enum class Axis : unsigned char { X = 0, Y = 1, Z = 2 };

/// One of the 24 Euler conventions.
struct EulerSequence {
  std::array<Axis, 3> axes{Axis::X, Axis::Y, Axis::Z};
  bool intrinsic = false;

  /// Parses "xyz", "ZYX", ...; throws InputError naming the text when it is not one of the 24.
  static EulerSequence parse(std::string_view name);
  /// The scipy-style name: lowercase when extrinsic, uppercase when intrinsic.
  std::string name() const;
  /// True for xyx, xzx, yxy, yzy, zxz, zyz (either case).
  bool isProperEuler() const { return axes[0] == axes[2]; }

  friend bool operator==(const EulerSequence&, const EulerSequence&) = default;
};

/// All 24 conventions: the 12 extrinsic sequences, then the same 12 intrinsic.
std::span<const EulerSequence> allEulerSequences();

struct EulerAngles {
  EulerSequence seq;
  std::array<double, 3> angles{0.0, 0.0, 0.0};  ///< radians, in the order of seq's letters
  bool gimbalLock = false;                      ///< set by toEuler() only
};

/// The rotation matrix of a single turn about a coordinate axis.
Mat3 axisRotation(Axis axis, double angle);

/// The product of the three elementary matrices in the order the convention defines.
Mat3 toMat3(const EulerAngles& e);

/// The product of the three elementary quaternions in the order the convention defines.
/// Throws InputError when an angle is not finite.
Quat toQuat(const EulerAngles& e);

/// Euler angles of the rotation q (need not be unit) in convention seq, with the ranges and the
/// gimbal-lock rule stated above. Works directly on the quaternion, in one formula for all 24
/// conventions, so no angle loses precision near the singularity.
EulerAngles toEuler(const Quat& q, EulerSequence seq);

}  // namespace orbit::math
