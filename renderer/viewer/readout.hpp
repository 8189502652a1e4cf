#pragma once
// The viewer's on-screen readout as plain text lines (overlay.cpp draws them): the camera's
// orientation C as a quaternion, as axis/angle and as Euler angles in the chosen sequence, with
// a plain warning when the middle angle is within kGimbalWarningDeg of gimbal lock (±90° for
// Tait-Bryan sequences, 0° or 180° for proper Euler ones), the mode and the frame time.

#include <string>
#include <vector>

#include "math/euler.hpp"
#include "math/types.hpp"

namespace orbit::viewer {

inline constexpr double kGimbalWarningDeg = 5.0;

struct ReadoutState {
  math::Quat orientation{1.0, 0.0, 0.0, 0.0};  ///< C
  math::EulerSequence sequence;
  bool turntable = false;
  bool playing = false;
  double frameMs = 0.0;
  std::string shown = "lit";  ///< what the picture shows (V): viewer_input.hpp's shownName
  std::string quality;          ///< how the frame was drawn, e.g. "4 samples", "1 sample at 75 % size while moving"
  std::vector<std::string> extra;  ///< lines a mode adds at the end (orbit view --align's registration)
};

/// True when the middle Euler angle of `orientation` in `sequence` is within `marginDeg` of
/// its singular value.
bool nearGimbalLock(const math::Quat& orientation, const math::EulerSequence& sequence, double marginDeg);

std::vector<std::string> readoutLines(const ReadoutState& state);

}  // namespace orbit::viewer
