// glTF files as a user renders them. Animations: a square whose node turns by a CUBICSPLINE rotation
// channel (uneven key intervals, tangents that matter) and moves by a LINEAR translation, in a
// .glb the test writes. `orbit flythrough` of a scene with no fly-through renders the animation's
// whole span at --fps from the scene's camera; every frame's depth map, unprojected through the
// pose and intrinsics transforms.json exports, lies on the plane the specification's formulas
// (tests/support/spec_interpolation.hpp) put the square in at that frame's time. And `orbit render
// --time`, `--animation none`, and a turntable on the animation's clock. Samplers: a strip whose
// texture coordinates run from -1 to 2 over a 2x1 texture (red, green), seen straight on, shows
// at known places the texel that REPEAT, CLAMP_TO_EDGE and MIRRORED_REPEAT each pick, and at the
// texels' boundary a blend with LINEAR and a pure texel with NEAREST.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "gltf_builder.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "nerf_camera.hpp"
#include "orbit_process.hpp"
#include "spec_interpolation.hpp"
#include "temp_dir.hpp"

namespace gltf_cli_test {

namespace fs = std::filesystem;
using orbit::math::Interpolation;
using orbit::math::Quat;
using orbit::math::QuatTrack;
using orbit::math::Vec3;
using orbit::math::Vec3Track;
using orbit::testing::Builder;
using orbit::testing::json;
using orbit::testing::ProcessResult;
using orbit::testing::readFile;

ProcessResult orbit(std::vector<std::string> args) { return orbit::testing::runOrbit(std::move(args)); }

constexpr double kHalf = 2.0;  // the square's half-width, in its node's xy plane, facing +z

Quat axisAngle(double deg, Vec3 axis) { return glm::angleAxis(glm::radians(deg), glm::normalize(axis)); }

/// The rotation channel: four keys 0.4, 0.1 and 0.8 s apart, each with in- and out-tangents.
QuatTrack rotationTrack() {
  QuatTrack t{Interpolation::CubicSpline, {0.0, 0.4, 0.5, 1.3}, {}};
  const Quat keys[] = {axisAngle(25, {1, 0, 0}), -axisAngle(-30, {0, 1, 0.2}), axisAngle(15, {1, 1, 0}),
                       axisAngle(-20, {1, -0.5, 0.3})};
  const Quat tangents[] = {Quat(0.1, 0.4, -0.2, 0.0), Quat(0.0, -0.6, 0.5, 0.1), Quat(-0.2, 0.3, 0.8, 0.0),
                           Quat(0.1, -0.5, 0.2, 0.3), Quat(0.0, 0.2, -0.4, 0.1), Quat(0.3, 0.1, 0.1, -0.2),
                           Quat(0.0, -0.3, 0.2, 0.0), Quat(0.2, 0.2, -0.1, 0.1)};
  for (int k = 0; k < 4; ++k) t.values.insert(t.values.end(), {tangents[2 * k], keys[k], tangents[2 * k + 1]});
  return t;
}

Vec3Track translationTrack() { return {Interpolation::Linear, {0.0, 0.9}, {{0.2, -0.1, -0.6}, {-0.3, 0.2, 0.4}}}; }

/// The tracks as the file stores them: floats, rotation keys made unit (the loader's rule).
QuatTrack stored(QuatTrack t) {
  for (double& x : t.times) x = double(float(x));
  for (std::size_t i = 0; i < t.values.size(); ++i) {
    Quat& q = t.values[i];
    q = Quat(double(float(q.w)), double(float(q.x)), double(float(q.y)), double(float(q.z)));
    if (i % 3 == 1) q = glm::normalize(q);
  }
  return t;
}
Vec3Track stored(Vec3Track t) {
  for (double& x : t.times) x = double(float(x));
  for (Vec3& v : t.values) v = Vec3(glm::vec3(v));
  return t;
}

/// Animation 0 of the file: rotationTrack() (CUBICSPLINE) and `translation` (LINEAR) on `node`.
void animate(Builder& b, int node, const std::string& name, const Vec3Track& translation) {
  const QuatTrack r = rotationTrack();
  std::vector<float> rv, tv;
  for (const Quat& q : r.values) rv.insert(rv.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});  // [x, y, z, w]
  for (const Vec3& v : translation.values) tv.insert(tv.end(), {float(v.x), float(v.y), float(v.z)});
  const auto times = [](const std::vector<double>& t) { return std::vector<float>(t.begin(), t.end()); };
  const int rIn = b.add<float>(times(r.times), orbit::testing::kFloat, "SCALAR");
  const int rOut = b.add<float>(rv, orbit::testing::kFloat, "VEC4");
  const int tIn = b.add<float>(times(translation.times), orbit::testing::kFloat, "SCALAR");
  const int tOut = b.add<float>(tv, orbit::testing::kFloat, "VEC3");
  b.doc["animations"] = {
      {{"name", name},
       {"samplers",
        {{{"input", rIn}, {"output", rOut}, {"interpolation", "CUBICSPLINE"}}, {{"input", tIn}, {"output", tOut}}}},
       {"channels",
        {{{"sampler", 0}, {"target", {{"node", node}, {"path", "rotation"}}}},
         {{"sampler", 1}, {"target", {{"node", node}, {"path", "translation"}}}}}}}};
}

