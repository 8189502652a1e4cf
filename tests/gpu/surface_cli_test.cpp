// The surface outputs (`--outputs color,depth,normal,mask`) as a user gets them: `orbit views`
// of a scene of known analytic surfaces (a finely tessellated sphere on a plane), read back with
// OpenEXR and libpng, and checked against the geometry itself through the poses and intrinsics
// that transforms.json exports:
//   - every foreground pixel's depth, unprojected through its pixel centre, lies on the sphere
//     or the plane within 1e-4 of the sphere's diameter;
//   - `--depth ray` holds the axis depth divided by the cosine of the pixel's angle;
//   - background pixels hold +inf (EXR) and 0 (the 16-bit PNG, the mask);
//   - normals are unit and equal the surfaces' analytic normals;
//   - the mask equals a CPU ray cast of the analytic surfaces on at least 99.5 % of pixels;
// and a turntable with every output, split over two GNU parallel jobs, equals the whole run.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "image/exr.hpp"
#include "image/png.hpp"
#include "nerf_camera.hpp"
#include "orbit_process.hpp"
#include "temp_dir.hpp"

namespace surface_cli_test {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::readFile;

ProcessResult orbit(std::vector<std::string> args) { return orbit::testing::runOrbit(std::move(args)); }

// The scene: a sphere of radius kRadius at kCenter, standing above the plane y = kPlaneY (a
// square of half-width kPlaneHalf). The sphere is written with 384 segments and 192 rings: its
// flat triangles stay within 0.8 · 2 · (π/384)²/8 ≈ 5.4e-5 of the true sphere, a third of the
// tolerance below.
const glm::dvec3 kCenter{0.3, 0.1, -0.2};
constexpr double kRadius = 0.8;
constexpr double kPlaneY = -0.9;
constexpr double kPlaneHalf = 3.0;
constexpr double kTolerance = 1e-4 * 2 * kRadius;  // 1e-4 of the sphere's diameter

/// A unit UV sphere as OBJ text, counter-clockwise outside, with its exact normals.
std::string sphereObj(int segments, int rings) {
  std::string obj;
  char line[160];
  for (int r = 0; r <= rings; ++r) {
    const double theta = M_PI * r / rings;  // from the north pole
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2 * M_PI * s / segments;
      const double x = std::sin(theta) * std::cos(phi), y = std::cos(theta), z = -std::sin(theta) * std::sin(phi);
      std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\nvn %.17g %.17g %.17g\n", x, y, z, x, y, z);
      obj += line;
    }
  }
  const auto index = [segments](int r, int s) { return r * (segments + 1) + s + 1; };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const int a = index(r, s), b = index(r + 1, s), c = index(r + 1, s + 1), d = index(r, s + 1);
      if (r > 0)
        obj += "f " + std::to_string(a) + "//" + std::to_string(a) + " " + std::to_string(b) + "//" +
               std::to_string(b) + " " + std::to_string(d) + "//" + std::to_string(d) + "\n";
      if (r < rings - 1)
        obj += "f " + std::to_string(b) + "//" + std::to_string(b) + " " + std::to_string(c) + "//" +
               std::to_string(c) + " " + std::to_string(d) + "//" + std::to_string(d) + "\n";
    }
  return obj;
}

/// The plane's square, facing +y.
std::string planeObj() {
  char text[512];
  const double h = kPlaneHalf, y = kPlaneY;
  std::snprintf(text, sizeof text,
                "v %g %g %g\nv %g %g %g\nv %g %g %g\nv %g %g %g\nvn 0 1 0\nf 1//1 2//1 3//1\nf 1//1 3//1 4//1\n", -h, y,
                -h, -h, y, h, h, y, h, h, y, -h);
  return text;
}

using orbit::testing::Camera;
using orbit::testing::cameraOf;

