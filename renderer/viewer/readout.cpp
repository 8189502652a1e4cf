#include "viewer/readout.hpp"

#include <cmath>
#include <cstdio>

#include "math/axis_angle.hpp"
#include "math/quaternion.hpp"

namespace orbit::viewer {
namespace {

std::string format(const char* f, double a, double b, double c, double d = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, f, a, b, c, d);
  return text;
}

double degrees(double r) { return r * 180.0 / math::kPi; }

}  // namespace

bool nearGimbalLock(const math::Quat& orientation, const math::EulerSequence& sequence, double marginDeg) {
  const double middle = degrees(math::toEuler(orientation, sequence).angles[1]);
  if (sequence.isProperEuler()) return middle < marginDeg || middle > 180.0 - marginDeg;
  return std::abs(middle) > 90.0 - marginDeg;
}

std::vector<std::string> readoutLines(const ReadoutState& s) {
  const math::Quat q = math::canonical(math::normalize(s.orientation));
  const math::AxisAngle aa = math::toAxisAngle(q);
  const math::EulerAngles e = math::toEuler(q, s.sequence);
  std::vector<std::string> lines;
  lines.push_back("camera orientation C (camera to world)");
  lines.push_back(format("quat w x y z   %+.4f %+.4f %+.4f %+.4f", q.w, q.x, q.y, q.z));
  lines.push_back(
      format("axis/angle     [%+.3f %+.3f %+.3f] %.2f deg", aa.axis.x, aa.axis.y, aa.axis.z, degrees(aa.angle)));
  lines.push_back(
      "euler " + s.sequence.name() +
      format("      %+.2f %+.2f %+.2f deg", degrees(e.angles[0]), degrees(e.angles[1]), degrees(e.angles[2])));
  if (nearGimbalLock(q, s.sequence, kGimbalWarningDeg))
    lines.push_back("gimbal lock near: in " + s.sequence.name() +
                    " the first and third axes almost line up, so those two angles are ill-defined");
  lines.push_back(std::string(s.turntable ? "turntable" : "arcball") + (s.playing ? ", playing" : ""));
  if (s.shown != "lit") lines.push_back("showing " + s.shown + " (V: next)");
  lines.push_back(format("frame %.1f ms (%.0f frames/s)", s.frameMs, s.frameMs > 0.0 ? 1000.0 / s.frameMs : 0.0, 0.0));
  if (!s.quality.empty()) lines.push_back("drawn with " + s.quality);
  lines.insert(lines.end(), s.extra.begin(), s.extra.end());
  return lines;
}

}  // namespace orbit::viewer