/// The square (two triangles, normals +z, two-sided) under one node animated by both tracks.
std::string animatedSquare() {
  Builder b;
  const float h = float(kHalf);
  const int pos = b.add<float>({-h, -h, 0, h, -h, 0, h, h, 0, -h, h, 0}, orbit::testing::kFloat, "VEC3");
  const int nrm = b.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, orbit::testing::kFloat, "VEC3");
  const int idx = b.add<std::uint16_t>({0, 1, 2, 0, 2, 3}, orbit::testing::kU16, "SCALAR");
  // Two-sided: the animation turns its back to the camera in some frames, which must still see it.
  b.doc["materials"] = {{{"doubleSided", true}}};
  b.doc["meshes"] = {
      {{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}, {"material", 0}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  animate(b, 0, "sway", translationTrack());
  return b.glb();
}

/// The square at rest (node 0) and a camera (node 1, "cam") that the two tracks move.
std::string animatedCamera() {
  Builder b;
  const float h = float(kHalf);
  const int pos = b.add<float>({-h, -h, 0, h, -h, 0, h, h, 0, -h, h, 0}, orbit::testing::kFloat, "VEC3");
  const int idx = b.add<std::uint16_t>({0, 1, 2, 0, 2, 3}, orbit::testing::kU16, "SCALAR");
  b.doc["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}}}}}};
  b.doc["cameras"] = {{{"type", "perspective"}, {"name", "cam"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}, {{"camera", 0}, {"translation", {0, 0, 6}}}};
  b.doc["scenes"] = {{{"nodes", {0, 1}}}};
  animate(b, 1, "", Vec3Track{Interpolation::Linear, {0.0, 0.9}, {{0, 0, 6}, {1, 0.5, 7}}});
  return b.glb();
}

class GltfCli : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_.write("square.glb", animatedSquare());
    temp_.write("scene.json", R"({"meshes": [{"mesh": "square.glb"}],
      "camera": {"target": [0, 0, 0], "distance": 7, "azimuth_deg": 10, "elevation_deg": 8},
      "render": {"width": 80, "height": 60, "samples": 1}})");
  }
  orbit::testing::TempDir temp_{"orbit-gltf-animation"};
  fs::path dir_ = temp_.path();
};

