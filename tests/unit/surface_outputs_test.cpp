// The surface outputs' files without a GPU: float EXR and 16-bit grey PNG round trips (values
// bit for bit, +inf included), their errors, and render/surface_outputs.hpp's parsing, limits,
// names and encodings from hand-made maps, checked against the formulas of its header written
// out here (round(depth·S), round(255·(n·0.5 + 0.5)), C⁻¹·n in camera space).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <stb_image.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "base/error.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "render/surface_outputs.hpp"
#include "scene/scene.hpp"

namespace {

using orbit::InputError;
namespace image = orbit::image;
namespace render = orbit::render;

constexpr float kInf = std::numeric_limits<float>::infinity();

std::uint32_t bits(float f) {
  std::uint32_t b = 0;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

/// Surface options as the command line's parser would give them (cli/output_options.hpp).
render::SurfaceOptions surface(render::OutputSet outputs, bool rayDepth, bool cameraNormals,
                               std::optional<double> depthPngScale) {
  render::SurfaceOptions o;
  o.outputs = outputs;
  o.rayDepth = rayDepth;
  o.cameraNormals = cameraNormals;
  o.depthPngScale = depthPngScale;
  return o;
}

TEST(Exr, RoundTripsFloatsBitForBitWithInfinityAndStridedChannels) {
  const std::uint32_t w = 37, h = 5;  // odd sizes, fewer rows than a ZIP block
  std::vector<float> z(w * h), xyz(3 * w * h);
  for (std::size_t i = 0; i < z.size(); ++i) {
    z[i] = i % 7 == 0 ? kInf : std::ldexp(float(i) * 1.37f + 0.001f, int(i % 9) - 4);
    for (int c = 0; c < 3; ++c) xyz[3 * i + c] = std::sin(float(i * 3 + c)) * 1e-3f * float(c + 1);
  }
  const image::ExrChannelView depth{"Z", z.data(), 1};
  for (const char* name : {"none", "rle", "zip"}) {  // every compression is lossless
    const image::ExrCompression compression = image::parseExrCompression(name, "--exr-compression");
    const image::ExrImage e = image::decodeExr(image::encodeExr(w, h, {&depth, 1}, compression));
    for (std::size_t i = 0; i < z.size(); ++i)
      ASSERT_EQ(bits(e.channel("Z")->values[i]), bits(z[i])) << name << " " << i;
  }
  EXPECT_THROW(image::parseExrCompression("piz", "--exr-compression"), InputError);
  const image::ExrImage a = image::decodeExr(image::encodeExr(w, h, {&depth, 1}));
  ASSERT_EQ(a.width, w);
  ASSERT_EQ(a.height, h);
  ASSERT_EQ(a.channels.size(), 1u);
  ASSERT_NE(a.channel("Z"), nullptr);
  for (std::size_t i = 0; i < z.size(); ++i) EXPECT_EQ(bits(a.channel("Z")->values[i]), bits(z[i])) << i;

  const image::ExrChannelView normal[3] = {{"X", xyz.data(), 3}, {"Y", xyz.data() + 1, 3}, {"Z", xyz.data() + 2, 3}};
  const image::ExrImage b = image::decodeExr(image::encodeExr(w, h, normal));
  ASSERT_EQ(b.channels.size(), 3u);
  for (std::size_t i = 0; i < z.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(bits(b.channel(std::string(1, "XYZ"[c]))->values[i]), bits(xyz[3 * i + c])) << i << " " << c;
  EXPECT_EQ(b.channel("W"), nullptr);
}

TEST(Exr, BadDataIsAnInputErrorNamingIt) {
  const std::vector<float> z(16, 1.0f);
  const image::ExrChannelView depth{"Z", z.data(), 1};
  std::vector<std::uint8_t> bytes = image::encodeExr(4, 4, {&depth, 1});
  bytes.resize(bytes.size() / 2);
  EXPECT_THROW(image::decodeExr(bytes, "half.exr"), InputError);
  try {
    image::decodeExr(bytes, "half.exr");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("half.exr: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
  const std::vector<std::uint8_t> text = {'n', 'o', 't', ' ', 'e', 'x', 'r'};
  EXPECT_THROW(image::decodeExr(text, "text.exr"), InputError);
  EXPECT_THROW(image::readExr("/nonexistent/x.exr"), InputError);
  EXPECT_THROW(image::encodeExr(0, 4, {&depth, 1}), InputError);
}

TEST(Gray16Png, RoundTripsEveryValueAndRefusesOtherPngs) {
  std::vector<std::uint16_t> v(256 * 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint16_t>(i * 257 + (i % 3));
  v[0] = 0;
  v[1] = 65535;
  const std::vector<std::uint8_t> bytes = image::encodeGray16Png(256, 3, v);
  // The header, read by hand: bit depth 16, colour type 0 (grey).
  ASSERT_GT(bytes.size(), 26u);
  EXPECT_EQ(bytes[24], 16);
  EXPECT_EQ(bytes[25], 0);
  const image::Gray16Image back = image::decodeGray16Png(bytes);
  EXPECT_EQ(back.width, 256u);
  EXPECT_EQ(back.height, 3u);
  EXPECT_EQ(back.values, v);
  // An independent decoder (stb_image, not libpng) reads the same samples: the byte order on
  // disk is PNG's, not this machine's.
  int w = 0, h = 0, channels = 0;
  const std::unique_ptr<stbi_us, void (*)(void*)> theirs(
      stbi_load_16_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 1), stbi_image_free);
  ASSERT_NE(theirs, nullptr) << stbi_failure_reason();
  EXPECT_EQ(w, 256);
  EXPECT_EQ(h, 3);
  EXPECT_EQ(channels, 1);
  EXPECT_TRUE(std::equal(v.begin(), v.end(), theirs.get()));
  // An 8-bit RGB PNG is not a mask.
  const std::vector<std::uint8_t> rgb = image::encodePng(image::Image(4, 4));
  EXPECT_THROW(image::decodeGray16Png(rgb, "colour.png"), InputError);
  EXPECT_THROW(image::encodeGray16Png(2, 2, std::vector<std::uint16_t>(3)), std::invalid_argument);
}

TEST(SurfaceOutputs, RefusesADepthScaleThatCouldOverflowAndTooManyMeshesForAMask) {
  render::SurfaceOptions o = surface({.depth = true, .mask = true}, false, false, 1000.0);
  // 400x300 at fx = fy = 200: the corner's ray is sqrt(1 + 1 + 0.75²) = 1.60 times its axis depth.
  orbit::camera::Intrinsics k;
  k.width = 400;
  k.height = 300;
  k.fx = k.fy = 200;
  k.cx = 200;
  k.cy = 150;
  EXPECT_NO_THROW(render::checkSurfaceLimits(o, 65.535, k, 3));  // 65535 exactly
  EXPECT_THROW(render::checkSurfaceLimits(o, 65.536, k, 3), InputError);
  EXPECT_NO_THROW(render::checkSurfaceLimits(o, 1.0, k, 65535));
  EXPECT_THROW(render::checkSurfaceLimits(o, 1.0, k, 65536), InputError);
  o.rayDepth = true;
  const double corner = std::sqrt(1.0 + 1.0 + 0.75 * 0.75);
  EXPECT_NO_THROW(render::checkSurfaceLimits(o, 65.535 / corner - 1e-6, k, 3));
  EXPECT_THROW(render::checkSurfaceLimits(o, 65.535 / corner + 1e-3, k, 3), InputError);
  o.depthPngScale.reset();
  EXPECT_NO_THROW(render::checkSurfaceLimits(o, 1e30, k, 3));
}

TEST(SurfaceOutputs, NamesEveryFileAfterTheColourFrame) {
  const render::SurfaceOptions o = surface({.depth = true, .normal = true, .mask = true}, false, false, 1000.0);
  EXPECT_EQ(
      render::framePaths("out/frame_0007.png", o),
      (std::vector<std::string>{"out/frame_0007.png", "out/frame_0007.depth.exr", "out/frame_0007.depth.png",
                                "out/frame_0007.normal.exr", "out/frame_0007.normal.png", "out/frame_0007.mask.png"}));
  EXPECT_EQ(render::depthFileFor("frame_0007.png", o), "frame_0007.depth.png");
  EXPECT_EQ(render::maskFileFor("frame_0007.png", o), "frame_0007.mask.png");
  const render::SurfaceOptions exr = surface({.depth = true}, false, false, std::nullopt);
  EXPECT_EQ(render::depthFileFor("frame_0007.png", exr), "frame_0007.depth.exr");
  EXPECT_EQ(render::maskFileFor("frame_0007.png", exr), "");
}

/// Two by two: a surface of object 1 seen head-on, nothing, object 2, object 1 again.
image::SurfaceMaps handMadeMaps() {
  image::SurfaceMaps m;
  m.width = 2;
  m.height = 2;
  m.id = {1, 0, 2, 1};
  const float s = 1.0f / std::sqrt(3.0f);
  m.texels = {1, 0, 0, 2.5f, 0, 0, 0, kInf, 0, 0, -1, 0.0004f, s, -s, s, 65.5f};  // normal, depth
  return m;
}

TEST(SurfaceOutputs, EncodesDepthNormalsAndIdsAsTheHeaderStates) {
  const image::SurfaceMaps maps = handMadeMaps();
  // The camera turned 90° about +y: its x axis (right) is world -z, its z axis (backward) world +x.
  const orbit::math::Quat camera = glm::angleAxis(M_PI / 2, glm::dvec3(0, 1, 0));
  const render::SurfaceOptions o = surface({.depth = true, .normal = true, .mask = true}, false, true, 1000.0);
  const std::vector<render::EncodedFile> files = render::encodeSurfaceFiles("d/f.png", maps, camera, o);
  ASSERT_EQ(files.size(), 5u);
  EXPECT_EQ(files[0].path, "d/f.depth.exr");
  const image::ExrImage depth = image::decodeExr(files[0].bytes);
  EXPECT_EQ(depth.channel("Z")->values, (std::vector<float>{2.5f, kInf, 0.0004f, 65.5f}));
  EXPECT_EQ(image::decodeGray16Png(files[1].bytes).values, (std::vector<std::uint16_t>{2500, 0, 0, 65500}));
  const image::ExrImage normals = image::decodeExr(files[2].bytes);
  const glm::dvec3 right(0, 0, -1), up(0, 1, 0), back(1, 0, 0);  // the camera's axes in the world
  for (std::size_t i = 0; i < 4; ++i) {
    const glm::dvec3 w(maps.texels[4 * i], maps.texels[4 * i + 1], maps.texels[4 * i + 2]);
    EXPECT_NEAR(normals.channel("X")->values[i], glm::dot(w, right), 1e-6) << i;
    EXPECT_NEAR(normals.channel("Y")->values[i], glm::dot(w, up), 1e-6) << i;
    EXPECT_NEAR(normals.channel("Z")->values[i], glm::dot(w, back), 1e-6) << i;
  }
  const image::Image png = image::decodePng(files[3].bytes);
  const auto expectRgb = [&png](std::size_t i, int r, int g, int b) {
    EXPECT_EQ(int(png.rgba[4 * i]), r) << i;
    EXPECT_EQ(int(png.rgba[4 * i + 1]), g) << i;
    EXPECT_EQ(int(png.rgba[4 * i + 2]), b) << i;
  };
  expectRgb(0, 128, 128, 255);  // world +x is the camera's +z: (0, 0, 1)·0.5 + 0.5
  expectRgb(1, 0, 0, 0);        // nothing seen: black
  expectRgb(2, 255, 128, 128);  // world -z is the camera's +x
  EXPECT_EQ(image::decodeGray16Png(files[4].bytes).values, (std::vector<std::uint16_t>{1, 0, 2, 1}));
}

TEST(SurfaceOutputs, ADepthPastTheScaleIsAnErrorNeverAClip) {
  image::SurfaceMaps maps = handMadeMaps();
  maps.texels[15] = 70.0f;  // pixel 3's depth: 70000 at 1000 per unit
  const render::SurfaceOptions o = surface({.depth = true}, false, false, 1000.0);
  try {
    render::encodeSurfaceFiles("f.png", maps, orbit::math::Quat(1, 0, 0, 0), o);
    ADD_FAILURE() << "no error";
  } catch (const orbit::InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("f.depth.png: depth 70 at pixel (1, 1)"), std::string::npos) << e.what();
  }
}

TEST(SurfaceOutputs, ObjectsJsonNamesEveryMeshEntryInOrder) {
  orbit::scene::Scene scene;
  scene.meshes.resize(2);
  scene.meshes[0].source = "/data/models/bunny.obj";
  scene.meshes[1].source = "builtin:teapot";
  const nlohmann::json j = nlohmann::json::parse(render::objectsJson(scene));
  EXPECT_EQ(j["background"], 0);
  ASSERT_EQ(j["objects"].size(), 2u);
  EXPECT_EQ(j["objects"][0],
            nlohmann::json({{"id", 1}, {"name", "bunny"}, {"source", "/data/models/bunny.obj"}, {"index", 0}}));
  EXPECT_EQ(j["objects"][1]["id"], 2);
  EXPECT_EQ(j["objects"][1]["name"], "teapot");
}

}  // namespace
