// Scene files: every rotation form against quaternions built here by hand from the conventions
// of docs/design.md, `orbit rotation` output pasted in, docs/design.md's example scene, the defaults, the
// example scenes of scenes/, the default scene, and every class of bad input with the JSON path
// (and file) its message must name.
#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "rotation_testing.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/default_scene.hpp"
#include "scene/rotation_json.hpp"
#include "scene/scene_json.hpp"

namespace scene_json_test {

using nlohmann::json;
using orbit::InputError;
using orbit::math::Quat;
using orbit::math::Vec3;
using orbit::testing::maxAbsDiff;
using orbit::testing::rotationDiff;
using namespace orbit::scene;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// --- Independent references, written from docs/design.md's conventions ----------------------------

/// Hamilton product, written out: a * b applies b first.
Quat hamilton(const Quat& a, const Quat& b) {
  return Quat(a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
              a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w);
}

/// <cos(θ/2), â sin(θ/2)> for a non-zero axis.
Quat fromAxisAngle(Vec3 axis, double radians) {
  const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const double s = std::sin(radians / 2) / n;
  return Quat(std::cos(radians / 2), axis.x * s, axis.y * s, axis.z * s);
}

Vec3 basis(char letter) {
  const char c = static_cast<char>(std::tolower(static_cast<unsigned char>(letter)));
  return c == 'x' ? Vec3(1, 0, 0) : c == 'y' ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
}

/// Euler angles per docs/design.md: extrinsic "ijk" (a, b, c) = R_k(c) R_j(b) R_i(a), intrinsic
/// "IJK" (a, b, c) = R_i(a) R_j(b) R_k(c).
Quat eulerByHand(const std::string& seq, std::array<double, 3> deg) {
  const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0])) != 0;
  Quat q(1, 0, 0, 0);
  for (int i = 0; i < 3; ++i) {
    const Quat r = fromAxisAngle(basis(seq[i]), deg[i] * kDeg);
    q = intrinsic ? hamilton(q, r) : hamilton(r, q);
  }
  return q;
}

/// v rotated by the unit quaternion q, as q <0, v> q*.
Vec3 rotateByHand(const Quat& q, const Vec3& v) {
  const Quat r = hamilton(hamilton(q, Quat(0, v.x, v.y, v.z)), Quat(q.w, -q.x, -q.y, -q.z));
  return {r.x, r.y, r.z};
}

// --- Helpers ---------------------------------------------------------------------------------

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string rotationMessage(const std::string& text, const std::string& path = "r") {
  return messageOf([&] { parseRotation(json::parse(text), path); });
}