/// The nearest analytic surface the ray from `eye` along `d` meets: 1 the sphere, 2 the plane, 0 none.
int castRay(const glm::dvec3& eye, const glm::dvec3& d) {
  const glm::dvec3 dir = glm::normalize(d), oc = eye - kCenter;
  std::optional<double> best;
  const double b = glm::dot(oc, dir), disc = b * b - (glm::dot(oc, oc) - kRadius * kRadius);
  int id = 0;
  if (disc >= 0 && -b - std::sqrt(disc) > 0) {
    best = -b - std::sqrt(disc);
    id = 1;
  }
  if (std::abs(dir.y) > 1e-12) {
    const double t = (kPlaneY - eye.y) / dir.y;
    const glm::dvec3 p = eye + t * dir;
    if (t > 0 && std::abs(p.x) <= kPlaneHalf && std::abs(p.z) <= kPlaneHalf && (!best || t < *best)) id = 2;
  }
  return id;
}

class SurfaceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    temp_.write("sphere.obj", sphereObj(384, 192));
    temp_.write("plane.obj", planeObj());
    char scene[512];
    std::snprintf(scene, sizeof scene, R"({"meshes": [
      {"mesh": "sphere.obj", "position": [%g, %g, %g], "scale": %g},
      {"mesh": "plane.obj"}],
      "camera": {"target": [%g, %g, %g]},
      "render": {"width": 160, "height": 120, "samples": 4}})",
                  kCenter.x, kCenter.y, kCenter.z, kRadius, kCenter.x, kCenter.y, kCenter.z);
    scene_ = temp_.write("scene.json", scene).string();
  }

  /// Three views from above the plane, with every output; `extra` options after.
  fs::path views(const std::string& name, std::vector<std::string> extra) {
    const fs::path out = temp_.path() / name;
    std::vector<std::string> args = {"views",      scene_,    "-o",          out.string(),
                                     "--count",    "3",       "--seed",      "4",
                                     "--sampling", "uniform", "--elevation", "15:60",
                                     "--distance", "3:4",     "--outputs",   "color,depth,normal,mask",
                                     "-q"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return out;
  }

  orbit::testing::TempDir temp_;
  std::string scene_;
};

std::vector<float> exrChannel(const fs::path& path, const std::string& name) {
  const orbit::image::ExrImage exr = orbit::image::readExr(path.string());
  const orbit::image::ExrChannel* c = exr.channel(name);
  EXPECT_NE(c, nullptr) << path << " has no channel " << name;
  EXPECT_EQ(exr.width, 160u);
  EXPECT_EQ(exr.height, 120u);
  return c ? c->values : std::vector<float>();
}

