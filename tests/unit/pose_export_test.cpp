// Pose export against pose_export.hpp and docs/design.md ("Conventions": exported poses): pinhole
// intrinsics, COLMAP's world-to-camera pose checked by projecting known points with COLMAP's
// own camera model (x right, y down, z forward, (0, 0) the top-left corner), NeRF's
// camera-to-world matrix, and the text files read back with simple parsers of their own.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "camera/camera_geometry.hpp"
#include "camera/pose_export.hpp"
#include "math/matrix.hpp"
#include "math/quaternion.hpp"
#include "math/types.hpp"
#include "rotation_testing.hpp"

namespace orbit::camera {
namespace pose_export_test {

using math::Mat3;
using math::Mat4;
using math::Quat;
using math::Vec3;

constexpr double kTol = 1e-12;

/// The rotation matrix of a unit quaternion (w, x, y, z), the textbook column-vector formula
/// typed out here (COLMAP uses the same Hamilton convention), as rows.
Mat3 matrixOf(const Quat& q) {
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  return math::mat3FromRows({{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                              {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                              {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}});
}

/// Pixel (u, v) and depth of a world point in COLMAP's pinhole model: X = R p + t, then
/// u = fx X/Z + cx, v = fy Y/Z + cy.
Vec3 colmapProject(const ColmapPose& pose, const Intrinsics& k, const Vec3& world) {
  const Vec3 c = matrixOf(pose.rotation) * world + pose.translation;
  return {k.fx * c.x / c.z + k.cx, k.fy * c.y / c.z + k.cy, c.z};
}

Pose randomPose(orbit::testing::RandomRotations& rnd) {
  return Pose{rnd.quat(), {rnd.uniform(-10, 10), rnd.uniform(-10, 10), rnd.uniform(-10, 10)}};
}

std::vector<PosedImage> someImages() {
  orbit::testing::RandomRotations rnd(53u);
  std::vector<PosedImage> images;
  for (int i = 0; i < 5; ++i) images.push_back({"frame_000" + std::to_string(i) + ".png", randomPose(rnd), "", ""});
  // A plain orbit camera too, whose numbers are short.
  images.push_back({"front.png", orbitPose({0.0, 0.0, 0.0}, 5.0, orbitOrientation(0.0, 0.0)), "", ""});
  return images;
}

/// The lines of a text, without their line breaks; a final line break makes no empty line.
std::vector<std::string> linesOf(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

double toDouble(const std::string& s) {
  std::size_t used = 0;
  const double v = std::stod(s, &used);
  EXPECT_EQ(used, s.size()) << "'" << s << "'";
  return v;
}

// ---- Intrinsics and poses ----------------------------------------------------------------

TEST(PoseExport, PinholeIntrinsicsFromTheVerticalFieldOfView) {
  const Intrinsics k = pinholeIntrinsics(640, 480, math::radians(60.0));
  EXPECT_EQ(k.width, 640u);
  EXPECT_EQ(k.height, 480u);
  // (h/2) / tan 30° = 240·√3.
  EXPECT_NEAR(k.fy, 240.0 * std::sqrt(3.0), 1e-12);
  EXPECT_EQ(k.fx, k.fy);  // square pixels
  EXPECT_EQ(k.cx, 320.0);
  EXPECT_EQ(k.cy, 240.0);
  // 90°: the focal length is half the height.
  const Intrinsics q = pinholeIntrinsics(1000, 500, math::kPi / 2.0);
  EXPECT_NEAR(q.fy, 250.0, 1e-12);
  EXPECT_NEAR(q.fx, 250.0, 1e-12);
  EXPECT_EQ(q.cx, 500.0);
  EXPECT_EQ(q.cy, 250.0);
}

TEST(ColmapPose, FrontCameraSeesTheWorldTheRightWayUp) {
  // docs/design.md: from +Z looking at the origin with +Y up, world +X is in the right half of the
  // image and +Y in the top half. COLMAP's v grows downward, so "top" is v < cy.
  const Intrinsics k = pinholeIntrinsics(640, 480, math::radians(45.0));
  const ColmapPose p = colmapPose(orbitPose({0.0, 0.0, 0.0}, 5.0, orbitOrientation(0.0, 0.0)));
  const Vec3 origin = colmapProject(p, k, {0.0, 0.0, 0.0});
  EXPECT_NEAR(origin.x, k.cx, 1e-9);
  EXPECT_NEAR(origin.y, k.cy, 1e-9);
  EXPECT_NEAR(origin.z, 5.0, kTol);  // in front of the camera, 5 away
  const Vec3 x = colmapProject(p, k, {1.0, 0.0, 0.0});
  EXPECT_NEAR(x.x, k.cx + k.fx / 5.0, 1e-9);
  EXPECT_NEAR(x.y, k.cy, 1e-9);
  const Vec3 y = colmapProject(p, k, {0.0, 1.0, 0.0});
  EXPECT_NEAR(y.x, k.cx, 1e-9);
  EXPECT_NEAR(y.y, k.cy - k.fy / 5.0, 1e-9);
  // For this camera R = diag(1, -1, -1) (a half turn about x) and t = (0, 0, 5).
  EXPECT_LT(orbit::testing::rotationDiff(p.rotation, Quat(0.0, 1.0, 0.0, 0.0)), 1e-15);
  EXPECT_LT(orbit::testing::maxAbsDiff(p.translation, Vec3(0.0, 0.0, 5.0)), kTol);
}

TEST(ColmapPose, OrbitCamerasSeeTheirTargetAtTheImageCentre) {
  orbit::testing::RandomRotations rnd(59u);
  const Intrinsics k = pinholeIntrinsics(800, 600, math::radians(50.0));
  for (int i = 0; i < 500; ++i) {
    const Vec3 target{rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-5, 5)};
    const double d = rnd.uniform(0.5, 30.0);
    const Pose pose = orbitPose(target, d, rnd.quat());
    const ColmapPose p = colmapPose(pose);
    const Vec3 centre = colmapProject(p, k, target);
    ASSERT_NEAR(centre.x, k.cx, 1e-9);
    ASSERT_NEAR(centre.y, k.cy, 1e-9);
    ASSERT_NEAR(centre.z, d, 1e-9 * d);
    // The camera's right is to the right of the centre, its up above it.
    const Vec3 right = colmapProject(p, k, target + pose.right());
    const Vec3 up = colmapProject(p, k, target + pose.up());
    ASSERT_NEAR(right.x, k.cx + k.fx / d, 1e-9);
    ASSERT_NEAR(right.y, k.cy, 1e-9);
    ASSERT_NEAR(up.x, k.cx, 1e-9);
    ASSERT_NEAR(up.y, k.cy - k.fy / d, 1e-9);
  }
}

TEST(ColmapPose, IsAProperRotationThatTakesTheEyeToTheOrigin) {
  orbit::testing::RandomRotations rnd(61u);
  for (int i = 0; i < 1000; ++i) {
    const Pose pose = randomPose(rnd);
    const ColmapPose p = colmapPose(pose);
    ASSERT_NEAR(math::norm(p.rotation), 1.0, 1e-15);
    ASSERT_GE(p.rotation.w, 0.0);
    const Mat3 r = matrixOf(p.rotation);
    ASSERT_NEAR(glm::determinant(r), 1.0, 1e-12);
    ASSERT_LT(math::orthonormalityError(r), 1e-12);
    // The camera centre is the origin of camera space: R·eye + t = 0.
    ASSERT_LT(glm::length(r * pose.position + p.translation), 1e-12 * (1.0 + glm::length(pose.position)));
    // R = F·Cᵀ: camera-space z (COLMAP's forward) is the pose's forward.
    const Vec3 forwardInCamera = r * pose.forward();
    ASSERT_LT(orbit::testing::maxAbsDiff(forwardInCamera, Vec3(0.0, 0.0, 1.0)), 1e-12);
    ASSERT_LT(orbit::testing::maxAbsDiff(r * pose.up(), Vec3(0.0, -1.0, 0.0)), 1e-12);
  }
}

TEST(NerfTransform, IsTheInverseOfColmapsPoseWithOpenGlAxes) {
  orbit::testing::RandomRotations rnd(67u);
  const Mat4 flip(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Pose pose = randomPose(rnd);
    const ColmapPose p = colmapPose(pose);
    Mat4 worldToCamera(matrixOf(p.rotation));
    worldToCamera[3] = math::Vec4(p.translation, 1.0);
    const Mat4 expected = glm::inverse(worldToCamera) * flip;
    const Mat4 m = nerfTransform(pose);
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) ASSERT_NEAR(m[c][r], expected[c][r], 1e-12) << "row " << r << " column " << c;
    // Read directly: the columns are the camera's right, up, back and eye (OpenGL axes).
    ASSERT_LT(orbit::testing::maxAbsDiff(Vec3(m[0]), pose.right()), 4e-15);
    ASSERT_LT(orbit::testing::maxAbsDiff(Vec3(m[1]), pose.up()), 4e-15);
    ASSERT_LT(orbit::testing::maxAbsDiff(Vec3(m[2]), -pose.forward()), 4e-15);
    ASSERT_EQ(Vec3(m[3]), pose.position);
    ASSERT_EQ(m[0][3], 0.0);
    ASSERT_EQ(m[3][3], 1.0);
  }
}

// ---- Text files --------------------------------------------------------------------------

TEST(ColmapText, CamerasHaveOnePinholeLine) {
  const Intrinsics k = pinholeIntrinsics(1024, 768, math::radians(45.0));
  const std::vector<std::string> lines = linesOf(colmapCamerasText(k));
  std::vector<std::string> data;
  for (const std::string& line : lines)
    if (!line.empty() && line[0] != '#') data.push_back(line);
  ASSERT_EQ(data.size(), 1u);
  std::istringstream in(data[0]);
  std::string id, model, w, h, fx, fy, cx, cy, extra;
  in >> id >> model >> w >> h >> fx >> fy >> cx >> cy;
  EXPECT_FALSE(in >> extra) << "unexpected '" << extra << "'";
  EXPECT_EQ(id, "1");
  EXPECT_EQ(model, "PINHOLE");
  EXPECT_EQ(w, "1024");
  EXPECT_EQ(h, "768");
  // Shortest round-trip text: each number reads back as the very same double.
  EXPECT_EQ(toDouble(fx), k.fx);
  EXPECT_EQ(toDouble(fy), k.fy);
  EXPECT_EQ(toDouble(cx), 512.0);
  EXPECT_EQ(toDouble(cy), 384.0);
  EXPECT_EQ(cx, "512");
}

TEST(ColmapText, ImagesHaveTwoLinesEachAndRoundTrip) {
  const std::vector<PosedImage> images = someImages();
  const std::string text = colmapImagesText(images);
  const std::vector<std::string> lines = linesOf(text);
  std::size_t first = 0;
  while (first < lines.size() && !lines[first].empty() && lines[first][0] == '#') ++first;
  EXPECT_NE(text.find("# Number of images: " + std::to_string(images.size())), std::string::npos);
  // After the comments: a data line and an empty POINTS2D line per image, nothing more.
  ASSERT_EQ(lines.size() - first, 2 * images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    const std::string& data = lines[first + 2 * i];
    EXPECT_EQ(lines[first + 2 * i + 1], "") << "image " << i + 1;
    std::istringstream in(data);
    std::string id, camera, name, extra;
    std::string v[7];
    in >> id;
    for (std::string& s : v) in >> s;
    in >> camera >> name;
    EXPECT_FALSE(in >> extra);
    EXPECT_EQ(id, std::to_string(i + 1));
    EXPECT_EQ(camera, "1");
    EXPECT_EQ(name, images[i].fileName);
    const ColmapPose p = colmapPose(images[i].pose);
    const double expected[7] = {p.rotation.w,    p.rotation.x,    p.rotation.y,   p.rotation.z,
                                p.translation.x, p.translation.y, p.translation.z};
    for (int j = 0; j < 7; ++j) EXPECT_EQ(toDouble(v[j]), expected[j]) << "image " << i + 1 << " field " << j;
    // And they describe the pose: the quaternion read back is unit, with QW >= 0.
    const Quat q(toDouble(v[0]), toDouble(v[1]), toDouble(v[2]), toDouble(v[3]));
    EXPECT_NEAR(math::norm(q), 1.0, 1e-15);
    EXPECT_GE(q.w, 0.0);
  }
  // The front camera (last) is the half turn about x, (0, 1, 0, 0), with t = (0, 0, 5).
  EXPECT_EQ(lines.back(), "");
  const std::string& front = lines[lines.size() - 2];
  EXPECT_EQ(front.substr(0, 10), std::to_string(images.size()) + " 0 1 0 0 ") << front;
  EXPECT_EQ(front.substr(front.size() - 14), " 5 1 front.png") << front;
  // No images: the header alone.
  const std::vector<std::string> none = linesOf(colmapImagesText({}));
  for (const std::string& line : none) EXPECT_EQ(line.substr(0, 1), "#");
}

TEST(ColmapText, PointsFileIsTheHeaderOnly) {
  const std::vector<std::string> lines = linesOf(colmapPointsText());
  ASSERT_FALSE(lines.empty());
  for (const std::string& line : lines) EXPECT_EQ(line.substr(0, 1), "#") << line;
  EXPECT_NE(colmapPointsText().find("Number of points: 0"), std::string::npos);
}

TEST(NerfText, TransformsJsonRoundTrips) {
  const std::vector<PosedImage> images = someImages();
  const double fovY = math::radians(40.0);
  const Intrinsics k = pinholeIntrinsics(800, 600, fovY);
  const nlohmann::json j = nlohmann::json::parse(nerfTransformsJson(k, images));
  // The horizontal field of view, from the focal length and from the vertical one and aspect.
  const double angleX = j.at("camera_angle_x").get<double>();
  EXPECT_NEAR(angleX, 2.0 * std::atan(800.0 / (2.0 * k.fx)), 1e-15);
  EXPECT_NEAR(angleX, 2.0 * std::atan(std::tan(fovY / 2.0) * 800.0 / 600.0), 1e-12);
  EXPECT_EQ(j.at("fl_x").get<double>(), k.fx);
  EXPECT_EQ(j.at("fl_y").get<double>(), k.fy);
  EXPECT_EQ(j.at("cx").get<double>(), 400.0);
  EXPECT_EQ(j.at("cy").get<double>(), 300.0);
  EXPECT_EQ(j.at("w").get<int>(), 800);
  EXPECT_EQ(j.at("h").get<int>(), 600);
  const nlohmann::json& frames = j.at("frames");
  ASSERT_EQ(frames.size(), images.size());
  for (std::size_t i = 0; i < images.size(); ++i) {
    EXPECT_EQ(frames[i].at("file_path").get<std::string>(), images[i].fileName);
    const nlohmann::json& rows = frames[i].at("transform_matrix");
    ASSERT_EQ(rows.size(), 4u);
    const Mat4 m = nerfTransform(images[i].pose);
    for (int r = 0; r < 4; ++r) {
      ASSERT_EQ(rows[r].size(), 4u);
      // Row by row, as a person reads it, and each number exactly as computed.
      for (int c = 0; c < 4; ++c) EXPECT_EQ(rows[r][c].get<double>(), m[c][r]) << "frame " << i << " " << r << c;
    }
    // The eye is the last column; the bottom row is (0, 0, 0, 1).
    EXPECT_EQ(rows[0][3].get<double>(), images[i].pose.position.x);
    EXPECT_EQ(rows[2][3].get<double>(), images[i].pose.position.z);
    EXPECT_EQ(rows[3], nlohmann::json::parse("[0.0, 0.0, 0.0, 1.0]"));
  }
}

}  // namespace pose_export_test
}  // namespace orbit::camera