std::string sceneMessage(const json& doc, const std::string& baseDir = "") {
  return messageOf([&] { parseScene(doc, baseDir); });
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

using orbit::testing::TempDir;

/// An orbit camera with "auto" target and distance, +Y up and no direct orientation.
void expectOrbitCamera(const CameraSettings& c, double azimuthDeg, double elevationDeg, double fovDeg) {
  EXPECT_FALSE(c.target.has_value());
  EXPECT_FALSE(c.distance.has_value());
  EXPECT_EQ(c.azimuthDeg, azimuthDeg);
  EXPECT_EQ(c.elevationDeg, elevationDeg);
  EXPECT_EQ(c.fovDeg, fovDeg);
  EXPECT_EQ(c.up, Vec3(0, 1, 0));
  EXPECT_FALSE(c.orientation.has_value());
}

const json kCube = json::parse(R"({"mesh": "builtin:cube"})");

json withCube(json extra) {
  json doc = {{"meshes", json::array({kCube})}};
  for (auto& [k, v] : extra.items()) doc[k] = v;
  return doc;
}

// --- Rotation forms --------------------------------------------------------------------------

TEST(RotationJson, QuaternionIsNormalizedScalarFirst) {
  const Quat q = parseRotation(json::parse(R"({"quat_wxyz": [1, 2, 3, 4]})"), "r");
  const double n = std::sqrt(30.0);
  EXPECT_NEAR(q.w, 1 / n, 1e-15);
  EXPECT_NEAR(q.x, 2 / n, 1e-15);
  EXPECT_NEAR(q.y, 3 / n, 1e-15);
  EXPECT_NEAR(q.z, 4 / n, 1e-15);
  // [0, 0, 0, 2] is a half turn about +Z: +X goes to -X.
  const Quat z = parseRotation(json::parse(R"({"quat_wxyz": [0, 0, 0, 2]})"), "r");
  EXPECT_LT(maxAbsDiff(rotateByHand(z, Vec3(1, 0, 0)), Vec3(-1, 0, 0)), 1e-15);
}

TEST(RotationJson, MatrixIsReadRowByRowForColumnVectors) {
  // Rows of Rz(90°): the first column is the image of +X, which is +Y.
  const Quat q = parseRotation(json::parse(R"({"matrix": [[0, -1, 0], [1, 0, 0], [0, 0, 1]]})"), "r");
  EXPECT_LT(maxAbsDiff(rotateByHand(q, Vec3(1, 0, 0)), Vec3(0, 1, 0)), 1e-15);
  EXPECT_LT(rotationDiff(q, fromAxisAngle(Vec3(0, 0, 1), kPi / 2)), 1e-15);
  // Typed with four digits: projected onto the nearest rotation, still 30° about +X.
  const Quat r = parseRotation(json::parse(R"({"matrix": [[1, 0, 0], [0, 0.8660, -0.5], [0, 0.5, 0.8660]]})"), "r");
  EXPECT_LT(rotationDiff(r, fromAxisAngle(Vec3(1, 0, 0), 30 * kDeg)), 1e-4);
  EXPECT_NEAR(orbit::math::norm(r), 1.0, 1e-15);
}

TEST(RotationJson, AxisAngleInDegreesAboutAnyLengthAxis) {
  orbit::testing::RandomRotations rnd;
  for (int i = 0; i < 50; ++i) {
    const Vec3 axis = rnd.unitVector() * rnd.uniform(0.1, 10.0);
    const double deg = rnd.uniform(-360, 360);
    const json j = {{"axis_angle", {{"axis", {axis.x, axis.y, axis.z}}, {"angle_deg", deg}}}};
    EXPECT_LT(rotationDiff(parseRotation(j, "r"), fromAxisAngle(axis, deg * kDeg)), 1e-14) << j.dump();
  }
  // A zero axis with a zero angle is the identity.
  const Quat id = parseRotation(json::parse(R"({"axis_angle": {"axis": [0, 0, 0], "angle_deg": 0}})"), "r");
  EXPECT_LT(rotationDiff(id, Quat(1, 0, 0, 0)), 1e-300);
}

TEST(RotationJson, RotationVectorInRadians) {
  const Quat q = parseRotation(json::parse(R"({"rotvec": [0, 1.5707963267948966, 0]})"), "r");
  EXPECT_LT(rotationDiff(q, Quat(std::sqrt(0.5), 0, std::sqrt(0.5), 0)), 1e-15);
  EXPECT_LT(maxAbsDiff(rotateByHand(q, Vec3(0, 0, 1)), Vec3(1, 0, 0)), 1e-15);  // +Z to +X about +Y
  EXPECT_LT(rotationDiff(parseRotation(json::parse(R"({"rotvec": [0, 0, 0]})"), "r"), Quat(1, 0, 0, 0)), 1e-300);
}

TEST(RotationJson, EulerAllTwentyFourSequences) {
  std::set<std::string> seen;
  const std::array<double, 3> deg{25, -40, 70};
  for (const char* s : {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"}) {
    for (bool upper : {false, true}) {
      std::string seq = s;
      if (upper)
        for (char& c : seq) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      const json j = {{"euler", {{"seq", seq}, {"angles_deg", deg}}}};
      EXPECT_LT(rotationDiff(parseRotation(j, "r"), eulerByHand(seq, deg)), 1e-15) << seq;
      seen.insert(seq);
    }
  }
  EXPECT_EQ(seen.size(), 24u);
  // docs/design.md's two examples, spelled out: extrinsic xyz (a, b, c) = Rz(c) Ry(b) Rx(a) differs
  // from intrinsic XYZ (a, b, c) = Rx(a) Ry(b) Rz(c), and equals intrinsic ZYX (c, b, a).
  const Quat ext = parseRotation(json::parse(R"({"euler": {"seq": "xyz", "angles_deg": [90, 90, 0]}})"), "r");
  const Quat intr = parseRotation(json::parse(R"({"euler": {"seq": "XYZ", "angles_deg": [90, 90, 0]}})"), "r");
  const Quat zyx = parseRotation(json::parse(R"({"euler": {"seq": "ZYX", "angles_deg": [0, 90, 90]}})"), "r");
  EXPECT_GT(rotationDiff(ext, intr), 0.1);
  EXPECT_LT(rotationDiff(ext, zyx), 1e-15);
  // Ry(90) Rx(90) takes +Y to +Z and then to +X.
  EXPECT_LT(maxAbsDiff(rotateByHand(ext, Vec3(0, 1, 0)), Vec3(1, 0, 0)), 1e-15);
}

TEST(RotationJson, PastedOrbitRotationOutputIsAccepted) {
  // Printed by `orbit rotation axis-angle:1,2,3,200 --to euler:zxz`, verbatim.
  const json pasted =
      json::parse(R"({"quat_wxyz": [0.1736481776669303, -0.26320094311502684, -0.5264018862300537, -0.7896028293450804],
 "matrix": [[-0.8011431478726292, 0.5513251306194091, 0.2328309622112703], [0.0028727610337075937, -0.3854947291327917, 0.9227055657439586], [0.5984658752684047, 0.7398881092153914, 0.30725263543360404]],
 "axis_angle": {"axis": [-0.2672612419124244, -0.5345224838248488, -0.8017837257372731], "angle_deg": 160.00000000000003},
 "rotvec": [-0.7463341814945397, -1.4926683629890793, -2.239002544483619],
 "euler": {"seq": "zxz", "angles_deg": [38.96800921861297, 72.10626069844741, 165.83790686445698], "gimbal_lock": false}})");
  const Quat expected = fromAxisAngle(Vec3(1, 2, 3), 200 * kDeg);
  EXPECT_LT(rotationDiff(parseRotation(pasted, "r"), expected), 1e-15);
  // Each printed form on its own names the same rotation.
  for (const char* form : {"quat_wxyz", "matrix", "axis_angle", "rotvec", "euler"})
    EXPECT_LT(rotationDiff(parseRotation(json{{form, pasted.at(form)}}, "r"), expected), 1e-14) << form;
  // A gimbal-locked report carries gimbal_lock: true; printed by
  // `orbit rotation euler:XYZ:10,90,0 --to euler:XYZ`.
  const json locked =
      json::parse(R"({"quat_wxyz": [0.7044160264027588, 0.06162841671621936, 0.7044160264027587, 0.06162841671621935],
 "matrix": [[0.0, -1.3877787807814457e-17, 1.0000000000000002], [0.17364817766693036, 0.984807753012208, -1.3877787807814457e-17], [-0.9848077530122082, 0.17364817766693036, 0.0]],
 "axis_angle": {"axis": [0.0868265938642476, 0.9924325091389671, 0.08682659386424758], "angle_deg": 90.43523000246991},
 "rotvec": [0.13704644658253384, 1.5664480523459503, 0.13704644658253384],
 "euler": {"seq": "XYZ", "angles_deg": [9.999999999999998, 90.0, 0.0], "gimbal_lock": true}})");
  EXPECT_LT(rotationDiff(parseRotation(locked, "r"), eulerByHand("XYZ", {10, 90, 0})), 1e-15);
}


TEST(RotationJson, FormsGivenTogetherMustAgree) {
  // A pasted report whose quaternion was edited (now 90° about +Z) but whose matrix was not.
  const std::string text = R"({"quat_wxyz": [0.7071067811865476, 0, 0, 0.7071067811865476],
                               "matrix": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "rotvec": [0, 0, 1.5707963267948966]})";
  const std::string m = rotationMessage(text, "meshes[0].orientation");
  EXPECT_TRUE(startsWith(m, "meshes[0].orientation.matrix: names a different rotation than quat_wxyz (90 degrees"))
      << m;
  // Within kFormAgreementTolerance (1e-6 rad): accepted, the quaternion's value used.
  const Quat q = parseRotation(json::parse(R"({"quat_wxyz": [1, 0, 0, 0], "rotvec": [0, 0, 5e-7]})"), "r");
  EXPECT_EQ(q, Quat(1, 0, 0, 0));
  EXPECT_NE(rotationMessage(R"({"quat_wxyz": [1, 0, 0, 0], "rotvec": [0, 0, 2e-6]})"), "(accepted)");
}

