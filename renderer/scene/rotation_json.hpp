#pragma once
// Rotations in scene files (docs/design.md, "Scenes"), written in the forms `orbit rotation` prints:
//   {"quat_wxyz": [w, x, y, z]}                            scalar first; normalized; zero refused
//   {"matrix": [[r00, r01, r02], [r10, ...], [r20, ...]]}  row by row, for column vectors
//                                                          (v' = R v); a matrix close to a
//                                                          rotation is projected onto the
//                                                          nearest one, anything else refused
//   {"axis_angle": {"axis": [x, y, z], "angle_deg": a}}    counter-clockwise about the axis
//                                                          (need not be unit; zero only with
//                                                          a zero angle)
//   {"rotvec": [x, y, z]}                                  axis times angle, in radians
//   {"euler": {"seq": "XYZ", "angles_deg": [a, b, c]}}     any of the 24 scipy-style sequences
//                                                          (math/euler.hpp)
//
// Pasting `orbit rotation` output: that command prints all forms in one object, so an object
// may hold several of them. They must then name the same rotation: each is converted, and any
// that is more than kFormAgreementTolerance (radians) away from the first one in the order
// above is an error naming both. The result is the first form present in that order (so
// quat_wxyz when given, the most exact). The euler object may carry the "gimbal_lock" flag
// `orbit rotation` prints; it must be a boolean and is informational (the angles alone define
// the rotation).
//
// Every error is an InputError whose message starts with the JSON path of the offending value
// (`meshes[2].orientation.euler.seq: ...`), read with the checked readers of json_read.hpp.

#include <string>

#include <nlohmann/json.hpp>

#include "math/types.hpp"
#include "scene/scene.hpp"

namespace orbit::scene {

/// Largest angle (radians) by which two forms given in one rotation object may differ.
/// `orbit rotation` prints every form to round-trip precision (they agree to ~1e-15), so 1e-6
/// accepts any paste and still catches a form edited by hand while the others were not.
inline constexpr double kFormAgreementTolerance = 1e-6;

/// The unit quaternion that the rotation object `j` names, in any of the forms above (several
/// at once when they agree). `jsonPath` is where `j` sits in the document, for messages.
/// Throws InputError naming the path and what is wrong: not an object, no form, an unknown key,
/// a wrong type or count, a non-finite number, a zero quaternion or axis, a matrix that is not a
/// rotation, an unknown Euler sequence (path `<jsonPath>.euler.seq`), forms that disagree.
math::Quat parseRotation(const nlohmann::json& j, const std::string& jsonPath);

/// A camera or fly-through key orientation: any rotation object accepted by parseRotation(), or
/// {"look_at": [x, y, z]}, a point to look at (a LookAtPoint). look_at stands alone: combined
/// with a rotation form it is an error.
KeyOrientation parseKeyOrientation(const nlohmann::json& j, const std::string& jsonPath);

}  // namespace orbit::scene
