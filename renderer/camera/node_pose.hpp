#pragma once
// A camera placed by a scene node (a glTF camera node): its pose from the node's world matrix.
// Such cameras look down -Z with +Y up in their node's space, as Orbit's cameras do, so the
// matrix's rotation is the camera-to-world rotation C; a scale does not turn a camera and is
// left out.

#include <string>

#include "camera/camera_geometry.hpp"
#include "math/types.hpp"

namespace orbit::camera {

/// The pose of the camera whose node has world matrix `world`: its position, and the rotation of
/// the matrix's columns made unit length. Throws InputError "WHAT: the camera's matrix ..." for a
/// matrix that is singular, mirrors, or shears (a non-uniform scale above a turned camera).
Pose nodeCameraPose(const math::Mat4& world, const std::string& what);

}  // namespace orbit::camera
