#include "scene/rotation_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "scene/json_read.hpp"

namespace orbit::scene {
namespace {

using nlohmann::json;

/// Runs a math-library conversion and puts the JSON path in front of its message.
template <class F>
math::Quat atPath(const std::string& path, F&& convert) {
  try {
    return convert();
  } catch (const InputError& e) {
    failAt(path, e.what());
  }
}

math::Quat quatForm(const json& j, const std::string& path) {
  const auto v = readNumbers(j, path, 4);
  const math::Quat q(v[0], v[1], v[2], v[3]);
  if (math::norm(q) == 0.0) failAt(path, "quaternion is zero: it names no rotation");
  return math::normalize(q);
}

math::Quat matrixForm(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3)
    failAt(path, "must be an array of 3 rows of 3 numbers, row by row, got " + describeJson(j));
  std::array<std::array<double, 3>, 3> rows{};
  for (std::size_t r = 0; r < 3; ++r) {
    const auto row = readNumbers(j[r], jsonIndex(path, r), 3);
    for (std::size_t c = 0; c < 3; ++c) rows[r][c] = row[c];
  }
  return atPath(path, [&] { return math::toQuat(math::mat3FromRows(rows)); });
}

math::Quat axisAngleForm(const json& j, const std::string& path) {
  requireObject(j, path, {"axis", "angle_deg"});
  if (!j.contains("axis")) failAt(jsonChild(path, "axis"), "missing (an array of 3 numbers)");
  if (!j.contains("angle_deg")) failAt(jsonChild(path, "angle_deg"), "missing (a number, degrees)");
  const math::Vec3 axis = readVec3(j.at("axis"), jsonChild(path, "axis"));
  const double angle = readNumber(j.at("angle_deg"), jsonChild(path, "angle_deg"));
  if (axis == math::Vec3(0.0) && angle != 0.0)
    failAt(jsonChild(path, "axis"),
           "is zero but angle_deg is " + describeJson(j.at("angle_deg")) + ": a rotation needs an axis");
  return atPath(path, [&] { return math::toQuat(math::AxisAngle{axis, math::radians(angle)}); });
}

math::Quat rotvecForm(const json& j, const std::string& path) {
  const math::Vec3 v = readVec3(j, path);
  return atPath(path, [&] { return math::toQuat(math::RotationVector{v}); });
}

math::Quat eulerForm(const json& j, const std::string& path) {
  requireObject(j, path, {"seq", "angles_deg", "gimbal_lock"});
  const std::string seqPath = jsonChild(path, "seq");
  const std::string anglesPath = jsonChild(path, "angles_deg");
  if (!j.contains("seq")) failAt(seqPath, "missing (one of the 24 sequences, e.g. \"XYZ\" or \"zyx\")");
  if (!j.contains("angles_deg")) failAt(anglesPath, "missing (an array of 3 numbers, degrees)");
  const std::string name = readString(j.at("seq"), seqPath);
  math::EulerSequence seq;
  try {
    seq = math::EulerSequence::parse(name);
  } catch (const InputError& e) {
    failAt(seqPath, e.what());
  }
  const auto a = readNumbers(j.at("angles_deg"), anglesPath, 3);
  if (j.contains("gimbal_lock") && !j.at("gimbal_lock").is_boolean())
    failAt(jsonChild(path, "gimbal_lock"), "must be true or false, got " + describeJson(j.at("gimbal_lock")));
  const math::EulerAngles e{seq, {math::radians(a[0]), math::radians(a[1]), math::radians(a[2])}, false};
  return atPath(path, [&] { return math::normalize(math::toQuat(e)); });
}

std::string degreesText(double radians) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%.3g", math::degrees(radians));
  return buf.data();
}

struct Form {
  std::string_view key;
  math::Quat (*parse)(const json&, const std::string&);
};

// The order in which forms take precedence when several are given (see the header).
constexpr std::array<Form, 5> kForms{{{"quat_wxyz", quatForm},
                                      {"matrix", matrixForm},
                                      {"axis_angle", axisAngleForm},
                                      {"rotvec", rotvecForm},
                                      {"euler", eulerForm}}};

/// The rotation of every form present in j (j already checked for unknown keys), the first
/// form's value, with the agreement of the others checked.
math::Quat parseForms(const json& j, const std::string& path) {
  std::optional<math::Quat> first;
  std::string_view firstKey;
  for (const Form& form : kForms) {
    if (!j.contains(form.key)) continue;
    const math::Quat q = form.parse(j.at(form.key), jsonChild(path, form.key));
    if (!first) {
      first = q;
      firstKey = form.key;
      continue;
    }
    const double apart = math::angleBetween(*first, q);
    if (!(apart <= kFormAgreementTolerance))
      failAt(jsonChild(path, form.key), "names a different rotation than " + std::string(firstKey) + " (" +
                                            degreesText(apart) + " degrees apart); forms given together must agree");
  }
  return *first;
}

std::string formList() {
  std::string s;
  for (const Form& form : kForms) s += (s.empty() ? "" : ", ") + std::string(form.key);
  return s;
}

bool hasAnyForm(const json& j) {
  for (const Form& form : kForms)
    if (j.contains(form.key)) return true;
  return false;
}

}  // namespace

math::Quat parseRotation(const json& j, const std::string& jsonPath) {
  std::initializer_list<std::string_view> keys{"quat_wxyz", "matrix", "axis_angle", "rotvec", "euler"};
  if (j.is_object() && j.contains("look_at"))
    failAt(jsonChild(jsonPath, "look_at"), "not allowed here: this rotation must be one of " + formList());
  requireObject(j, jsonPath, keys);
  if (!hasAnyForm(j)) failAt(jsonPath, "empty rotation: give one of " + formList());
  return parseForms(j, jsonPath);
}

KeyOrientation parseKeyOrientation(const json& j, const std::string& jsonPath) {
  requireObject(j, jsonPath, {"quat_wxyz", "matrix", "axis_angle", "rotvec", "euler", "look_at"});
  if (j.contains("look_at")) {
    if (hasAnyForm(j)) failAt(jsonPath, "look_at cannot be combined with a rotation form; give one or the other");
    return LookAtPoint{readVec3(j.at("look_at"), jsonChild(jsonPath, "look_at"))};
  }
  if (!hasAnyForm(j)) failAt(jsonPath, "empty orientation: give look_at or one of " + formList());
  return parseForms(j, jsonPath);
}

}  // namespace orbit::scene