TEST(RotationJson, KeyOrientationTakesLookAtOrARotation) {
  const KeyOrientation look = parseKeyOrientation(json::parse(R"({"look_at": [1, 2, 3]})"), "k");
  ASSERT_TRUE(std::holds_alternative<LookAtPoint>(look));
  EXPECT_EQ(std::get<LookAtPoint>(look).point, Vec3(1, 2, 3));
  const KeyOrientation rot = parseKeyOrientation(json::parse(R"({"rotvec": [0, 0, 1]})"), "k");
  ASSERT_TRUE(std::holds_alternative<Quat>(rot));
  EXPECT_LT(rotationDiff(std::get<Quat>(rot), fromAxisAngle(Vec3(0, 0, 1), 1.0)), 1e-15);
  EXPECT_EQ(messageOf([] { parseKeyOrientation(json::parse(R"({"look_at": [0, 0, 0], "rotvec": [0, 0, 1]})"), "k"); }),
            "k: look_at cannot be combined with a rotation form; give one or the other");
  EXPECT_TRUE(startsWith(rotationMessage(R"({"look_at": [0, 0, 0]})", "meshes[0].orientation"),
                         "meshes[0].orientation.look_at: not allowed here"));
}

TEST(RotationJson, BadRotationsNameTheirPath) {
  const struct {
    const char* text;
    const char* prefix;  // the message starts with this
  } cases[] = {
      {R"({"quat_wxyz": [0, 0, 0, 0]})", "r.quat_wxyz: quaternion is zero"},
      {R"({"quat_wxyz": [1, 0, 0]})", "r.quat_wxyz: must be an array of 4 numbers, got [1,0,0]"},
      {R"({"quat_wxyz": [1, 0, "0", 0]})", "r.quat_wxyz[2]: must be a number, got a string \"0\""},
      {R"({"matrix": [[-1, 0, 0], [0, -1, 0], [0, 0, -1]]})", "r.matrix: matrix is a reflection"},
      {R"({"matrix": [[2, 0, 0], [0, 2, 0], [0, 0, 2]]})", "r.matrix: matrix is not a rotation"},
      {R"({"matrix": [[1, 0, 0], [0, 1, 0]]})", "r.matrix: must be an array of 3 rows"},
      {R"({"matrix": [[1, 0, 0], [0, 1], [0, 0, 1]]})", "r.matrix[1]: must be an array of 3 numbers"},
      {R"({"axis_angle": {"axis": [0, 0, 0], "angle_deg": 10}})", "r.axis_angle.axis: is zero but angle_deg is 10"},
      {R"({"axis_angle": {"axis": [0, 0, 1]}})", "r.axis_angle.angle_deg: missing"},
      {R"({"axis_angle": {"axis": [0, 0, 1], "angle": 10}})", "r.axis_angle.angle: unknown key"},
      {R"({"rotvec": [0, 0]})", "r.rotvec: must be an array of 3 numbers"},
      {R"({"euler": {"seq": "xyq", "angles_deg": [1, 2, 3]}})", "r.euler.seq: unknown Euler sequence 'xyq'"},
      {R"({"euler": {"seq": "XyZ", "angles_deg": [1, 2, 3]}})", "r.euler.seq: unknown Euler sequence 'XyZ'"},
      {R"({"euler": {"seq": 123, "angles_deg": [1, 2, 3]}})", "r.euler.seq: must be a string, got a number 123"},
      {R"({"euler": {"seq": "xyz", "angles_deg": [1, 2]}})", "r.euler.angles_deg: must be an array of 3 numbers"},
      {R"({"euler": {"seq": "xyz", "angles_deg": [1, 2, 3], "gimbal_lock": "no"}})",
       "r.euler.gimbal_lock: must be true or false"},
      {R"({"euler": {"angles_deg": [1, 2, 3]}})", "r.euler.seq: missing"},
      {R"({"quaternion": [1, 0, 0, 0]})", "r.quaternion: unknown key (allowed in r: quat_wxyz, matrix"},
      {R"({})", "r: empty rotation: give one of quat_wxyz, matrix, axis_angle, rotvec, euler"},
      {R"([1, 0, 0, 0])", "r: must be an object, got an array [1,0,0,0]"},
  };
  for (const auto& c : cases) {
    const std::string m = rotationMessage(c.text);
    EXPECT_TRUE(startsWith(m, c.prefix)) << c.text << "\n  gave: " << m;
  }
  // Non-finite numbers cannot be written in JSON text but can be in a document built in code.
  EXPECT_EQ(messageOf([] {
              parseRotation(json{{"rotvec", {0.0, std::nan(""), 0.0}}}, "r");
            }),
            "r.rotvec[1]: must be a finite number, got NaN");
  EXPECT_EQ(messageOf([] {
              parseRotation(json{{"quat_wxyz", {1.0, 0.0, 0.0, HUGE_VAL}}}, "r");
            }),
            "r.quat_wxyz[3]: must be a finite number, got inf");
}

// --- Scenes ----------------------------------------------------------------------------------

// docs/design.md's example, verbatim.
constexpr const char* kDesignExample = R"({
  "meshes": [
    {"mesh": "models/bunny.obj", "position": [0, 0, 0],
     "orientation": {"euler": {"seq": "XYZ", "angles_deg": [0, 30, 0]}},
     "scale": 1.0, "color": [0.8, 0.7, 0.6],
     "spin": {"axis": [0, 1, 0], "deg_per_s": 45}},
    {"mesh": "builtin:teapot", "position": [1.5, 0, 0]}
  ],
  "camera": {"target": "auto", "distance": "auto", "azimuth_deg": 30, "elevation_deg": 20,
             "fov_deg": 45, "up": [0, 1, 0]},
  "lights": [{"direction": [-1, -1, -1], "color": [1, 1, 1], "intensity": 1.0}],
  "background": [0.1, 0.1, 0.12, 1.0],
  "render": {"width": 1024, "height": 768, "samples": 4},
  "flythrough": {"interp": "slerp", "position_interp": "catmull-rom",
    "keys": [{"t": 0, "position": [0, 0, 5], "orientation": {"look_at": [0, 0, 0]}},
             {"t": 2, "position": [5, 1, 0], "orientation": {"quat_wxyz": [0.7071, 0, 0.7071, 0]}}]}
})";

