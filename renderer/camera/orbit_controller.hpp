#pragma once
// An orbit camera as plain data and abstract input, in the manner of Filament's camutils: pixel
// coordinates, scroll amounts and pixel offsets go in; a Pose (camera_geometry.hpp) or a
// Bookmark comes out. No window, no Vulkan.
//
// Conventions (docs/design.md, binding): the camera-to-world rotation C looks along C·(0,0,-1) with
// C·(0,1,0) up and sits at target + C·(0, 0, distance). Two modes:
//   - Free: the arcball (arcball.hpp). A drag turns the model on screen by q in view space, so
//     the camera orbits the target by q*: C' = C0 · q*, C0 the orientation at the press. The
//     result is renormalized after every drag, so any number of drags keeps C unit.
//   - Turntable: yaw about the world up axis and pitch about the camera's horizontal axis,
//     C = U · Ry(yaw) · Rx(-pitch) (U: +Y onto up, as orbitOrientation()); pitch is clamped to
//     ±maxPitch, short of the poles, so the camera never goes over the top, flips or rolls.
//     Dragging right by the viewport's shorter side turns the model 180° to the right (yaw
//     falls); dragging down by it tips the model's top 180° toward the viewer (pitch rises).
// Zoom multiplies the distance by exp(-zoomRate · amount): proportional to the distance, so it
// approaches the target but never reaches or passes it. Pan moves the target in the view
// plane so that the point at the target follows the cursor.

#include <optional>
#include <vector>

#include "camera/arcball.hpp"
#include "camera/camera_geometry.hpp"
#include "math/types.hpp"

namespace orbit::camera {

/// A view as a value: where the camera looks, from how far, and which way it faces.
struct Bookmark {
  math::Vec3 target{0.0, 0.0, 0.0};
  double distance = 1.0;                       ///< > 0
  math::Quat orientation{1.0, 0.0, 0.0, 0.0};  ///< C, unit
};

/// The camera pose a bookmark describes: orbitPose(target, distance, orientation).
Pose pose(const Bookmark& bookmark);

/// The view a fraction t of the way from a to b (t = 0: a, t = 1: b): orientation by slerp the
/// short way, target linearly, distance geometrically (log-distance linearly, so a fly-to at
/// constant t-speed zooms at a constant rate); exactly a at t = 0 and b at t = 1. Pure: the
/// basis of smooth "fly to" transitions.
Bookmark interpolate(const Bookmark& a, const Bookmark& b, double t);

enum class OrbitMode { Free, Turntable };

/// Which axes constrain a free (arcball) drag.
enum class ConstraintAxes {
  None,    ///< a free drag
  Camera,  ///< the camera's own x, y, z
  World,   ///< the world's x, y, z
  Object,  ///< the axes of an object with the orientation given to setObjectOrientation()
};

struct OrbitSettings {
  double fovY = 0.7853981633974483;      ///< vertical field of view, radians (for pan and frame-all)
  math::Vec3 up{0.0, 1.0, 0.0};          ///< world up, unit (turntable yaw axis)
  double maxPitch = 1.5533430342749532;  ///< turntable pitch limit, radians (89°), < π/2
  double zoomRate = 0.1;                 ///< distance factor exp(-zoomRate) per scroll unit
  /// Zoom stops here (> 0): a viewer sets these from the scene's size, so that zooming back out
  /// from a runaway zoom takes a few notches, not thousands.
  double minDistance = 1e-6;
  double maxDistance = 1e9;
};

class OrbitController {
 public:
  OrbitController(const Viewport& viewport, const Bookmark& start, const OrbitSettings& settings = {});

  void setViewport(const Viewport& viewport);
  /// Switching to turntable keeps the view direction and drops any roll (and clamps pitch).
  void setMode(OrbitMode mode);
  OrbitMode mode() const { return mode_; }
  void setConstraint(ConstraintAxes axes) { constraint_ = axes; }
  void setObjectOrientation(const math::Quat& orientation) { object_ = orientation; }

  /// Rotation drag (arcball or turntable, by mode), in pixels.
  void grabBegin(double x, double y);
  void grabUpdate(double x, double y);
  void grabEnd();
  bool grabbing() const { return grab_.has_value(); }

  /// Moves the view by (dx, dy) pixels in the view plane: the scene follows the cursor.
  void pan(double dx, double dy);
  /// Zooms in for amount > 0, out for amount < 0 (a scroll wheel's notches), within
  /// [minDistance, maxDistance].
  void scroll(double amount);
  /// Looks at the centre of a sphere from the distance that fits it in the view (fitDistance);
  /// a radius <= 0 (an empty scene) is taken as 1.
  void frameAll(const math::Vec3& center, double radius);

  Bookmark bookmark() const { return view_; }
  /// Jumps to a view (ends any drag); in turntable mode its roll is dropped.
  void jumpTo(const Bookmark& view);
  Pose pose() const { return camera::pose(view_); }
  /// Turntable angles of the current view (meaningful in either mode), radians.
  double yaw() const { return yaw_; }
  double pitch() const { return pitch_; }

 private:
  struct Grab {
    double x = 0.0, y = 0.0;
    math::Quat orientation;  ///< C at the press
    double yaw = 0.0, pitch = 0.0;
  };
  std::vector<math::Vec3> constraintAxesInView(const math::Quat& orientation) const;
  void syncTurntableAngles();
  void applyTurntable();

  Viewport viewport_;
  OrbitSettings settings_;
  Bookmark view_;
  OrbitMode mode_ = OrbitMode::Free;
  ConstraintAxes constraint_ = ConstraintAxes::None;
  math::Quat object_{1.0, 0.0, 0.0, 0.0};
  Arcball arcball_;
  std::optional<Grab> grab_;
  double yaw_ = 0.0;
  double pitch_ = 0.0;
};

/// The turntable angles (yaw, pitch) of an orientation C about world `up`: the camera direction
/// U⁻¹·C·(0,0,1) = (sin yaw cos pitch, sin pitch, cos yaw cos pitch); at the poles, where that
/// leaves yaw open, yaw comes from the camera's up vector instead. Roll is ignored.
struct TurntableAngles {
  double yaw = 0.0;
  double pitch = 0.0;
};
TurntableAngles turntableAngles(const math::Quat& orientation, const math::Vec3& up);

}  // namespace orbit::camera