TEST_F(SurfaceCli, DepthNormalsAndMasksAgreeWithTheAnalyticScene) {
  const fs::path dir = views("axis", {"--depth-png-scale", "1000"});
  const nlohmann::json nerf = nlohmann::json::parse(readFile(dir / "transforms.json"));
  const nlohmann::json objects = nlohmann::json::parse(readFile(dir / "objects.json"));
  ASSERT_EQ(objects["objects"].size(), 2u);
  EXPECT_EQ(objects["objects"][0]["id"], 1);
  EXPECT_EQ(fs::path(objects["objects"][0]["source"].get<std::string>()), temp_.path() / "sphere.obj");
  EXPECT_EQ(objects["objects"][1]["name"], "plane");
  EXPECT_DOUBLE_EQ(nerf["depth_unit_scale_factor"].get<double>(), 1e-3);
  ASSERT_EQ(nerf["frames"].size(), 3u);
  for (const nlohmann::json& frame : nerf["frames"]) {
    const std::string stem = fs::path(frame["file_path"].get<std::string>()).stem().string();
    SCOPED_TRACE(stem);
    EXPECT_EQ(frame["depth_file_path"], stem + ".depth.png");
    EXPECT_EQ(frame["mask_path"], stem + ".mask.png");
    const Camera cam = cameraOf(nerf, frame);
    const std::vector<float> depth = exrChannel(dir / (stem + ".depth.exr"), "Z");
    const std::vector<float> nx = exrChannel(dir / (stem + ".normal.exr"), "X"),
                             ny = exrChannel(dir / (stem + ".normal.exr"), "Y"),
                             nz = exrChannel(dir / (stem + ".normal.exr"), "Z");
    const orbit::image::Gray16Image mask = orbit::image::readGray16Png((dir / (stem + ".mask.png")).string());
    const orbit::image::Gray16Image depthPng = orbit::image::readGray16Png((dir / (stem + ".depth.png")).string());
    ASSERT_EQ(depth.size(), 160u * 120u);
    ASSERT_EQ(mask.values.size(), depth.size());
    std::size_t agree = 0, seen[3] = {0, 0, 0};
    double worstSurface = 0, worstNormal = 0, worstUnit = 0;
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const double u = double(i % 160), v = double(i / 160);
      const int id = mask.values[i];
      ASSERT_LE(id, 2);
      ++seen[id];
      if (id == castRay(cam.eye, cam.ray(u, v))) ++agree;
      if (id == 0) {
        EXPECT_TRUE(std::isinf(depth[i]) && depth[i] > 0) << "background at " << i << " holds " << depth[i];
        EXPECT_EQ(depthPng.values[i], 0);
        continue;
      }
      const glm::dvec3 p = cam.eye + double(depth[i]) * cam.ray(u, v);
      const glm::dvec3 n(nx[i], ny[i], nz[i]);
      const glm::dvec3 analytic = id == 1 ? glm::normalize(p - kCenter) : glm::dvec3(0, 1, 0);
      worstSurface =
          std::max(worstSurface, id == 1 ? std::abs(glm::length(p - kCenter) - kRadius) : std::abs(p.y - kPlaneY));
      worstUnit = std::max(worstUnit, std::abs(glm::length(n) - 1.0));
      worstNormal = std::max(worstNormal, glm::length(n - analytic));
      EXPECT_EQ(depthPng.values[i], std::lround(double(depth[i]) * 1000.0)) << "pixel " << i;
    }
    EXPECT_LT(worstSurface, kTolerance);
    EXPECT_LT(worstUnit, 1e-3);
    EXPECT_LT(worstNormal, 1e-3);
    EXPECT_GT(seen[1], 1000u) << "the sphere fills part of the view";
    EXPECT_GT(seen[2], 1000u) << "so does the plane";
    EXPECT_GE(double(agree) / double(depth.size()), 0.995) << "mask against the CPU ray cast";
  }
}

TEST_F(SurfaceCli, RayDepthIsAxisDepthOverTheCosineOfThePixelsAngle) {
  const fs::path axis = views("axis", {}), ray = views("ray", {"--depth", "ray", "--normals", "camera"});
  const nlohmann::json nerf = nlohmann::json::parse(readFile(axis / "transforms.json"));
  EXPECT_EQ(readFile(ray / "transforms.json"), readFile(axis / "transforms.json"));
  EXPECT_EQ(readFile(ray / "frame_0001.mask.png"), readFile(axis / "frame_0001.mask.png"));
  for (const nlohmann::json& frame : nerf["frames"]) {
    const std::string stem = fs::path(frame["file_path"].get<std::string>()).stem().string();
    const Camera cam = cameraOf(nerf, frame);
    const std::vector<float> a = exrChannel(axis / (stem + ".depth.exr"), "Z");
    const std::vector<float> r = exrChannel(ray / (stem + ".depth.exr"), "Z");
    const std::vector<float> wx = exrChannel(axis / (stem + ".normal.exr"), "X"),
                             wy = exrChannel(axis / (stem + ".normal.exr"), "Y"),
                             wz = exrChannel(axis / (stem + ".normal.exr"), "Z");
    const std::vector<float> cx = exrChannel(ray / (stem + ".normal.exr"), "X"),
                             cy = exrChannel(ray / (stem + ".normal.exr"), "Y"),
                             cz = exrChannel(ray / (stem + ".normal.exr"), "Z");
    double worst = 0, worstCamera = 0;
    std::size_t foreground = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::isinf(a[i])) {
        EXPECT_TRUE(std::isinf(r[i]));
        continue;
      }
      ++foreground;
      const double cosine = 1.0 / glm::length(cam.ray(double(i % 160), double(i / 160)));
      worst = std::max(worst, std::abs(double(r[i]) - double(a[i]) / cosine) / double(r[i]));
      // Camera space: the world normal in the camera's axes (x right, y up, z backward).
      const glm::dvec3 w(wx[i], wy[i], wz[i]);
      const glm::dvec3 expected(glm::dot(w, cam.right), glm::dot(w, cam.up), glm::dot(w, cam.back));
      worstCamera = std::max(worstCamera, glm::length(glm::dvec3(cx[i], cy[i], cz[i]) - expected));
    }
    EXPECT_GT(foreground, 5000u);
    EXPECT_LT(worst, 2e-6) << stem;
    EXPECT_LT(worstCamera, 1e-5) << stem;
  }
}