TEST(SceneJson, DesignExampleParsesWithItsValues) {
  TempDir dir;
  const fs::path bunny = dir.write("models/bunny.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Scene s = parseScene(json::parse(kDesignExample), dir.path().string());

  ASSERT_EQ(s.meshes.size(), 2u);
  const MeshInstance& m = s.meshes[0];
  EXPECT_TRUE(fs::equivalent(m.source, bunny)) << m.source;
  EXPECT_EQ(m.position, Vec3(0, 0, 0));
  EXPECT_LT(rotationDiff(m.orientation, fromAxisAngle(Vec3(0, 1, 0), 30 * kDeg)), 1e-15);
  EXPECT_EQ(m.scale, 1.0);
  ASSERT_TRUE(m.color.has_value());
  EXPECT_EQ(*m.color, glm::vec3(0.8f, 0.7f, 0.6f));
  ASSERT_TRUE(m.spin.has_value());
  EXPECT_EQ(m.spin->axis, Vec3(0, 1, 0));
  EXPECT_EQ(m.spin->degPerSecond, 45.0);
  EXPECT_EQ(s.meshes[1].source, "builtin:teapot");
  EXPECT_EQ(s.meshes[1].position, Vec3(1.5, 0, 0));
  EXPECT_FALSE(s.meshes[1].color.has_value());
  EXPECT_FALSE(s.meshes[1].spin.has_value());

  expectOrbitCamera(s.camera, 30.0, 20.0, 45.0);

  ASSERT_EQ(s.lights.size(), 1u);
  const double third = 1 / std::sqrt(3.0);
  EXPECT_LT(maxAbsDiff(s.lights[0].direction, Vec3(-third, -third, -third)), 1e-15);  // stored unit
  EXPECT_EQ(s.lights[0].color, glm::vec3(1, 1, 1));
  EXPECT_EQ(s.lights[0].intensity, 1.0f);
  EXPECT_EQ(s.background, glm::vec4(0.1f, 0.1f, 0.12f, 1.0f));
  EXPECT_EQ(s.render.width, 1024u);
  EXPECT_EQ(s.render.height, 768u);
  EXPECT_EQ(s.render.samples, 4u);

  ASSERT_TRUE(s.flythrough.has_value());
  EXPECT_EQ(s.flythrough->interp, "slerp");
  EXPECT_EQ(s.flythrough->positionInterp, "catmull-rom");
  ASSERT_EQ(s.flythrough->keys.size(), 2u);
  const FlythroughKey& k0 = s.flythrough->keys[0];
  EXPECT_EQ(k0.t, 0.0);
  EXPECT_EQ(k0.position, Vec3(0, 0, 5));
  ASSERT_TRUE(std::holds_alternative<LookAtPoint>(k0.orientation));
  EXPECT_EQ(std::get<LookAtPoint>(k0.orientation).point, Vec3(0, 0, 0));
  const FlythroughKey& k1 = s.flythrough->keys[1];
  EXPECT_EQ(k1.t, 2.0);
  EXPECT_EQ(k1.position, Vec3(5, 1, 0));
  ASSERT_TRUE(std::holds_alternative<Quat>(k1.orientation));
  // [0.7071, 0, 0.7071, 0] normalized: exactly a quarter turn about +Y.
  EXPECT_LT(rotationDiff(std::get<Quat>(k1.orientation), fromAxisAngle(Vec3(0, 1, 0), kPi / 2)), 1e-15);
}

TEST(SceneJson, DefaultsAreThoseOfDesignAndSceneHpp) {
  const Scene s = parseScene(withCube(json::object()), "");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].source, "builtin:cube");
  EXPECT_EQ(s.meshes[0].position, Vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].orientation, Quat(1, 0, 0, 0));
  EXPECT_EQ(s.meshes[0].scale, 1.0);
  EXPECT_FALSE(s.meshes[0].color.has_value());
  EXPECT_FALSE(s.meshes[0].spin.has_value());
  expectOrbitCamera(s.camera, 30.0, 20.0, 45.0);
  EXPECT_TRUE(s.lights.empty());  // the renderer adds a headlight
  EXPECT_EQ(s.background, glm::vec4(0.1f, 0.1f, 0.12f, 1.0f));
  EXPECT_EQ(s.render.width, 1024u);
  EXPECT_EQ(s.render.height, 768u);
  EXPECT_EQ(s.render.samples, 4u);
  EXPECT_FALSE(s.flythrough.has_value());

  EXPECT_TRUE(parseScene(withCube({{"lights", json::array()}}), "").lights.empty());
  const Scene f = parseScene(withCube(json::parse(R"({"flythrough": {"keys": [
      {"t": 0, "position": [0, 0, 5], "orientation": {"look_at": [0, 0, 0]}},
      {"t": 1, "position": [0, 0, 6], "orientation": {"look_at": [0, 0, 0]}}]}})")),
                             "");
  ASSERT_TRUE(f.flythrough.has_value());
  EXPECT_EQ(f.flythrough->interp, "slerp");
  EXPECT_EQ(f.flythrough->positionInterp, "catmull-rom");
}

