#include "camera/pose_export.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "math/matrix.hpp"
#include "math/quaternion.hpp"

namespace orbit::camera {
namespace {

/// The shortest decimal text that reads back as the same double (-0 written as 0).
std::string number(double v) {
  v += 0.0;  // -0 becomes 0: a file a person reads should not say "-0"
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

/// OpenGL camera axes (x right, y up, z back) to COLMAP's (x right, y down, z forward).
const math::Mat3 kFlipYZ{1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0};

}  // namespace

Intrinsics pinholeIntrinsics(std::uint32_t width, std::uint32_t height, double fovY) {
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fy = (double(height) / 2.0) / std::tan(fovY / 2.0);
  k.fx = k.fy;
  k.cx = double(width) / 2.0;
  k.cy = double(height) / 2.0;
  return k;
}

ColmapPose colmapPose(const Pose& pose) {
  const math::Mat3 c = math::toMat3(math::normalize(pose.orientation));
  const math::Mat3 r = kFlipYZ * glm::transpose(c);
  ColmapPose out;
  out.rotation = math::canonical(math::toQuat(r));
  out.translation = -(r * pose.position);
  return out;
}

math::Mat4 nerfTransform(const Pose& pose) {
  math::Mat4 m(math::toMat3(math::normalize(pose.orientation)));
  m[3] = math::Vec4(pose.position, 1.0);
  return m;
}

std::string colmapCamerasText(const Intrinsics& k) {
  return "# Camera list with one line of data per camera:\n"
         "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
         "# Number of cameras: 1\n"
         "1 PINHOLE " +
         std::to_string(k.width) + " " + std::to_string(k.height) + " " + number(k.fx) + " " + number(k.fy) + " " +
         number(k.cx) + " " + number(k.cy) + "\n";
}

std::string colmapImagesText(std::span<const PosedImage> images) {
  std::string text =
      "# Image list with two lines of data per image:\n"
      "#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
      "#   POINTS2D[] as (X, Y, POINT3D_ID)\n"
      "# Number of images: " +
      std::to_string(images.size()) + ", mean observations per image: 0\n";
  for (std::size_t i = 0; i < images.size(); ++i) {
    const ColmapPose p = colmapPose(images[i].pose);
    text += std::to_string(i + 1);
    for (double v :
         {p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z, p.translation.x, p.translation.y, p.translation.z})
      text += " " + number(v);
    text += " 1 " + images[i].fileName + "\n\n";
  }
  return text;
}

std::string colmapPointsText() {
  return "# 3D point list with one line of data per point:\n"
         "#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
         "# Number of points: 0, mean track length: 0\n";
}

std::string nerfTransformsJson(const Intrinsics& k, std::span<const PosedImage> images,
                               std::optional<double> depthUnitScale) {
  nlohmann::ordered_json j;
  j["camera_angle_x"] = 2.0 * std::atan(double(k.width) / (2.0 * k.fx));
  j["fl_x"] = k.fx;
  j["fl_y"] = k.fy;
  j["cx"] = k.cx;
  j["cy"] = k.cy;
  j["w"] = k.width;
  j["h"] = k.height;
  if (depthUnitScale) j["depth_unit_scale_factor"] = *depthUnitScale;
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const PosedImage& image : images) {
    const math::Mat4 m = nerfTransform(image.pose);
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    // GLM is m[column][row]; + 0.0 turns -0 into 0, as number() does for COLMAP's files.
    for (int r = 0; r < 4; ++r) rows.push_back({m[0][r] + 0.0, m[1][r] + 0.0, m[2][r] + 0.0, m[3][r] + 0.0});
    nlohmann::ordered_json frame{{"file_path", image.fileName}, {"transform_matrix", rows}};
    if (!image.depthFile.empty()) frame["depth_file_path"] = image.depthFile;
    if (!image.maskFile.empty()) frame["mask_path"] = image.maskFile;
    frames.push_back(std::move(frame));
  }
  j["frames"] = frames;
  return j.dump(2) + "\n";
}

}  // namespace orbit::camera
