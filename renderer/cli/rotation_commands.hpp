#pragma once
// `orbit rotation` and `orbit slerp`: their options as typed, and pure functions from parsed
// options to the JSON text they print, so tests can call them without a process. Neither
// touches Vulkan.

#include <optional>
#include <string>
#include <vector>

#include "math/euler.hpp"
#include "math/interpolation.hpp"
#include "math/types.hpp"

namespace orbit::cli {

struct RotationArgs {
  std::string spec;
  std::string to;
};

struct SlerpArgs {
  std::vector<std::string> specs;
  std::string t;
  bool longWay = false;
};

/// The JSON object of docs/design.md for rotation q: quat_wxyz (w >= 0), matrix (row by row),
/// axis_angle (degrees), rotvec (radians) and, when a sequence is given, euler (degrees).
std::string rotationReport(const math::Quat& q, const std::optional<math::EulerSequence>& euler);

/// {"quat_wxyz": [...]} for slerp(a, b, t) on the given path, canonical (w >= 0).
std::string slerpReport(const math::Quat& a, const math::Quat& b, double t, math::Path path);

/// Parses the argument of `--to`: "euler:SEQ". Throws InputError otherwise.
math::EulerSequence parseTarget(const std::string& to);

/// `orbit rotation SPEC [--to SEQ]` and `orbit slerp SPEC SPEC --t T`: print their reports.
void runRotation(const RotationArgs& args);
void runSlerp(const SlerpArgs& args);

}  // namespace orbit::cli
