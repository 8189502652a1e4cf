#include "render/rotation_spec.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "math/axis_angle.hpp"
#include "math/euler.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"

namespace orbit::render {
namespace {

using base::parseNumber;
using base::quoted;

std::vector<double> parseList(std::string_view text, std::size_t expected, std::string_view form,
                              std::string_view layout) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view field = text.substr(start, comma == std::string_view::npos ? comma : comma - start);
    values.push_back(parseNumber(field, "number " + std::to_string(values.size() + 1)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (values.size() != expected)
    throw InputError(std::string(form) + " needs " + std::to_string(expected) + " numbers (" + std::string(layout) +
                     "), got " + std::to_string(values.size()));
  return values;
}

math::Quat parseBody(std::string_view kind, std::string_view body) {
  using namespace orbit::math;
  if (kind == "quat") {
    const auto v = parseList(body, 4, "quat", "w,x,y,z");
    const Quat q(v[0], v[1], v[2], v[3]);
    if (norm(q) == 0.0) throw InputError("quaternion is zero: it names no rotation");
    return normalize(q);
  }
  if (kind == "matrix") {
    const auto v = parseList(body, 9, "matrix", "r00,r01,r02,r10,r11,r12,r20,r21,r22, row by row");
    return toQuat(mat3FromRows({{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, {v[6], v[7], v[8]}}}));
  }
  if (kind == "axis-angle") {
    const auto v = parseList(body, 4, "axis-angle", "x,y,z,DEG");
    return toQuat(AxisAngle{Vec3(v[0], v[1], v[2]), radians(v[3])});
  }
  if (kind == "rotvec") {
    const auto v = parseList(body, 3, "rotvec", "x,y,z in radians");
    return toQuat(RotationVector{Vec3(v[0], v[1], v[2])});
  }
  if (kind == "euler") {
    const std::size_t colon = body.find(':');
    if (colon == std::string_view::npos)
      throw InputError("euler needs a sequence and three angles, as euler:SEQ:A,B,C");
    const EulerSequence seq = EulerSequence::parse(body.substr(0, colon));
    const auto v = parseList(body.substr(colon + 1), 3, "euler", "A,B,C in degrees");
    return normalize(toQuat(EulerAngles{seq, {radians(v[0]), radians(v[1]), radians(v[2])}, false}));
  }
  throw InputError("unknown form '" + std::string(kind) + "': expected quat:, matrix:, axis-angle:, rotvec: or euler:");
}

}  // namespace

math::Quat parseRotationSpec(std::string_view spec) {
  try {
    const std::size_t colon = spec.find(':');
    if (colon == std::string_view::npos)
      throw InputError("expected FORM:NUMBERS with FORM one of quat, matrix, axis-angle, rotvec, euler");
    return parseBody(spec.substr(0, colon), spec.substr(colon + 1));
  } catch (const InputError& e) {
    throw InputError("bad rotation SPEC " + quoted(spec) + ": " + e.what());
  }
}

}  // namespace orbit::render