TEST(SceneJson, ValuesAreReadAndDirectionsMadeUnit) {
  const Scene s = parseScene(withCube(json::parse(R"({
      "camera": {"target": [1, 2, 3], "distance": 7.5, "up": [0, 0, 10], "fov_deg": 60},
      "lights": [{"direction": [0, -3, 0]}, {"direction": [1, 0, 0], "color": [1, 0.5, 0], "intensity": 0}],
      "background": [0, 0.5, 1],
      "render": {"width": 1, "height": 16384, "samples": 1},
      "flythrough": {"interp": "euler:ZYX", "position_interp": "linear", "keys": [
          {"t": -1, "position": [0, 0, 5], "orientation": {"look_at": [0, 0, 0]}},
          {"t": 0.5, "position": [0, 0, 6], "orientation": {"euler": {"seq": "zyx", "angles_deg": [0, 0, 90]}},
           "long_way": true}]}})")),
                             "");
  ASSERT_TRUE(s.camera.target.has_value());
  EXPECT_EQ(*s.camera.target, Vec3(1, 2, 3));
  EXPECT_EQ(s.camera.distance, 7.5);
  EXPECT_EQ(s.camera.up, Vec3(0, 0, 1));
  EXPECT_EQ(s.camera.fovDeg, 60.0);
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].direction, Vec3(0, -1, 0));
  EXPECT_EQ(s.lights[0].color, glm::vec3(1, 1, 1));  // Light's defaults
  EXPECT_EQ(s.lights[0].intensity, 1.0f);
  EXPECT_EQ(s.lights[1].color, glm::vec3(1, 0.5f, 0));
  EXPECT_EQ(s.lights[1].intensity, 0.0f);
  EXPECT_EQ(s.background, glm::vec4(0, 0.5f, 1, 1));  // alpha 1 when not given
  EXPECT_EQ(s.render.width, 1u);
  EXPECT_EQ(s.render.height, 16384u);
  EXPECT_EQ(s.render.samples, 1u);
  EXPECT_EQ(s.flythrough->interp, "euler:ZYX");
  EXPECT_EQ(s.flythrough->positionInterp, "linear");
  EXPECT_FALSE(s.flythrough->keys[0].longWay);
  EXPECT_TRUE(s.flythrough->keys[1].longWay);
  EXPECT_LT(rotationDiff(std::get<Quat>(s.flythrough->keys[1].orientation), fromAxisAngle(Vec3(1, 0, 0), kPi / 2)),
            1e-15);

  // A spin axis is stored unit; a transparent background keeps its alpha.
  const Scene t = parseScene(json::parse(R"({"meshes": [{"mesh": "builtin:sphere", "scale": 0.25,
      "spin": {"axis": [3, 0, 4], "deg_per_s": -10}}], "background": [1, 1, 1, 0]})"),
                             "");
  EXPECT_LT(maxAbsDiff(t.meshes[0].spin->axis, Vec3(0.6, 0, 0.8)), 1e-15);
  EXPECT_EQ(t.meshes[0].spin->degPerSecond, -10.0);
  EXPECT_EQ(t.meshes[0].scale, 0.25);
  EXPECT_EQ(t.background.a, 0.0f);
}

TEST(SceneJson, CameraOrientationIsDirectOrALookAtTarget) {
  const Scene direct = parseScene(withCube(json::parse(R"({"camera": {"orientation": {"rotvec": [0, 0.5, 0]}}})")), "");
  ASSERT_TRUE(direct.camera.orientation.has_value());
  EXPECT_LT(rotationDiff(*direct.camera.orientation, fromAxisAngle(Vec3(0, 1, 0), 0.5)), 1e-15);
  const Scene look = parseScene(withCube(json::parse(R"({"camera": {"orientation": {"look_at": [4, 5, 6]}}})")), "");
  EXPECT_FALSE(look.camera.orientation.has_value());
  ASSERT_TRUE(look.camera.target.has_value());
  EXPECT_EQ(*look.camera.target, Vec3(4, 5, 6));
  EXPECT_EQ(
      sceneMessage(withCube(json::parse(R"({"camera": {"azimuth_deg": 10, "orientation": {"rotvec": [0, 1, 0]}}})"))),
      "camera.orientation: a rotation here replaces azimuth_deg and elevation_deg; give one or the other");
  EXPECT_TRUE(startsWith(sceneMessage(withCube(json::parse(
                             R"({"camera": {"target": [0, 0, 0], "orientation": {"look_at": [1, 1, 1]}}})"))),
                         "camera.orientation.look_at: conflicts with camera.target"));
}

TEST(SceneJson, MeshPathsResolveAgainstTheBaseFolder) {
  TempDir dir;
  dir.write("sub/a.obj", "v 0 0 0\n");
  const fs::path abs = dir.write("b.obj", "v 0 0 0\n");
  const json doc = json::parse(R"({"meshes": [{"mesh": "sub/a.obj"}, {"mesh": "sub/../b.obj"}]})");
  const Scene s = parseScene(doc, dir.path().string());
  EXPECT_EQ(s.meshes[0].source, (dir.path() / "sub" / "a.obj").string());
  EXPECT_EQ(s.meshes[1].source, abs.string());  // normalized
  // An absolute path is kept, whatever the base folder.
  const Scene t = parseScene(json{{"meshes", {{{"mesh", abs.string()}}}}}, "/nonexistent");
  EXPECT_EQ(t.meshes[0].source, abs.string());
  // Relative to the base folder, not to the current directory.
  EXPECT_TRUE(
      startsWith(sceneMessage(doc, "/nonexistent"), "meshes[0].mesh: file '/nonexistent/sub/a.obj' does not exist"));
  EXPECT_TRUE(startsWith(sceneMessage(json::parse(R"({"meshes": [{"mesh": "sub"}]})"), dir.path().string()),
                         "meshes[0].mesh: '" + (dir.path() / "sub").string() + "' is a directory"));
}

TEST(SceneJson, BuiltinNamesAreTheGeneratorsNames) {
  for (std::string_view name : builtinMeshNames()) {
    const std::string src = "builtin:" + std::string(name);
    EXPECT_EQ(parseScene(json{{"meshes", {{{"mesh", src}}}}}, "").meshes[0].source, src);
  }
  const std::string m = sceneMessage(json::parse(R"({"meshes": [{"mesh": "builtin:dodecahedron"}]})"));
  EXPECT_TRUE(startsWith(m, "meshes[0].mesh: unknown built-in mesh 'dodecahedron' (known: cube, sphere, torus")) << m;
  for (std::string_view name : builtinMeshNames()) EXPECT_NE(m.find(std::string(name)), std::string::npos) << m;
}

