#pragma once
// The rotation SPEC of the command line (docs/design.md, "The orbit command"):
//   quat:w,x,y,z                      scalar first; normalized
//   matrix:r00,r01,r02,r10,...,r22    row by row; projected onto the nearest rotation
//   axis-angle:x,y,z,DEG              degrees
//   rotvec:x,y,z                      radians
//   euler:SEQ:A,B,C                   degrees; SEQ one of the 24 scipy-style names

#include <cstdint>
#include <string_view>

#include "math/types.hpp"

namespace orbit::render {

/// The unit quaternion a SPEC names. Throws InputError with a one-line message that quotes the
/// SPEC and says what is wrong with it.
math::Quat parseRotationSpec(std::string_view spec);

/// One decimal number of a command-line argument: optional sign, digits, exponent; surrounding
/// spaces allowed; NaN, infinity and values out of range refused. `what` names the number in
/// the error message.
double parseNumber(std::string_view text, std::string_view what);

/// A whole number in [lo, hi] (hi at most 2^53, exact in a double): "WHAT 'text' must be a whole
/// number from lo to hi" otherwise.
std::uint64_t parseWholeNumber(std::string_view text, std::string_view what, std::uint64_t lo, std::uint64_t hi);

}  // namespace orbit::render
