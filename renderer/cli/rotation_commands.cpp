#include "cli/rotation_commands.hpp"

#include "base/error.hpp"
#include "base/number_text.hpp"
#include "cli/json_output.hpp"
#include "math/axis_angle.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "render/rotation_spec.hpp"

namespace orbit::cli {
namespace {

Json vec3(const math::Vec3& v) { return Json::array({v.x + 0.0, v.y + 0.0, v.z + 0.0}); }

Json quatJson(const math::Quat& q) {
  const math::Quat c = math::canonical(q);
  return Json::array({c.w, c.x, c.y, c.z});
}

}  // namespace

std::string rotationReport(const math::Quat& quat, const std::optional<math::EulerSequence>& euler) {
  using namespace orbit::math;
  const Quat q = canonical(normalize(quat));
  Json out;
  out["quat_wxyz"] = quatJson(q);
  Json rows = Json::array();
  for (const auto& row : rowsOf(toMat3(q))) rows.push_back(Json::array({row[0] + 0.0, row[1] + 0.0, row[2] + 0.0}));
  out["matrix"] = rows;
  const AxisAngle aa = toAxisAngle(q);
  out["axis_angle"] = Json{{"axis", vec3(aa.axis)}, {"angle_deg", degrees(aa.angle)}};
  out["rotvec"] = vec3(toRotationVector(q).v);
  if (euler) {
    const EulerAngles e = toEuler(q, *euler);
    out["euler"] =
        Json{{"seq", e.seq.name()},
             {"angles_deg",
              Json::array({degrees(e.angles[0]) + 0.0, degrees(e.angles[1]) + 0.0, degrees(e.angles[2]) + 0.0})},
             {"gimbal_lock", e.gimbalLock}};
  }
  return formatJson(out);
}

std::string slerpReport(const math::Quat& a, const math::Quat& b, double t, math::Path path) {
  Json out;
  out["quat_wxyz"] = quatJson(math::slerp(a, b, t, path));
  return formatJson(out);
}

math::EulerSequence parseTarget(const std::string& to) {
  const std::string prefix = "euler:";
  if (to.rfind(prefix, 0) != 0) throw InputError("--to '" + to + "': expected euler:SEQ, e.g. euler:xyz or euler:ZYX");
  return math::EulerSequence::parse(to.substr(prefix.size()));
}

void runRotation(const RotationArgs& args) {
  const math::Quat q = render::parseRotationSpec(args.spec);
  std::optional<math::EulerSequence> seq;
  if (!args.to.empty()) {
    try {
      seq = parseTarget(args.to);
    } catch (const InputError& e) {
      throw InputError(std::string("bad --to: ") + e.what());
    }
  }
  emit(rotationReport(q, seq));
}

void runSlerp(const SlerpArgs& args) {
  const math::Quat a = render::parseRotationSpec(args.specs.at(0));
  const math::Quat b = render::parseRotationSpec(args.specs.at(1));
  const double t = base::parseNumber(args.t, "--t");
  emit(slerpReport(a, b, t, args.longWay ? math::Path::Long : math::Path::Short));
}

}  // namespace orbit::cli
