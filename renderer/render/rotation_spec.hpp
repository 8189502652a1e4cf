#pragma once
// The rotation SPEC, a one-word notation for a rotation in any form, as `orbit rotation`, `orbit
// slerp` and `orbit align --init` take it (docs/design.md, "The orbit command"):
//   quat:w,x,y,z                      scalar first; normalized
//   matrix:r00,r01,r02,r10,...,r22    row by row; projected onto the nearest rotation
//   axis-angle:x,y,z,DEG              degrees
//   rotvec:x,y,z                      radians
//   euler:SEQ:A,B,C                   degrees; SEQ one of the 24 scipy-style names

#include <string_view>

#include "math/types.hpp"

namespace orbit::render {

/// The unit quaternion a SPEC names. Throws InputError with a one-line message that quotes the
/// SPEC and says what is wrong with it.
math::Quat parseRotationSpec(std::string_view spec);

}  // namespace orbit::render