TEST(SceneJson, BadScenesNameTheJsonPath) {
  const json base = json::parse(R"({"meshes": [{"mesh": "builtin:cube"}, {"mesh": "builtin:sphere"},
                                              {"mesh": "builtin:torus"}]})");
  const auto edit = [&](const char* pointer, const json& value) {
    json doc = base;
    doc[json::json_pointer(pointer)] = value;
    return doc;
  };
  const json key0 = {{"t", 0}, {"position", {0, 0, 5}}, {"orientation", {{"look_at", {0, 0, 0}}}}};
  const auto keysAt = [&](int t0, int t1) {
    json k0 = key0, k1 = key0;
    k0["t"] = t0;
    k1["t"] = t1;
    return json{{"keys", {k0, k1}}};
  };
  const auto longWayAt = [&](int index, const json& value) {
    json doc = keysAt(0, 1);
    doc["keys"][index]["long_way"] = value;
    return doc;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const struct {
    json doc;
    std::string expected;  // the message starts with this
  } cases[] = {
      {edit("/colour", 1),
       "colour: unknown key (allowed in the top level: meshes, camera, lights, background, render, flythrough)"},
      {edit("/meshes/0/rotation", json::object()),
       "meshes[0].rotation: unknown key (allowed in meshes[0]: mesh, position"},
      {edit("/camera", {{"zoom", 2}}), "camera.zoom: unknown key"},
      {edit("/lights", {{{"dir", {0, -1, 0}}}}), "lights[0].dir: unknown key"},
      {edit("/render", {{"msaa", 4}}), "render.msaa: unknown key"},
      {edit("/flythrough/speed", 1), "flythrough.speed: unknown key"},
      {edit("/meshes/1/spin", {{"axis", {0, 1, 0}}, {"deg_per_s", 1}, {"rpm", 2}}), "meshes[1].spin.rpm: unknown key"},
      {edit("/meshes/0/scale", "big"), "meshes[0].scale: must be a number, got a string \"big\""},
      {edit("/meshes/0/scale", true), "meshes[0].scale: must be a number, got a boolean true"},
      {edit("/meshes/0/position", {0, 0}), "meshes[0].position: must be an array of 3 numbers, got [0,0]"},
      {edit("/meshes/0/mesh", 3), "meshes[0].mesh: must be a string, got a number 3"},
      {edit("/meshes", json::object()), "meshes: must be an array of meshes"},
      {edit("/camera", json::array()), "camera: must be an object, got an array []"},
      {json::array(), "top level: must be an object, got an array []"},
      {edit("/meshes/0/scale", nan), "meshes[0].scale: must be a finite number, got NaN"},
      {edit("/meshes/2/position", {0.0, HUGE_VAL, 0.0}), "meshes[2].position[1]: must be a finite number, got inf"},
      {edit("/meshes/0/scale", 0), "meshes[0].scale: must be a positive number, got 0"},
      {edit("/meshes/0/scale", -1), "meshes[0].scale: must be a positive number, got -1"},
      {edit("/meshes/0/spin", {{"axis", {0, 0, 0}}, {"deg_per_s", 1}}),
       "meshes[0].spin.axis: must be a non-zero vector"},
      {edit("/meshes/0/spin", {{"axis", {0, 1, 0}}}), "meshes[0].spin.deg_per_s: missing"},
      {edit("/lights", {{{"direction", {0, 0, 0}}}}), "lights[0].direction: must be a non-zero vector"},
      {edit("/lights", {{{"intensity", -1}}}), "lights[0].intensity: must be a number >= 0, got -1"},
      {edit("/lights", {{{"color", {1, 1, 2}}}}), "lights[0].color[2]: must be in 0..1, got 2"},
      {edit("/lights", 1), "lights: must be an array of lights"},
      {edit("/camera/up", {0, 0, 0}), "camera.up: must be a non-zero vector"},
      {edit("/meshes/1/orientation", {{"axis_angle", {{"axis", {0, 0, 0}}, {"angle_deg", 5}}}}),
       "meshes[1].orientation.axis_angle.axis: is zero but angle_deg is 5"},
      {edit("/meshes/2/orientation", {{"euler", {{"seq", "xyq"}, {"angles_deg", {0, 0, 0}}}}}),
       "meshes[2].orientation.euler.seq: unknown Euler sequence 'xyq'"},
      {edit("/meshes/0/color", {0.5, -0.1, 0.5}), "meshes[0].color[1]: must be in 0..1, got -0.1"},
      {edit("/meshes/0/color", {0.5, 0.5, 0.5, 1}), "meshes[0].color: must be an array [r, g, b] of numbers in 0..1"},
      {edit("/background", {0, 0, 0, 1, 1}), "background: must be an array [r, g, b] or [r, g, b, a]"},
      {edit("/background", {0, 0, 0, 1.5}), "background[3]: must be in 0..1, got 1.5"},
      {edit("/render/samples", 3), "render.samples: must be 1 or 4, got 3"},
      {edit("/render/width", 0), "render.width: must be a whole number from 1 to 16384, got 0"},
      {edit("/render/height", 16385), "render.height: must be a whole number from 1 to 16384, got 16385"},
      {edit("/render/width", 640.5), "render.width: must be a whole number from 1 to 16384, got 640.5"},
      {edit("/camera/elevation_deg", 95), "camera.elevation_deg: must be in [-90, 90], got 95"},
      {edit("/camera/elevation_deg", -90.5), "camera.elevation_deg: must be in [-90, 90], got -90.5"},
      {edit("/camera/fov_deg", 180), "camera.fov_deg: must be between 0 and 180 (exclusive), got 180"},
      {edit("/camera/fov_deg", 0), "camera.fov_deg: must be between 0 and 180 (exclusive), got 0"},
      {edit("/camera/distance", -1), "camera.distance: must be a positive number, got -1"},
      {edit("/camera/distance", "far"), "camera.distance: must be \"auto\" or a positive number, got \"far\""},
      {edit("/camera/target", "centre"), "camera.target: must be \"auto\" or [x, y, z], got \"centre\""},
      {edit("/flythrough", keysAt(1, 1)), "flythrough.keys[1].t: must be greater than the previous key's t (1), got 1"},
      {edit("/flythrough", keysAt(2, 1)), "flythrough.keys[1].t: must be greater than the previous key's t (2), got 1"},
      {edit("/flythrough", {{"keys", {key0}}}), "flythrough.keys: needs at least 2 keys, got 1"},
      {edit("/flythrough", longWayAt(1, 1)), "flythrough.keys[1].long_way: must be true or false, got 1"},
      {edit("/flythrough", longWayAt(0, true)), "flythrough.keys[0].long_way: the first key ends no segment"},
      {edit("/flythrough", json::object()), "flythrough.keys: missing"},
      {edit("/flythrough/interp", "lerp"),
       "flythrough.interp: must be \"slerp\", \"squad\" or \"euler:SEQ\", got \"lerp\""},
      {edit("/flythrough/interp", "euler:xyq"), "flythrough.interp: unknown Euler sequence 'xyq'"},
      {edit("/flythrough/position_interp", "cubic"),
       "flythrough.position_interp: must be \"linear\" or \"catmull-rom\""},
      {edit("/flythrough", {{"keys", {key0, {{"t", 1}, {"orientation", {{"look_at", {0, 0, 0}}}}}}}}),
       "flythrough.keys[1].position: missing"},
      {edit("/flythrough", {{"keys", {key0, {{"t", 1}, {"position", {0, 0, 1}}, {"orientation", json::object()}}}}}),
       "flythrough.keys[1].orientation: empty orientation: give look_at or one of quat_wxyz"},
      {edit("/meshes", json::array()), "meshes: is empty: a scene needs at least one mesh"},
      {json::object(), "meshes: missing"},
      {edit("/meshes/1", {{"position", {0, 0, 0}}}), "meshes[1].mesh: missing"},
      {edit("/meshes/0/mesh", ""), "meshes[0].mesh: must name a mesh"},
  };
  for (const auto& c : cases) {
    const std::string m = sceneMessage(c.doc);
    EXPECT_TRUE(startsWith(m, c.expected)) << c.doc.dump() << "\n  gave: " << m;
  }
  // The base document itself is fine: every failure above is the edit's.
  EXPECT_EQ(sceneMessage(base), "(accepted)");
}