TEST_F(GltfCli, FlythroughFramesPutTheSquareWhereTheSpecificationsCubicSplineSays) {
  const fs::path out = dir_ / "fly";
  const ProcessResult r = orbit({"flythrough", (dir_ / "scene.json").string(), "-o", out.string(), "--fps", "10",
                                 "--outputs", "color,depth", "--poses", "nerf", "--quiet"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  const nlohmann::json nerf = nlohmann::json::parse(readFile(out / "transforms.json"));
  // The animation spans 0 to 1.3 s: frames at 0, 0.1, ..., 1.3.
  ASSERT_EQ(nerf["frames"].size(), 14u);
  const QuatTrack rotation = stored(rotationTrack());
  const Vec3Track translation = stored(translationTrack());
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t k = 0; k < 14; ++k) {
    const double time = double(k) / 10.0;
    const orbit::testing::Camera camera = orbit::testing::cameraOf(nerf, nerf["frames"][k]);
    const glm::dmat3 turn = glm::mat3_cast(orbit::testing::specRotation(rotation, time));
    const Vec3 origin = orbit::testing::specVector(translation, time), normal = turn * Vec3(0, 0, 1);
    const orbit::image::ExrImage exr = orbit::image::readExr((out / ("frame_" + std::string(k < 10 ? "000" : "00") +
                                                                     std::to_string(k) + ".depth.exr"))
                                                                 .string());
    const orbit::image::ExrChannel* z = exr.channel("Z");
    ASSERT_NE(z, nullptr);
    for (std::uint32_t v = 0; v < exr.height; v += 3)
      for (std::uint32_t u = 0; u < exr.width; u += 3) {
        const Vec3 ray = camera.ray(u, v);
        const double depth = glm::dot(origin - camera.eye, normal) / glm::dot(ray, normal);
        const Vec3 local = glm::transpose(turn) * (camera.eye + depth * ray - origin);
        if (std::abs(local.x) > kHalf - 0.1 || std::abs(local.y) > kHalf - 0.1) continue;  // off or at its edge
        const double got = z->values[std::size_t(v) * exr.width + u];
        worst = std::max(worst, std::abs(got - depth));
        ++checked;
      }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, 2e-4) << "the depth maps leave the plane of the specification's pose";
}

TEST_F(GltfCli, AFlythroughFollowingAnAnimatedCameraExportsTheSpecificationsPoses) {
  // `orbit flythrough --camera cam`: frame k at t = k/10 is taken from the camera node where
  // the CUBICSPLINE rotation and the LINEAR translation put it; transforms.json's camera-to-world
  // matrices (OpenGL camera axes, glTF's own) hold those, to 1e-9. The scene file places the
  // file moved and turned: the poses are the node's, then the entry's placement.
  temp_.write("camera.glb", animatedCamera());
  temp_.write("placed.json", R"({"meshes": [{"mesh": "camera.glb", "position": [1, -2, 0.5],
    "orientation": {"axis_angle": {"axis": [0, 1, 0], "angle_deg": 90}}}],
    "render": {"width": 64, "height": 48, "samples": 1}})");
  const fs::path out = dir_ / "camera-fly";
  const ProcessResult r = orbit({"flythrough", (dir_ / "placed.json").string(), "-o", out.string(), "--camera", "cam",
                                 "--fps", "10", "--poses", "nerf", "--quiet"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json nerf = nlohmann::json::parse(readFile(out / "transforms.json"));
  ASSERT_EQ(nerf["frames"].size(), 14u);
  EXPECT_NEAR(nerf["camera_angle_x"].get<double>(), 2 * std::atan(std::tan(0.4) * 64.0 / 48.0), 1e-12);
  const QuatTrack rotation = stored(rotationTrack());
  const Vec3Track translation = stored(Vec3Track{Interpolation::Linear, {0.0, 0.9}, {{0, 0, 6}, {1, 0.5, 7}}});
  const glm::dmat3 place = glm::mat3_cast(axisAngle(90, {0, 1, 0}));
  const Vec3 shift(1, -2, 0.5);
  double worst = 0;
  for (std::size_t k = 0; k < 14; ++k) {
    const double time = double(k) / 10.0;
    const glm::dmat3 turn = place * glm::mat3_cast(orbit::testing::specRotation(rotation, time));
    const Vec3 eye = place * orbit::testing::specVector(translation, time) + shift;
    const nlohmann::json& m = nerf["frames"][k]["transform_matrix"];
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) worst = std::max(worst, std::abs(m[row][col].get<double>() - turn[col][row]));
      worst = std::max(worst, std::abs(m[row][3].get<double>() - eye[row]));
    }
  }
  EXPECT_LT(worst, 1e-9);
  // --camera places the camera: with --azimuth it is refused, and a camera the file lacks too.
  const ProcessResult both = orbit({"flythrough", (dir_ / "placed.json").string(), "-o", (dir_ / "x").string(),
                                    "--camera", "cam", "--azimuth", "30"});
  EXPECT_EQ(both.exitStatus, 2);
  const ProcessResult missing = orbit({"flythrough", (dir_ / "placed.json").string(), "-o", (dir_ / "x").string(),
                                       "--camera", "side"});
  EXPECT_EQ(missing.exitStatus, 2);
  EXPECT_NE(missing.err.find("has no camera of that name or number (it has 0 'cam')"), std::string::npos)
      << missing.err;
}

