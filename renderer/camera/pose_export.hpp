#pragma once
// Camera poses for reconstruction tools, from this project's convention (docs/design.md: C is the
// camera-to-world rotation, the camera looks down its -Z with +Y up, "OpenGL axes") into:
//   - COLMAP's text model: cameras.txt with one PINHOLE camera (fx fy cx cy in pixels, COLMAP's
//     pixel coordinates: (0, 0) is the top-left corner of the image, so the image centre is
//     (w/2, h/2)); images.txt with, per image, the world-to-camera rotation as a quaternion
//     QW QX QY QZ and the translation TX TY TZ, camera axes X right, Y down, Z forward:
//         R = F · Cᵀ,  t = -R · eye,  F = diag(1, -1, -1)  (OpenGL camera axes to COLMAP's);
//     and an empty points3D.txt.
//   - NeRF's transforms.json: camera_angle_x (horizontal field of view, radians), fl_x, fl_y,
//     cx, cy, w, h, and per frame file_path and transform_matrix, the camera-to-world 4x4
//     [C | eye] in OpenGL camera axes, written row by row. So
//         transform_matrix = inverse([R | t]) · diag(1, -1, -1, 1).
// Numbers are written in the shortest form that reads back as the same double.

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "camera/camera_geometry.hpp"
#include "math/types.hpp"

namespace orbit::camera {

/// A pinhole camera in pixels.
struct Intrinsics {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  double fx = 0.0, fy = 0.0;  ///< focal lengths in pixels (equal: square pixels)
  double cx = 0.0, cy = 0.0;  ///< principal point (the image centre)
};

/// The intrinsics of docs/design.md's camera: vertical field of view fovY (radians), square pixels,
/// principal point at the image centre: fy = (h / 2) / tan(fovY / 2) = fx, c = (w/2, h/2).
Intrinsics pinholeIntrinsics(std::uint32_t width, std::uint32_t height, double fovY);

/// World-to-camera in COLMAP's camera axes.
struct ColmapPose {
  math::Quat rotation{1.0, 0.0, 0.0, 0.0};  ///< R as a unit quaternion, w >= 0
  math::Vec3 translation{0.0, 0.0, 0.0};    ///< t
};
ColmapPose colmapPose(const Pose& pose);

/// NeRF's camera-to-world matrix [C | eye] (OpenGL camera axes).
math::Mat4 nerfTransform(const Pose& pose);

/// A rendered frame: the image's file name (relative to the output directory) and its camera.
struct PosedImage {
  std::string fileName;
  Pose pose;
  std::string depthFile;  ///< transforms.json's depth_file_path, when not empty
  std::string maskFile;   ///< transforms.json's mask_path, when not empty
};

/// cameras.txt: camera 1, PINHOLE, with the given intrinsics.
std::string colmapCamerasText(const Intrinsics& intrinsics);
/// images.txt: image i + 1 for images[i], all seen by camera 1, each followed by the empty line
/// COLMAP expects for its (absent) 2D points; file names are relative to the images folder
/// (the output directory, colmap/..).
std::string colmapImagesText(std::span<const PosedImage> images);
/// points3D.txt: the header only.
std::string colmapPointsText();
/// transforms.json, with file paths relative to the file itself; with `depthUnitScale`, its
/// depth_unit_scale_factor (scene units per stored depth unit, nerfstudio's name).
std::string nerfTransformsJson(const Intrinsics& intrinsics, std::span<const PosedImage> images,
                               std::optional<double> depthUnitScale = std::nullopt);

}  // namespace orbit::camera