// --- Files -----------------------------------------------------------------------------------

TEST(SceneJson, FilesResolveMeshesNextToThemselves) {
  TempDir dir;
  dir.write("scenes/models/m.obj", "v 0 0 0\n");
  const fs::path file = dir.write("scenes/s.json", R"({"meshes": [{"mesh": "models/m.obj"}]})");
  const Scene s = loadSceneFile(file.string());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_TRUE(fs::equivalent(s.meshes[0].source, dir.path() / "scenes" / "models" / "m.obj")) << s.meshes[0].source;
}

TEST(SceneJson, FileErrorsNameTheFile) {
  TempDir dir;
  const std::string d = dir.path().string();
  const auto load = [](const fs::path& p) { return messageOf([&] { loadSceneFile(p.string()); }); };

  EXPECT_EQ(load(dir.path() / "missing.json"), d + "/missing.json: scene file does not exist");
  EXPECT_EQ(load(dir.path()), d + ": is a directory, not a scene file");
  EXPECT_EQ(load(dir.write("empty.json", "")), d + "/empty.json: scene file is empty");
  EXPECT_EQ(load(dir.write("blank.json", " \n\t\n")), d + "/blank.json: scene file is empty");

  // Syntax errors say where: the stray comma is on line 3.
  const std::string bad =
      load(dir.write("bad.json", "{\n  \"meshes\": [\n    {\"mesh\": \"builtin:cube\",}\n  ]\n}\n"));
  EXPECT_TRUE(startsWith(bad, d + "/bad.json: invalid JSON: parse error at line 3, column ")) << bad;
  const std::string truncated = load(dir.write("truncated.json", "{\"meshes\": ["));
  EXPECT_TRUE(startsWith(truncated, d + "/truncated.json: invalid JSON: parse error at line 1")) << truncated;
  // 1e999 overflows a double; it is refused with its line, not read as infinity.
  const std::string huge =
      load(dir.write("huge.json", "{\"meshes\": [\n  {\"mesh\": \"builtin:cube\",\n   \"scale\": 1e999}]}"));
  EXPECT_TRUE(startsWith(huge, d + "/huge.json: invalid JSON at line 3, column ")) << huge;
  EXPECT_NE(huge.find("1e999"), std::string::npos) << huge;
  // A duplicate key would otherwise be dropped without a word.
  EXPECT_EQ(load(dir.write("dup.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": 2, "scale": 3}]})")),
            d + "/dup.json: meshes[0].scale: duplicate key");
  EXPECT_EQ(load(dir.write("dup2.json", R"({"meshes": [{"mesh": "builtin:cube"}], "render": {}, "render": {}})")),
            d + "/dup2.json: render: duplicate key");
  // Scene errors carry the file in front of the JSON path.
  EXPECT_EQ(load(dir.write("x.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": -1}]})")),
            d + "/x.json: meshes[0].scale: must be a positive number, got -1");
  EXPECT_EQ(load(dir.write("y.json", R"({"meshes": [{"mesh": "builtin:cube"}, {"mesh": "nothere.obj"}]})")),
            d + "/y.json: meshes[1].mesh: file '" + d + "/nothere.obj' does not exist");
}

TEST(SceneJson, FileParsesLikeTheDocument) {
  // The strict reader builds the same document as nlohmann's parser: nested arrays, objects,
  // every value type.
  TempDir dir;
  dir.write("models/bunny.obj", "v 0 0 0\n");
  const fs::path file = dir.write("design.json", kDesignExample);
  const Scene a = loadSceneFile(file.string());
  const Scene b = parseScene(json::parse(kDesignExample), dir.path().string());
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  EXPECT_EQ(a.meshes[0].source, b.meshes[0].source);
  EXPECT_EQ(a.meshes[0].orientation, b.meshes[0].orientation);
  EXPECT_EQ(a.meshes[1].position, b.meshes[1].position);
  EXPECT_EQ(a.lights[0].direction, b.lights[0].direction);
  EXPECT_EQ(a.background, b.background);
  ASSERT_TRUE(a.flythrough.has_value());
  EXPECT_EQ(a.flythrough->keys[1].position, b.flythrough->keys[1].position);
  EXPECT_EQ(std::get<Quat>(a.flythrough->keys[1].orientation), std::get<Quat>(b.flythrough->keys[1].orientation));
}