TEST_F(GltfCli, RenderAtATimeAndWithoutTheAnimationAndATurntableOnItsClock) {
  // --time 0.45 is the frame the animation gives then; --animation none the node at rest, which
  // differs from both; a turntable takes as many frames as the clock gives.
  const auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args{"render", (dir_ / "scene.json").string(), "-o", (dir_ / name).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err, "") << name;
    return orbit::image::readPng((dir_ / name).string());
  };
  const orbit::image::Image start = render("start.png", {});
  const orbit::image::Image later = render("later.png", {"--time", "0.45"});
  const orbit::image::Image rest = render("rest.png", {"--animation", "none"});
  const orbit::image::Image byName = render("by-name.png", {"--animation", "sway", "--time", "0.45"});
  EXPECT_EQ(byName, later);
  EXPECT_NE(later, start);
  EXPECT_NE(rest, start);  // at time 0 the keys turn it by 25 degrees
  // Out of range and unknown choices are one line each.
  const ProcessResult missing = orbit({"render", (dir_ / "scene.json").string(), "-o", (dir_ / "x.png").string(),
                                       "--animation", "jump"});
  EXPECT_EQ(missing.exitStatus, 2);
  EXPECT_NE(missing.err.find("animation (meshes[0]) 'jump': " + (dir_ / "square.glb").string() +
                             " has no animation of that name or number (it has 0 'sway')"),
            std::string::npos)
      << missing.err;
  const fs::path turn = dir_ / "turn";
  const ProcessResult t = orbit({"turntable", (dir_ / "scene.json").string(), "-o", turn.string(), "--fps", "5",
                                 "--poses", "nerf", "--quiet"});
  ASSERT_EQ(t.exitStatus, 0) << t.err;
  EXPECT_EQ(nlohmann::json::parse(readFile(turn / "transforms.json"))["frames"].size(), 7u);  // 0, 0.2, ..., 1.2
}

