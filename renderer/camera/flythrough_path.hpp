#pragma once
// Keyframed camera paths. Each key has a time, a position and a camera-to-world orientation C
// (docs/design.md's camera convention); between keys:
//   - orientation by slerp (constant angular velocity within each segment), squad (continuous
//     angular velocity through the keys: C1) or naive Euler-angle lerp in a named sequence (kept
//     for comparison; its path depends on the sequence, as the course notes show);
//   - position by centripetal Catmull-Rom (alpha = 1/2: no cusps or self-intersections within a
//     segment; the end segments use mirrored phantom points) or linearly.
// Time within a segment is uniform: u = (t - t_i) / (t_{i+1} - t_i). Squad's control points
// are Shoemake's when the keys are evenly spaced in time; for uneven spacing each key gets an
// incoming and an outgoing control point so that the angular velocity (per second, not per
// segment) is still continuous at the key, with the velocity at key i taken as the whole turn
// from key i-1 to key i+1 over their time apart (Catmull-Rom's choice); the first and last key
// are their own control points. Very uneven spacing still makes squad swing wide in the long
// segment: it keeps the velocity the short segment needs.
//
// Hemispheres: q and -q are one rotation, but slerp and squad follow the arc between the
// quaternions as stored, so every key is stored on the hemisphere of the one before it (the
// short way). A key with longWay set is put on the opposite hemisphere instead, so the segment
// that ends at it turns the long way round (through more than 180°); under squad that segment is
// slerped (squad's inner arc cannot follow such a turn), so the velocity is continuous only at
// the other keys. Euler lerp works on angles and ignores longWay.

#include <span>
#include <string>
#include <vector>

#include "camera/camera_geometry.hpp"
#include "math/euler.hpp"
#include "math/types.hpp"

namespace orbit::camera {

enum class OrientationInterp { Slerp, Squad, EulerLerp };

struct OrientationMethod {
  OrientationInterp kind = OrientationInterp::Slerp;
  math::EulerSequence sequence;  ///< for EulerLerp

  /// "slerp", "squad" or "euler:SEQ" (SEQ one of the 24 sequences); throws InputError otherwise.
  static OrientationMethod parse(const std::string& text);
};

enum class PositionInterp { Linear, CatmullRom };

/// "linear" or "catmull-rom"; throws InputError otherwise.
PositionInterp parsePositionInterp(const std::string& text);

struct Keyframe {
  double time = 0.0;  ///< seconds, strictly increasing along the path
  math::Vec3 position{0.0, 0.0, 0.0};
  math::Quat orientation{1.0, 0.0, 0.0, 0.0};  ///< C; normalized by the path
  bool longWay = false;                        ///< the segment ending at this key turns the long way
};

class FlythroughPath {
 public:
  /// Throws InputError, naming the key, for fewer than two keys, times that do not increase,
  /// non-finite positions, or non-finite or zero orientations.
  FlythroughPath(std::vector<Keyframe> keys, OrientationMethod orientation = {},
                 PositionInterp position = PositionInterp::CatmullRom);

  double startTime() const { return keys_.front().time; }
  double endTime() const { return keys_.back().time; }
  /// The keys as used: normalized, each on its chosen hemisphere relative to the one before.
  std::span<const Keyframe> keys() const { return keys_; }

  /// The camera at time t, clamped to [startTime, endTime]; exactly a key at its time.
  Pose at(double t) const;
  math::Quat orientationAt(double t) const { return at(t).orientation; }

 private:
  std::size_t segmentAt(double t) const;
  math::Vec3 positionIn(std::size_t segment, double u) const;
  math::Quat orientationIn(std::size_t segment, double u) const;

  std::vector<Keyframe> keys_;
  OrientationMethod orientation_;
  PositionInterp position_;
  std::vector<math::Quat> squadIn_, squadOut_;  ///< per key (squad only)
};

}  // namespace orbit::camera