TEST(SceneJson, ObjIsWrappedInTheDefaultScene) {
  TempDir dir;
  const fs::path obj = dir.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const Scene s = sceneForObj(obj.string());
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].source, obj.string());
  EXPECT_EQ(s.meshes[0].position, Vec3(0, 0, 0));
  EXPECT_EQ(s.meshes[0].orientation, Quat(1, 0, 0, 0));
  EXPECT_EQ(s.meshes[0].scale, 1.0);
  EXPECT_FALSE(s.meshes[0].color.has_value());  // the OBJ's own materials
  EXPECT_FALSE(s.meshes[0].spin.has_value());
  EXPECT_EQ(s.camera.azimuthDeg, 30.0);
  EXPECT_EQ(s.camera.elevationDeg, 20.0);
  EXPECT_FALSE(s.camera.target.has_value());  // fitted to the OBJ
  EXPECT_FALSE(s.camera.distance.has_value());
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.render.width, 1024u);
  EXPECT_FALSE(s.flythrough.has_value());
  EXPECT_EQ(messageOf([&] { sceneForObj((dir.path() / "no.obj").string()); }),
            (dir.path() / "no.obj").string() + ": OBJ file does not exist");
  EXPECT_EQ(messageOf([&] { sceneForObj(dir.path().string()); }),
            dir.path().string() + ": is not a regular file, so not an OBJ file");
}

TEST(SceneJson, ExampleScenesAllParse) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(ORBIT_SCENES_DIR))
    if (e.path().extension() == ".json") files.push_back(e.path());
  EXPECT_GE(files.size(), 4u);
  std::set<std::string> forms;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    EXPECT_NO_THROW(loadSceneFile(f.string()));
    // Each example uses rotation forms; together they show every one.
    const json doc = json::parse(std::ifstream(f));
    for (const auto& m : doc.at("meshes"))
      if (m.contains("orientation"))
        for (const auto& [k, v] : m.at("orientation").items()) forms.insert(k);
    if (doc.contains("flythrough"))
      for (const auto& k : doc.at("flythrough").at("keys"))
        for (const auto& [key, v] : k.at("orientation").items()) forms.insert(key);
  }
  EXPECT_EQ(forms, (std::set<std::string>{"quat_wxyz", "matrix", "axis_angle", "rotvec", "euler", "look_at"}));
}

TEST(SceneJson, AxesSceneMarksEachAxis) {
  const Scene s = loadSceneFile(std::string(ORBIT_SCENES_DIR) + "/axes.json");
  // For each axis: the one mesh out along it, its shape and its dominant colour channel.
  const struct {
    Vec3 dir;
    const char* source;
    int channel;
  } axes[] = {{{1, 0, 0}, "builtin:cube", 0}, {{0, 1, 0}, "builtin:sphere", 1}, {{0, 0, 1}, "builtin:torus", 2}};
  for (const auto& a : axes) {
    int found = 0;
    for (const MeshInstance& m : s.meshes) {
      const double along = m.position.x * a.dir.x + m.position.y * a.dir.y + m.position.z * a.dir.z;
      if (along < 1.0) continue;
      ++found;
      EXPECT_LT(maxAbsDiff(m.position, 2.5 * a.dir), 1e-12);
      EXPECT_EQ(m.source, a.source);
      ASSERT_TRUE(m.color.has_value());
      for (int c = 0; c < 3; ++c) {
        if (c != a.channel) {
          EXPECT_GT((*m.color)[a.channel], (*m.color)[c] + 0.5f) << a.source;
        }
      }
      EXPECT_LT(m.scale, 0.6);
    }
    EXPECT_EQ(found, 1) << a.source;
  }
  EXPECT_EQ(s.meshes[0].position, Vec3(0, 0, 0));
  ASSERT_TRUE(s.camera.target.has_value());
  EXPECT_EQ(*s.camera.target, Vec3(0, 0, 0));
}

// --- The default scene -----------------------------------------------------------------------

TEST(DefaultScene, IsAnAttractiveBuiltinScene) {
  const Scene s = defaultScene();
  ASSERT_GE(s.meshes.size(), 3u);
  bool teapot = false;
  std::set<std::array<float, 3>> colors;
  for (const MeshInstance& m : s.meshes) {
    EXPECT_TRUE(startsWith(m.source, "builtin:")) << m.source;  // runs from any folder
    teapot = teapot || m.source == "builtin:teapot";
    ASSERT_TRUE(m.color.has_value());
    colors.insert({m.color->r, m.color->g, m.color->b});
  }
  EXPECT_TRUE(teapot);
  EXPECT_EQ(colors.size(), s.meshes.size());  // distinct colours
  EXPECT_EQ(s.meshes[0].source, "builtin:teapot");
  EXPECT_EQ(s.meshes[0].position, Vec3(0, 0, 0));
  EXPECT_EQ(s.camera.azimuthDeg, 30.0);
  EXPECT_EQ(s.camera.elevationDeg, 20.0);
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.render.width, 1024u);
  EXPECT_EQ(s.render.height, 768u);
  EXPECT_EQ(s.render.samples, 4u);
  EXPECT_TRUE(s.flythrough.has_value());  // so `orbit flythrough` runs with no files
}

TEST(DefaultScene, IsTheRotationsItsTextStates) {
  const Scene b = defaultScene();
  // Its teapot is turned -30° about +Y, its torus tilted 60° about +X.
  EXPECT_LT(rotationDiff(b.meshes[0].orientation, fromAxisAngle(Vec3(0, 1, 0), -30 * kDeg)), 1e-15);
  EXPECT_LT(rotationDiff(b.meshes[1].orientation, fromAxisAngle(Vec3(1, 0, 0), 60 * kDeg)), 1e-15);
}

}  // namespace scene_json_test