/// The strip x in [-1.5, 1.5], y in [-0.5, 0.5] facing +z, u = x + 0.5, its texture 2x1 (red,
/// green) sampled with `sampler` (glTF's numbers).
std::string texturedStrip(const json& sampler) {
  Builder b;
  const int pos = b.add<float>({-1.5f, -0.5f, 0, 1.5f, -0.5f, 0, 1.5f, 0.5f, 0, -1.5f, 0.5f, 0}, orbit::testing::kFloat,
                               "VEC3");
  const int nrm = b.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, orbit::testing::kFloat, "VEC3");
  const int uv = b.add<float>({-1, 1, 2, 1, 2, 0, -1, 0}, orbit::testing::kFloat, "VEC2");
  const int idx = b.add<std::uint16_t>({0, 1, 2, 0, 2, 3}, orbit::testing::kU16, "SCALAR");
  b.doc["meshes"] = {{{"primitives",
                       {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
                         {"indices", idx},
                         {"material", 0}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  orbit::image::Image texture(2, 1);
  const std::uint8_t texels[8] = {255, 0, 0, 255, 0, 255, 0, 255};
  std::copy(texels, texels + 8, texture.rgba.begin());
  const std::vector<std::uint8_t> png = orbit::image::encodePng(texture, {true, 1});
  b.doc["images"] = {{{"uri", "data:image/png;base64," + orbit::testing::base64(png)}}};
  b.doc["samplers"] = json::array({sampler});  // not {sampler}: clang makes that the object itself
  b.doc["textures"] = {{{"source", 0}, {"sampler", 0}}};
  b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  return b.text();
}

enum class Seen { Red, Green, Blend, Other };

Seen seen(const orbit::image::Image& picture, double x) {
  // Camera on +z at distance 4, 40° vertical field of view, 160x80: 27.47 pixels per unit.
  const double perUnit = 40.0 / (4.0 * std::tan(glm::radians(20.0)));
  const auto column = static_cast<std::uint32_t>(std::floor(80.0 + x * perUnit));
  const std::uint8_t* p = picture.pixel(column, 40);
  // Lit head on, the texels saturate with the highlight's white: red is (255, ~120, ~120).
  const double r = p[0], g = p[1];
  if (r - g > 80) return Seen::Red;
  if (g - r > 80) return Seen::Green;
  if (std::abs(r - g) < 30 && std::min(r, g) > 60) return Seen::Blend;
  return Seen::Other;
}

TEST_F(GltfCli, TextureSamplersFilterAndWrapAsTheFileSays) {
  temp_.write("strip.json", R"({"meshes": [{"mesh": "strip.gltf"}], "background": [0, 0, 0, 1],
    "lights": [{"direction": [0, 0, -1]}],
    "camera": {"target": [0, 0, 0], "distance": 4, "azimuth_deg": 0, "elevation_deg": 0, "fov_deg": 40},
    "render": {"width": 160, "height": 80, "samples": 1}})");
  const auto render = [&](const json& sampler) {
    temp_.write("strip.gltf", texturedStrip(sampler));
    const ProcessResult r = orbit({"render", (dir_ / "strip.json").string(), "-o", (dir_ / "strip.png").string()});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return orbit::image::readPng((dir_ / "strip.png").string());
  };
  constexpr int kNearest = 9728, kLinear = 9729, kClamp = 33071, kMirror = 33648, kRepeat = 10497;
  // x = -0.75 is u = -0.25, x = -1.25 is u = -0.75; x = 0.75 (u = 1.25) wraps too.
  struct Case {
    int wrap;
    Seen at075, at125, atPlus075;
  };
  for (const Case& c : {Case{kRepeat, Seen::Green, Seen::Red, Seen::Red}, Case{kClamp, Seen::Red, Seen::Red, Seen::Green},
                        Case{kMirror, Seen::Red, Seen::Green, Seen::Green}}) {
    const orbit::image::Image p = render({{"magFilter", kNearest}, {"minFilter", kNearest}, {"wrapS", c.wrap}});
    EXPECT_EQ(seen(p, -0.75), c.at075) << "wrap " << c.wrap;
    EXPECT_EQ(seen(p, -1.25), c.at125) << "wrap " << c.wrap;
    EXPECT_EQ(seen(p, 0.75), c.atPlus075) << "wrap " << c.wrap;
    EXPECT_EQ(seen(p, 0.25), Seen::Green) << "wrap " << c.wrap;  // inside [0, 1]: u = 0.75
  }
  // At u = 0.5, between the two texels: LINEAR blends them, NEAREST picks one.
  EXPECT_EQ(seen(render({{"magFilter", kLinear}}), 0.0), Seen::Blend);
  // Column 80's centre is x = +0.018, u = 0.518: the green texel's.
  EXPECT_EQ(seen(render({{"magFilter", kNearest}}), 0.0), Seen::Green);
  // A wrap mode the specification does not have is refused, naming the sampler.
  temp_.write("strip.gltf", texturedStrip({{"wrapT", 12345}}));
  const ProcessResult bad = orbit({"render", (dir_ / "strip.json").string(), "-o", (dir_ / "bad.png").string()});
  EXPECT_EQ(bad.exitStatus, 2);
  EXPECT_NE(bad.err.find("strip.gltf: samplers[0].wrapT: 12345 is not a wrap mode"), std::string::npos) << bad.err;
}

TEST_F(GltfCli, VertexColoursMultiplyTheMaterialAndBlendAcrossTriangles) {
  // The strip again, untextured, white, its left vertices red and its right ones blue as
  // normalized 8-bit COLOR_0: red at the left, blue at the right, both halfway. A second
  // primitive of the same mesh, above it, has no colours: white (the loader fills them in). The
  // mask is written too: the surface pass draws the coloured mesh with its own pipelines.
  Builder b;
  const int pos = b.add<float>({-1.5f, -0.5f, 0, 1.5f, -0.5f, 0, 1.5f, 0.5f, 0, -1.5f, 0.5f, 0}, orbit::testing::kFloat,
                               "VEC3");
  const int nrm = b.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, orbit::testing::kFloat, "VEC3");
  const int col = b.add<std::uint8_t>({255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255, 255, 0, 0, 255},
                                      orbit::testing::kU8, "VEC4", true);
  const int idx = b.add<std::uint16_t>({0, 1, 2, 0, 2, 3}, orbit::testing::kU16, "SCALAR");
  const int above = b.add<float>({-1.5f, 0.7f, 0, 1.5f, 0.7f, 0, 1.5f, 1.7f, 0, -1.5f, 1.7f, 0},
                                 orbit::testing::kFloat, "VEC3");
  b.doc["meshes"] = {
      {{"primitives",
        {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"COLOR_0", col}}}, {"indices", idx}},
         {{"attributes", {{"POSITION", above}, {"NORMAL", nrm}}}, {"indices", idx}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  temp_.write("colored.gltf", b.text());
  temp_.write("colored.json", R"({"meshes": [{"mesh": "colored.gltf"}], "background": [0, 0, 0, 1],
    "lights": [{"direction": [0.6, 0, -1], "intensity": 0.8}],
    "camera": {"target": [0, 0.6, 0], "distance": 5, "azimuth_deg": 0, "elevation_deg": 0, "fov_deg": 40},
    "render": {"width": 160, "height": 120, "samples": 1}})");
  const ProcessResult r = orbit({"render", (dir_ / "colored.json").string(), "-o", (dir_ / "colored.png").string(),
                                 "--outputs", "color,mask"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const orbit::image::Image p = orbit::image::readPng((dir_ / "colored.png").string());
  // 40/(5 tan 20°) = 21.98 pixels per unit; the coloured strip's row is y = 0, 0.6 below the
  // target: row 60 + 13; the white one's y = 1.2: row 60 - 13.
  const double perUnit = 60.0 / (5.0 * std::tan(glm::radians(20.0)));
  const auto at = [&](double x, double y) {
    return p.pixel(static_cast<std::uint32_t>(80 + x * perUnit), static_cast<std::uint32_t>(60 - (y - 0.6) * perUnit));
  };
  const std::uint8_t *left = at(-1.3, 0), *right = at(1.3, 0), *middle = at(0, 0), *white = at(0, 1.2);
  const auto dump = [](const std::uint8_t* c) {
    return std::to_string(c[0]) + " " + std::to_string(c[1]) + " " + std::to_string(c[2]);
  };
  EXPECT_GT(left[0], std::max(left[1], left[2]) + 80) << "left is not red: " << dump(left);
  EXPECT_GT(right[2], std::max(right[0], right[1]) + 80) << "right is not blue: " << dump(right);
  EXPECT_GT(std::min(middle[0], middle[2]), middle[1] + 40) << "the middle is not red and blue: " << dump(middle);
  EXPECT_LT(std::abs(int(middle[0]) - int(middle[2])), 30) << dump(middle);
  EXPECT_LT(std::abs(int(white[0]) - int(white[2])), 8) << "the copy without colours is not white";
  EXPECT_LT(std::abs(int(white[0]) - int(white[1])), 8);
  EXPECT_GT(white[1], 60);
}

TEST_F(GltfCli, DoubleSidedDecidesWhetherABackFaceIsDrawn) {
  // Two open triangles facing +z (counter-clockwise seen from +z, normals +z): the left one's
  // material is one-sided (doubleSided false, glTF's default), the right one's two-sided. Seen
  // from the front both are drawn; from behind only the two-sided one, lit by the headlight as
  // its back's normal is turned to the viewer, and the surface pass agrees (the mask's id).
  Builder b;
  const int left = b.add<float>({-1.6f, -0.6f, 0, -0.2f, -0.6f, 0, -0.9f, 0.6f, 0}, orbit::testing::kFloat, "VEC3");
  const int right = b.add<float>({0.2f, -0.6f, 0, 1.6f, -0.6f, 0, 0.9f, 0.6f, 0}, orbit::testing::kFloat, "VEC3");
  const int nrm = b.add<float>({0, 0, 1, 0, 0, 1, 0, 0, 1}, orbit::testing::kFloat, "VEC3");
  b.doc["materials"] = {{{"name", "one-sided"}}, {{"name", "two-sided"}, {"doubleSided", true}}};
  b.doc["meshes"] = {{{"primitives",
                       {{{"attributes", {{"POSITION", left}, {"NORMAL", nrm}}}, {"material", 0}},
                        {{"attributes", {{"POSITION", right}, {"NORMAL", nrm}}}, {"material", 1}}}}}};
  b.doc["nodes"] = {{{"mesh", 0}}};
  b.doc["scenes"] = {{{"nodes", {0}}}};
  temp_.write("sides.gltf", b.text());
  temp_.write("sides.json", R"({"meshes": [{"mesh": "sides.gltf"}], "background": [0, 0, 0, 1],
    "camera": {"target": [0, 0, 0], "distance": 5, "elevation_deg": 0, "fov_deg": 40},
    "render": {"width": 160, "height": 120, "samples": 1}})");
  const double perUnit = 60.0 / (5.0 * std::tan(glm::radians(20.0)));
  struct Sides {
    orbit::image::Image color;
    orbit::image::Gray16Image mask;
  };
  const auto render = [&](const std::string& azimuth) {
    const fs::path out = dir_ / ("sides-" + azimuth + ".png");
    const ProcessResult r = orbit({"render", (dir_ / "sides.json").string(), "--azimuth", azimuth, "-o",
                                   out.string(), "--outputs", "color,mask"});
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    return Sides{orbit::image::readPng(out.string()),
                orbit::image::readGray16Png((dir_ / ("sides-" + azimuth + ".mask.png")).string())};
  };
  // The triangles' centroids, (-0.9, -0.2) and (0.9, -0.2), in the picture: from behind (azimuth
  // 180, the camera on -z) the camera's right is the world's -x.
  const auto column = [&](double worldX, bool behind) {
    return static_cast<std::uint32_t>(80 + (behind ? -worldX : worldX) * perUnit);
  };
  const auto row = static_cast<std::uint32_t>(60 + 0.2 * perUnit);
  const auto lit = [](const std::uint8_t* c) { return int(c[0]) + int(c[1]) + int(c[2]) > 120; };
  const Sides front = render("0"), back = render("180");
  for (const double x : {-0.9, 0.9}) {
    EXPECT_TRUE(lit(front.color.pixel(column(x, false), row))) << "seen from the front, x = " << x;
    EXPECT_EQ(front.mask.values[row * 160 + column(x, false)], 1) << x;
  }
  const std::uint8_t* culled = back.color.pixel(column(-0.9, true), row);
  EXPECT_EQ(int(culled[0]) + int(culled[1]) + int(culled[2]), 0) << "the one-sided back face was drawn";
  EXPECT_EQ(back.mask.values[row * 160 + column(-0.9, true)], 0);
  EXPECT_TRUE(lit(back.color.pixel(column(0.9, true), row))) << "the two-sided back face is not lit";
  EXPECT_EQ(back.mask.values[row * 160 + column(0.9, true)], 1);
}

}  // namespace gltf_cli_test
