// The raster pass end to end, in-process on lavapipe with the validation layer on (silent):
// orientation against docs/design.md's camera geometry, golden images of the default and example
// scenes, GPU-posed against CPU-posed vertices, determinism, and the real meshes of ../shared.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "golden.hpp"
#include "gpu_fixture.hpp"
#include "image/compare.hpp"
#include "image/png.hpp"
#include "image/quality.hpp"
#include "render_support.hpp"
#include "scene/default_scene.hpp"
#include "scene/scene_json.hpp"

namespace orbit::testing {
namespace render_test {

namespace fs = std::filesystem;
using math::Vec3;

class Render : public GpuTest {};

// ---------------------------------------------------------------------------------------------
// Orientation. Three markers of distinct colours: red cube at +X, green sphere at +Y, blue torus
// at +Z. Where each should land is worked out here from docs/design.md's formulas alone: the camera
// at d·(sin a cos e, sin e, cos a cos e) looking at the origin with the horizon level, right
// vector (cos a, 0, -sin a), up = right × forward; a point lands right of centre when it lies
// along +right and above centre when along +up.

enum Marker { kRed, kGreen, kBlue };
const Vec3 kMarkerAt[3] = {{2, 0, 0}, {0, 2, 0}, {0, 0, 2}};

scene::Scene markerScene() {
  scene::Scene s;
  const char* meshes[3] = {"builtin:cube", "builtin:sphere", "builtin:torus"};
  const glm::vec3 colors[3] = {{0.95f, 0.05f, 0.05f}, {0.05f, 0.9f, 0.05f}, {0.05f, 0.1f, 0.95f}};
  for (int m = 0; m < 3; ++m) {
    scene::MeshInstance i;
    i.source = meshes[m];
    i.position = kMarkerAt[m];
    i.scale = 0.35;
    i.color = colors[m];
    s.meshes.push_back(i);
  }
  s.camera.target = Vec3(0.0);
  s.camera.distance = 9.0;
  s.background = {0, 0, 0, 1};  // lights empty: the headlight keeps every marker lit
  s.render = {128, 128, 1};
  return s;
}

struct Centroid {
  double x = 0, y = 0;
  std::uint64_t count = 0;
};

// Mean position of the pixels whose dominant channel is the marker's, clearly.
Centroid find(const image::Image& im, Marker m) {
  Centroid c;
  for (std::uint32_t y = 0; y < im.height; ++y)
    for (std::uint32_t x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      const int mine = p[m], other = std::max(p[(m + 1) % 3], p[(m + 2) % 3]);
      if (mine < 40 || mine < 2 * other) continue;
      c.x += x + 0.5;
      c.y += y + 0.5;
      ++c.count;
    }
  if (c.count) c.x /= double(c.count), c.y /= double(c.count);
  return c;
}

struct Axes {
  Vec3 eye, right, up;
};

void expectMarkersWhereTheGeometrySays(const image::Image& im, const Axes& axes, const std::string& what) {
  for (int m = 0; m < 3; ++m) {
    const Vec3 toMarker = kMarkerAt[m] - axes.eye;
    const double side = glm::dot(toMarker, axes.right), rise = glm::dot(toMarker, axes.up);
    const Centroid c = find(im, Marker(m));
    ASSERT_GT(c.count, 4u) << what << ": marker " << m << " not found";
    const double dx = c.x - im.width / 2.0, dy = im.height / 2.0 - c.y;  // dy > 0: upper half
    if (std::abs(side) > 0.5) {
      EXPECT_GT(dx * side, 0.0) << what << ": marker " << m << " on the wrong side";
    }
    if (std::abs(rise) > 0.5) {
      EXPECT_GT(dy * rise, 0.0) << what << ": marker " << m << " on the wrong half";
    }
    if (std::abs(side) < 0.05) {
      EXPECT_LT(std::abs(dx), 4.0) << what << ": marker " << m << " should be centred";
    }
  }
}

TEST_F(Render, MarkersLandWhereTheCameraGeometryPutsThem) {
  for (double a : {0.0, 90.0, 180.0, 270.0})
    for (double e : {0.0, 45.0, -45.0, 89.9, -89.9}) {
      scene::Scene s = markerScene();
      s.camera.azimuthDeg = a;
      s.camera.elevationDeg = e;
      const double ar = math::radians(a), er = math::radians(e);
      Axes axes;
      axes.eye = 9.0 * Vec3(std::sin(ar) * std::cos(er), std::sin(er), std::cos(ar) * std::cos(er));
      axes.right = Vec3(std::cos(ar), 0.0, -std::sin(ar));
      axes.up = glm::cross(axes.right, -glm::normalize(axes.eye));
      const image::Image im = renderScene(context(), s);
      expectMarkersWhereTheGeometrySays(im, axes, "azimuth " + std::to_string(a) + " elevation " + std::to_string(e));
    }
}

TEST_F(Render, ZUpFramesTheMarkersAsBlendersFrontView) {
  // docs/design.md: with up +Z, azimuth 0 and elevation 0 put the camera on -Y looking toward +Y:
  // +X to the right, +Z up. Azimuth 90 (counter-clockwise seen from above, +Z) moves it to +X.
  scene::Scene s = markerScene();
  s.camera.up = Vec3(0, 0, 1);
  s.camera.azimuthDeg = 0.0;
  s.camera.elevationDeg = 0.0;
  expectMarkersWhereTheGeometrySays(renderScene(context(), s), {{0, -9, 0}, {1, 0, 0}, {0, 0, 1}}, "up +Z, azimuth 0");
  s.camera.azimuthDeg = 90.0;
  expectMarkersWhereTheGeometrySays(renderScene(context(), s), {{9, 0, 0}, {0, 1, 0}, {0, 0, 1}}, "up +Z, azimuth 90");
}

TEST_F(Render, ExplicitOrientationIsTheCameraToWorldRotation) {
  const double h = std::sqrt(0.5);
  struct Case {
    std::string q;
    Axes axes;  // C's columns worked out by hand: right = C·x, up = C·y, eye = 9·C·z
  };
  const Case cases[] = {
      {"1,0,0,0", {{0, 0, 9}, {1, 0, 0}, {0, 1, 0}}},
      {std::to_string(h) + ",0," + std::to_string(h) + ",0", {{9, 0, 0}, {0, 0, -1}, {0, 1, 0}}},   // Ry(90)
      {std::to_string(h) + "," + std::to_string(-h) + ",0,0", {{0, 9, 0}, {1, 0, 0}, {0, 0, -1}}},  // Rx(-90)
      {"0,0,0,1", {{0, 0, 9}, {-1, 0, 0}, {0, -1, 0}}},                                             // Rz(180)
  };
  for (const Case& c : cases) {
    scene::Scene s = markerScene();
    double q[4];
    ASSERT_EQ(std::sscanf(c.q.c_str(), "%lf,%lf,%lf,%lf", &q[0], &q[1], &q[2], &q[3]), 4);
    s.camera.orientation = glm::normalize(orbit::math::Quat(q[0], q[1], q[2], q[3]));  // w,x,y,z
    expectMarkersWhereTheGeometrySays(renderScene(context(), s), c.axes, "orientation " + c.q);
  }
}

// ---------------------------------------------------------------------------------------------
// Golden images: 128x128 renders of the default scene and every example scene, compared with a
// per-pixel tolerance and an allowed fraction of differing pixels. ORBIT_UPDATE_GOLDENS=1
// rewrites them (then look at them before committing).

constexpr int kGoldenTolerance = 8;
constexpr double kGoldenFraction = 0.01;

std::vector<std::pair<std::string, scene::Scene>> goldenScenes() {
  std::vector<std::pair<std::string, scene::Scene>> scenes{{"default", scene::defaultScene()}};
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(ORBIT_SOURCE_DIR "/scenes"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) scenes.emplace_back(f.stem().string(), scene::loadSceneFile(f.string()));
  for (auto& [name, s] : scenes) s.render.width = s.render.height = 128;
  return scenes;
}

TEST_F(Render, GoldenImages) {
  const auto scenes = goldenScenes();
  EXPECT_GE(scenes.size(), 4u) << "the default scene and at least three example scenes";
  for (const auto& [name, s] : scenes) {
    const testing::GoldenResult r =
        testing::checkAgainstGolden(renderScene(context(), s), ORBIT_SOURCE_DIR "/tests/golden/" + name + ".png",
                                    kGoldenTolerance, kGoldenFraction, ORBIT_TEST_OUTPUT_DIR);
    EXPECT_TRUE(r.passed) << name << ": " << r.message;
  }
}

// ---------------------------------------------------------------------------------------------

TEST_F(Render, GpuPosingAndCpuPosingGiveTheSameImage) {
  for (const auto& [name, s] : goldenScenes()) {
    const image::Image gpu = renderScene(context(), s, gpu::Posing::Gpu);
    const image::Image cpu = renderScene(context(), s, gpu::Posing::Cpu);
    const image::ImageDifference d = image::compareImages(gpu, cpu, 2);
    std::printf("%s: GPU vs CPU posing: %llu pixels differ by more than 2 (largest difference %d)\n", name.c_str(),
                static_cast<unsigned long long>(d.differingPixels), d.maxChannelDifference);
    EXPECT_LE(d.differingFraction, 0.002) << name;
  }
}

TEST_F(Render, SpinningScenePosedOnGpuAndCpuAgreesAtLaterTimes) {
  scene::Scene s = scene::defaultScene();  // its teapot spins at 30 degrees per second
  s.render = {128, 96, 4};
  const image::Image still = renderScene(context(), s, gpu::Posing::Gpu, true, 0.0);
  for (double t : {1.0, 2.5}) {
    const image::Image gpu = renderScene(context(), s, gpu::Posing::Gpu, true, t);
    const image::Image cpu = renderScene(context(), s, gpu::Posing::Cpu, true, t);
    EXPECT_LE(image::compareImages(gpu, cpu, 2).differingFraction, 0.002) << "t = " << t;
    EXPECT_GT(image::compareImages(gpu, still, 8).differingPixels, 50u) << "the teapot did not turn by t = " << t;
  }
}

TEST_F(Render, StagingUploadsGiveTheSameImage) {
  // The path a discrete GPU takes (device memory the host cannot see: every upload through a
  // staging buffer and a transfer), forced on lavapipe, must draw the same picture.
  gpu::ContextOptions options = gpu::contextOptionsFromEnvironment();
  options.validation = true;
  options.forceStaging = true;
  const gpu::Context staging(options);
  scene::Scene s = scene::defaultScene();
  s.render = {96, 72, 4};
  for (gpu::Posing posing : {gpu::Posing::Gpu, gpu::Posing::Cpu}) {
    const image::Image direct = renderScene(context(), s, posing);
    EXPECT_EQ(renderScene(staging, s, posing), direct);
  }
  EXPECT_EQ(staging.instance().validationMessages(), 0u);
}

TEST_F(Render, AFrameDrawnInManySubmissionsIsTheSameBitForBit) {
  // Lavapipe's memory per submission is bounded by drawing large frames in parts (colour and
  // depth loaded and kept between them, gpu/offscreen_renderer.hpp): the picture must not change,
  // and neither must the surface pass's maps (their own passes' parts), nor the picture with the
  // surface pass on.
  for (auto [name, s] : goldenScenes()) {
    for (const std::uint32_t samples : {1u, 4u}) {
      s.render.samples = samples;
      std::size_t whole = 0, parts = 0;
      const image::Image one =
          renderScene(context(), s, gpu::Posing::Gpu, true, 0.0, gpu::kTrianglesPerSubmission, &whole);
      const image::Image many = renderScene(context(), s, gpu::Posing::Gpu, true, 0.0, 97, &parts);
      EXPECT_EQ(whole, 1u) << name;
      EXPECT_GT(parts, 10u) << name;
      const image::ImageDifference d = image::compareImages(many, one, 0);
      EXPECT_EQ(d.differingPixels, 0u) << name << " at " << samples << " samples, in " << parts << " parts";
      image::SurfaceMaps oneMaps, manyMaps;
      EXPECT_EQ(renderScene(context(), s, gpu::Posing::Gpu, true, 0.0, gpu::kTrianglesPerSubmission, nullptr, &oneMaps),
                one)
          << name;
      EXPECT_EQ(renderScene(context(), s, gpu::Posing::Gpu, true, 0.0, 97, nullptr, &manyMaps), one) << name;
      ASSERT_EQ(oneMaps.texels.size(), std::size_t(4) * one.width * one.height);
      EXPECT_GT(std::count_if(oneMaps.id.begin(), oneMaps.id.end(), [](std::uint32_t id) { return id != 0; }), 100)
          << name;
      EXPECT_TRUE(std::memcmp(manyMaps.texels.data(), oneMaps.texels.data(), oneMaps.texels.size() * sizeof(float)) ==
                  0)
          << name << ": the surface maps drawn in parts";
      EXPECT_EQ(manyMaps.id, oneMaps.id) << name;
    }
  }
  EXPECT_EQ(context().instance().validationMessages(), 0u);
}

// The SSIM of each antialiasing method against the many-sample reference, as docs/performance.md's
// table states them (measured with Mesa 22.3.6 lavapipe). The margin is small because most of
// each picture is flat: losing MSAA altogether costs the default scene only 0.005.
constexpr double kAaDefaultNone = 0.9941, kAaDefaultMsaa4 = 0.9992, kAaDefaultEdge = 0.9951;
constexpr double kAaBunnyNone = 0.9937, kAaBunnyMsaa4 = 0.9983, kAaBunnyEdge = 0.9950;
constexpr double kAaSpotNone = 0.9936, kAaSpotMsaa4 = 0.9972, kAaSpotEdge = 0.9922;
constexpr double kAaMargin = 0.001;

/// Issue 13: each antialiasing method against a many-sample reference, 4x MSAA at 4x the size
/// box-filtered down in linear light (64 samples a pixel). Prints SSIM and PSNR; fails when SSIM
/// falls below docs/performance.md's table less kAaMargin.
struct AaFloor {
  double none, msaa4, edge;
};

/// Returns each method's PSNR, for the callers to compare the methods.
std::map<std::string, double> expectAntialiasing(const gpu::Context& context, const std::string& name, scene::Scene s,
                                                 AaFloor floor) {
  std::map<std::string, double> psnrs;
  const std::uint32_t w = s.render.width, h = s.render.height;
  s.render = {4 * w, 4 * h, 4};
  const image::Image reference = image::downsampleBox(renderScene(context, s), 4);
  for (const auto& [method, minimum] :
       {std::pair{"none", floor.none}, std::pair{"msaa4", floor.msaa4}, std::pair{"edge", floor.edge}}) {
    s.render = {w, h};
    scene::applyAntialiasing(s.render, method, "method");
    const image::Image picture = renderScene(context, s);
    const double ssim = image::ssim(picture, reference), psnr = image::psnr(picture, reference);
    std::printf("antialiasing %-14s %-6s SSIM %.4f  PSNR %.2f dB\n", name.c_str(), method, ssim, psnr);
    EXPECT_GE(ssim, minimum - kAaMargin) << name << ", " << method;
    psnrs[method] = psnr;
  }
  return psnrs;
}

/// Where silhouettes make the aliasing (the default scene, the bunny), the edge filter must
/// bring the picture closer to the reference than no antialiasing does: a filter that does
/// nothing fails here, which the SSIM floors alone would not catch.
void expectEdgeFilterHelps(const std::map<std::string, double>& psnrs, const std::string& name) {
  EXPECT_GT(psnrs.at("edge"), psnrs.at("none") + 0.5) << name;
  EXPECT_GT(psnrs.at("msaa4"), psnrs.at("edge")) << name;
}

TEST_F(Render, EachAntialiasingMethodHasAGolden) {
  // The default scene drawn with each method (the goldens of the example scenes use their own
  // settings, 4x MSAA): none is one sample, msaa4 four, edge one and the edge filter.
  for (const char* method : {"none", "msaa4", "edge"}) {
    scene::Scene s = scene::defaultScene();
    s.render = {128, 128};
    scene::applyAntialiasing(s.render, method, "method");
    const testing::GoldenResult r = testing::checkAgainstGolden(
        renderScene(context(), s), std::string(ORBIT_SOURCE_DIR "/tests/golden/default-aa-") + method + ".png",
        kGoldenTolerance, kGoldenFraction, ORBIT_TEST_OUTPUT_DIR);
    EXPECT_TRUE(r.passed) << method << ": " << r.message;
  }
}

TEST_F(Render, AntialiasingQualityAgainstAManySampleReference) {
  scene::Scene s = scene::defaultScene();
  s.render.width = 256;
  s.render.height = 192;
  expectEdgeFilterHelps(
      expectAntialiasing(context(), "default scene", s, {kAaDefaultNone, kAaDefaultMsaa4, kAaDefaultEdge}),
      "default scene");
}

TEST_F(Render, AntialiasingQualityOfSharedModels) {
  const fs::path bunny = fs::path(ORBIT_SHARED_MODELS) / "stanford-bunny.obj";
  const fs::path spot = fs::path(ORBIT_SHARED_MODELS) / "spot_textured" / "spot.obj";
  if (!fs::exists(bunny) || !fs::exists(spot)) GTEST_SKIP() << ORBIT_SHARED_MODELS << " lacks the bunny or spot";
  for (const auto& [name, path, floor] :
       {std::tuple{"bunny", bunny, AaFloor{kAaBunnyNone, kAaBunnyMsaa4, kAaBunnyEdge}},
        std::tuple{"textured spot", spot, AaFloor{kAaSpotNone, kAaSpotMsaa4, kAaSpotEdge}}}) {
    scene::Scene s = scene::sceneForObj(path.string());
    s.render.width = s.render.height = 256;
    const std::map<std::string, double> psnrs = expectAntialiasing(context(), name, s, floor);
    if (std::string(name) == "bunny") expectEdgeFilterHelps(psnrs, name);
  }
}

TEST_F(Render, TwoRenderersOfOneGeometryNeverDrawTheOthersPose) {
  // The viewer draws one geometry with two renderers (full quality and one sample while moving),
  // which share its posed vertices: after the other one posed another time, a renderer must pose
  // again, not trust its own memory of the last transforms.
  scene::Scene s = scene::defaultScene();  // its teapot spins
  const render::LoadedMeshes loaded = render::loadMeshes(s);
  const std::vector<gpu::GeometryObject> objects = render::geometryObjects(s, loaded);
  const render::ScenePosing posing(s, loaded);
  const gpu::SceneGeometry geometry(context(), objects);
  gpu::OffscreenRenderer full(context(), geometry, 96, 72, 4), moving(context(), geometry, 96, 72, 1);
  const render::CameraView view =
      render::resolveCamera(s.camera, render::sceneExtent(objects, posing.transforms(0.0)), 96.0 / 72.0);
  const image::Image atStart = full.render(render::frameParams(s, posing, view, 0.0));
  moving.render(render::frameParams(s, posing, view, 2.0));  // poses the shared buffer at t = 2
  EXPECT_EQ(full.render(render::frameParams(s, posing, view, 0.0)), atStart);
}

TEST_F(Render, RenderingTwiceGivesIdenticalBytes) {
  scene::Scene s = scene::defaultScene();
  s.render.width = 200;
  s.render.height = 150;
  const std::vector<std::uint8_t> first = image::encodePng(renderScene(context(), s));
  const std::vector<std::uint8_t> second = image::encodePng(renderScene(context(), s));
  EXPECT_EQ(first, second);
}

TEST_F(Render, TransparentBackgroundLeavesAlphaZeroAroundTheObject) {
  scene::Scene s = scene::defaultScene();
  s.render = {64, 64, 4};
  s.background.a = 0.0f;
  const image::Image im = renderScene(context(), s);
  EXPECT_EQ(im.pixel(0, 0)[3], 0);
  EXPECT_EQ(im.pixel(63, 63)[3], 0);
  EXPECT_EQ(im.pixel(32, 32)[3], 255) << "the default scene has an object at the centre";

  // Edges carry straight alpha: an edge pixel's colour is the object's, not the object's
  // blended with the clear colour. Over opaque black the same pixel is that blend (colour
  // times coverage), so the straight colour can only be brighter; and some edges exist.
  scene::Scene black = s;
  black.background = {0, 0, 0, 1};
  const image::Image over = renderScene(context(), black);
  int edges = 0, brighter = 0;
  for (std::uint32_t y = 0; y < im.height; ++y)
    for (std::uint32_t x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (p[3] == 0 || p[3] == 255) continue;
      ++edges;
      const std::uint8_t* q = over.pixel(x, y);
      for (int c = 0; c < 3; ++c) EXPECT_GE(int(p[c]) + 1, int(q[c])) << x << "," << y;
      brighter += int(p[0]) + p[1] + p[2] > int(q[0]) + q[1] + q[2] + 3;
    }
  EXPECT_GT(edges, 20);
  EXPECT_GT(brighter, edges / 2);
}

// ---------------------------------------------------------------------------------------------
// The real meshes of ../shared/models: each loads, renders, and fills a sensible part of the
// frame; the textured Spot shows its texture.

std::vector<fs::path> sharedModels() {
  std::vector<fs::path> models;
  if (!fs::is_directory(ORBIT_SHARED_MODELS)) return models;
  for (const auto& entry : fs::recursive_directory_iterator(ORBIT_SHARED_MODELS))
    if (entry.path().extension() == ".obj") models.push_back(entry.path());
  std::sort(models.begin(), models.end());
  return models;
}

TEST_F(Render, SharedModelsFillTheFrame) {
  const auto models = sharedModels();
  if (models.empty()) GTEST_SKIP() << ORBIT_SHARED_MODELS << " is absent: no real meshes to render";
  for (const fs::path& model : models) {
    scene::Scene s = scene::sceneForObj(model.string());
    s.render = {128, 128, 1};
    const image::Image im = renderScene(context(), s);
    const std::uint8_t background[3] = {im.pixel(0, 0)[0], im.pixel(0, 0)[1], im.pixel(0, 0)[2]};
    const Coverage c = coverage(im, background);
    const double extent = std::max(c.maxX - c.minX + 1, c.maxY - c.minY + 1) / 128.0;
    std::printf("%s: covers %.1f%% of the frame, %.0f%% of its side\n", model.filename().c_str(),
                100.0 * c.fraction(im), 100.0 * extent);
    EXPECT_GT(c.fraction(im), 0.08) << model;
    EXPECT_LT(c.fraction(im), 0.9) << model;
    EXPECT_GT(extent, 0.5) << model;
    EXPECT_LT(extent, 1.0) << model << " touches the border: framing cut it";
  }
}

TEST_F(Render, TexturedSpotShowsItsTexture) {
  const fs::path spot = fs::path(ORBIT_SHARED_MODELS) / "spot_textured" / "spot.obj";
  if (!fs::exists(spot)) GTEST_SKIP() << spot << " is absent";
  scene::Scene s = scene::sceneForObj(spot.string());
  s.render = {128, 128, 1};
  const image::Image textured = renderScene(context(), s, gpu::Posing::Gpu, true);
  const image::Image plain = renderScene(context(), s, gpu::Posing::Gpu, false);
  // Same geometry, same shading: only the texture differs. Spot's texture is white with black
  // patches, so a good share of the object's pixels must be much darker with it than without.
  const std::uint8_t background[3] = {plain.pixel(0, 0)[0], plain.pixel(0, 0)[1], plain.pixel(0, 0)[2]};
  std::uint64_t object = 0, darker = 0;
  for (std::uint32_t y = 0; y < plain.height; ++y)
    for (std::uint32_t x = 0; x < plain.width; ++x) {
      const std::uint8_t* p = plain.pixel(x, y);
      const std::uint8_t* t = textured.pixel(x, y);
      if (std::abs(int(p[0]) - background[0]) + std::abs(int(p[1]) - background[1]) < 16) continue;
      ++object;
      if (int(t[0]) + t[1] + t[2] < 0.6 * (int(p[0]) + p[1] + p[2])) ++darker;
    }
  ASSERT_GT(object, 1000u);
  const double share = double(darker) / double(object);
  std::printf("spot: %.1f%% of the object's pixels are much darker with the texture\n", 100.0 * share);
  EXPECT_GT(share, 0.05);
  // And the texture is not just darkening everything: most of the body stays white.
  EXPECT_LT(share, 0.6);
}

}  // namespace render_test
}  // namespace orbit::testing