/// Every regular file under `dir`, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return files;
}

TEST_F(SurfaceCli, ATurntableWithEveryOutputSplitOverGnuParallelEqualsTheWholeRun) {
  if (!fs::exists("/usr/bin/parallel")) GTEST_SKIP() << "GNU parallel is not installed (scripts/setup.sh installs it)";
  const fs::path whole = temp_.path() / "whole", split = temp_.path() / "split";
  const std::vector<std::string> common = {
      scene_, "--frames", "5", "--size", "64x48", "--outputs", "color,depth,normal,mask", "--depth-png-scale",
      "1000", "-q"};
  std::vector<std::string> args = {"turntable", "-o", whole.string()};
  args.insert(args.end(), common.begin(), common.end());
  ASSERT_EQ(orbit(args).exitStatus, 0);
  args = {"/usr/bin/parallel", "--will-cite", "--halt", "now,fail=1",  "-j2",
          ORBIT_EXECUTABLE,    "turntable",   "-o",     split.string()};
  args.insert(args.end(), common.begin(), common.end());
  args.insert(args.end(), {"--frames-range", "{}", ":::", "0:2", "2:"});
  const ProcessResult r = orbit::testing::runProcess(args, std::nullopt, orbit::testing::kOrbitEnvironment);
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto files = tree(whole);
  EXPECT_EQ(tree(split), files);
  // 5 frames of 6 files each, 3 COLMAP files, transforms.json, objects.json.
  EXPECT_EQ(files.size(), 5u * 6u + 5u);
  EXPECT_TRUE(files.count("frame_0004.normal.exr") && files.count("frame_0004.depth.png"));
  // A frame missing one output, or with a truncated one, is not whole: --resume writes it again,
  // the same bytes, and leaves the whole frames alone; a killed run's temporary files go.
  const auto inode = [&whole](const char* name) {
    struct stat st {};
    return ::stat((whole / name).c_str(), &st) == 0 ? st.st_ino : ino_t(0);
  };
  const ino_t kept = inode("frame_0000.mask.png"), redone = inode("frame_0002.normal.png");
  fs::remove(whole / "frame_0003.normal.png");
  const std::string depth = files.at("frame_0002.depth.exr");
  temp_.write("whole/frame_0002.depth.exr", depth.substr(0, depth.size() / 2));
  temp_.write("whole/.frame_0004.depth.exr.tmp-99999-1", "left by a killed run");
  args = {"turntable", "-o", whole.string(), "--resume"};
  args.insert(args.end(), common.begin(), common.end());
  ASSERT_EQ(orbit(args).exitStatus, 0);
  EXPECT_EQ(tree(whole), files);
  EXPECT_EQ(inode("frame_0000.mask.png"), kept) << "a whole frame was written again";
  EXPECT_NE(inode("frame_0002.normal.png"), redone) << "the frame with a truncated EXR was not";
}

}  // namespace surface_cli_test
