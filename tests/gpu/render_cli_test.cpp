// `orbit render` as a process: it writes a PNG (or PNG bytes on stdout), twice the same bytes,
// and every bad input gets one line on stderr, the documented exit status and no output file;
// an existing output survives a failed render. The validation layer is on and must stay silent.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "image/compare.hpp"
#include "image/png.hpp"
#include "orbit_process.hpp"
#include "gltf_builder.hpp"
#include "temp_dir.hpp"

namespace render_cli_test {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::runProcess;

using orbit::testing::readFile;

/// `orbit ARGS...` with the validation layer on (orbit_process.hpp).
ProcessResult orbit(std::vector<std::string> args) { return orbit::testing::runOrbit(std::move(args)); }

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

class RenderCli : public ::testing::Test {
 protected:
  // The directory holds exactly the given names (no output, no temporary file left behind).
  void expectOnly(std::vector<std::string> names) const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) found.push_back(e.path().filename().string());
    std::sort(found.begin(), found.end());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(found, names);
  }

  orbit::testing::TempDir temp_{"orbit-render-cli"};
  const fs::path& dir_ = temp_.path();
};

bool isPng(const std::string& bytes) { return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

/// A small closed mesh with no symmetry a rotation could hide: a stretched octahedron, one apex
/// pulled off-axis, counter-clockwise outside, one normal per face (split vertices).
struct TestMesh {
  std::vector<float> positions, normals;
  std::vector<std::uint16_t> indices;
};

TestMesh lopsidedOctahedron() {
  const float v[6][3] = {{1.2f, 0, 0}, {-0.8f, 0, 0}, {0, 1.5f, 0.3f}, {0, -0.6f, 0}, {0, 0, 0.9f}, {0, 0, -1.1f}};
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  TestMesh m;
  for (const auto& f : faces) {
    float e1[3], e2[3], n[3];
    for (int c = 0; c < 3; ++c) {
      e1[c] = v[f[1]][c] - v[f[0]][c];
      e2[c] = v[f[2]][c] - v[f[0]][c];
    }
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int k = 0; k < 3; ++k) {
      m.indices.push_back(static_cast<std::uint16_t>(m.positions.size() / 3));
      for (int c = 0; c < 3; ++c) {
        m.positions.push_back(v[f[k]][c]);
        m.normals.push_back(n[c] / len);
      }
    }
  }
  return m;
}

std::string objText(const TestMesh& m) {
  std::ostringstream obj;
  obj.precision(9);
  for (std::size_t i = 0; i < m.positions.size(); i += 3)
    obj << "v " << m.positions[i] << " " << m.positions[i + 1] << " " << m.positions[i + 2] << "\n"
        << "vn " << m.normals[i] << " " << m.normals[i + 1] << " " << m.normals[i + 2] << "\n";
  for (std::size_t i = 0; i < m.indices.size(); i += 3) {
    obj << "f";
    for (int k = 0; k < 3; ++k) obj << " " << m.indices[i + k] + 1 << "//" << m.indices[i + k] + 1;
    obj << "\n";
  }
  return obj.str();
}

/// The mesh as a .glb: one buffer (positions, normals, indices), mesh 0, and `nodes`: the
/// JSON members that place it ("scene", "scenes", "nodes" and any "cameras").
std::string glb(const TestMesh& m, const std::string& nodes) {
  std::string bin(reinterpret_cast<const char*>(m.positions.data()), m.positions.size() * 4);
  bin.append(reinterpret_cast<const char*>(m.normals.data()), m.normals.size() * 4);
  bin.append(reinterpret_cast<const char*>(m.indices.data()), m.indices.size() * 2);
  while (bin.size() % 4) bin += '\0';
  const std::size_t p = m.positions.size() * 4, n = m.normals.size() * 4, i = m.indices.size() * 2;
  char json[4096];
  std::snprintf(json, sizeof json,
                R"({"asset": {"version": "2.0"}, %s,
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2}]}],
  "buffers": [{"byteLength": %zu}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": %zu}, {"buffer": 0, "byteOffset": %zu, "byteLength": %zu},
                  {"buffer": 0, "byteOffset": %zu, "byteLength": %zu}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": %zu, "type": "VEC3"},
                {"bufferView": 1, "componentType": 5126, "count": %zu, "type": "VEC3"},
                {"bufferView": 2, "componentType": 5123, "count": %zu, "type": "SCALAR"}]})",
                nodes.c_str(), bin.size(), p, p, n, p + n, i, m.positions.size() / 3, m.normals.size() / 3,
                m.indices.size());
  return orbit::testing::glbFile(json, bin);
}

TEST_F(RenderCli, AGltfNodesQuaternionRendersAsTheSceneFilesOrientation) {
  // The same mesh three times: as a .glb whose node holds the rotation (glTF's [x, y, z, w]) and
  // a translation, as an OBJ placed by a scene file with the same rotation written (w, x, y, z),
  // and as an OBJ whose vertices the test turned itself (the rotation matrix written out below)
  // placed with no rotation. The first two are posed on the GPU, the node's matrix and the
  // scene entry's: the three pictures agree.
  const TestMesh mesh = lopsidedOctahedron();
  const double angle = 1.1, axis[3] = {0.48, 0.6, -0.64};  // a unit axis
  const double xyzw[4] = {axis[0] * std::sin(angle / 2), axis[1] * std::sin(angle / 2), axis[2] * std::sin(angle / 2),
                          std::cos(angle / 2)};
  const double t[3] = {0.3, -0.2, 0.1};
  char nodes[512];
  std::snprintf(nodes, sizeof nodes,
                R"("scene": 0, "scenes": [{"nodes": [0]}],
                   "nodes": [{"mesh": 0, "rotation": [%.17g, %.17g, %.17g, %.17g], "translation": [%.17g, %.17g, %.17g]}])",
                xyzw[0], xyzw[1], xyzw[2], xyzw[3], t[0], t[1], t[2]);
  writeFile(dir_ / "mesh.glb", glb(mesh, nodes));
  writeFile(dir_ / "mesh.obj", objText(mesh));
  const std::string camera = R"("camera": {"target": [0, 0, 0], "distance": 6, "azimuth_deg": 25, "elevation_deg": 15},
                                "background": [0, 0, 0, 1], "render": {"width": 160, "height": 120, "samples": 1})";
  char scene[1024];
  std::snprintf(scene, sizeof scene,
                R"({"meshes": [{"mesh": "mesh.obj", "orientation": {"quat_wxyz": [%.17g, %.17g, %.17g, %.17g]},
                   "position": [%.17g, %.17g, %.17g], "color": [0.8, 0.6, 0.4]}], %s})",
                xyzw[3], xyzw[0], xyzw[1], xyzw[2], t[0], t[1], t[2], camera.c_str());
  writeFile(dir_ / "obj.json", scene);
  // Turned on the CPU: R = I + 2w[v]x + 2[v]x², with q = (w, v) unit.
  TestMesh turned = mesh;
  const double w = xyzw[3], x = xyzw[0], y = xyzw[1], z = xyzw[2];
  const double turn[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  for (std::vector<float>* values : {&turned.positions, &turned.normals})
    for (std::size_t i = 0; i < values->size(); i += 3) {
      const double p[3] = {(*values)[i], (*values)[i + 1], (*values)[i + 2]};
      for (int row = 0; row < 3; ++row)
        (*values)[i + row] = float(turn[row][0] * p[0] + turn[row][1] * p[1] + turn[row][2] * p[2]);
    }
  writeFile(dir_ / "turned.obj", objText(turned));
  std::snprintf(scene, sizeof scene,
                R"({"meshes": [{"mesh": "turned.obj", "position": [%.17g, %.17g, %.17g], "color": [0.8, 0.6, 0.4]}], %s})",
                t[0], t[1], t[2], camera.c_str());
  writeFile(dir_ / "turned.json", scene);
  writeFile(dir_ / "gltf.json", R"({"meshes": [{"mesh": "mesh.glb", "color": [0.8, 0.6, 0.4]}], )" + camera + "}");
  for (const char* name : {"obj", "gltf", "turned"}) {
    const ProcessResult r = orbit({"render", (dir_ / (std::string(name) + ".json")).string(), "-o",
                                   (dir_ / (std::string(name) + ".png")).string()});
    ASSERT_EQ(r.exitStatus, 0) << name << ": " << r.err;
    EXPECT_EQ(r.err, "") << name;
  }
  const orbit::image::Image a = orbit::image::readPng((dir_ / "obj.png").string());
  const orbit::image::Image b = orbit::image::readPng((dir_ / "gltf.png").string());
  const orbit::image::ImageDifference d = orbit::image::compareImages(b, a, 8);
  EXPECT_LE(d.differingFraction, 0.002) << "max difference " << d.maxChannelDifference;
  const orbit::image::ImageDifference c =
      orbit::image::compareImages(orbit::image::readPng((dir_ / "turned.png").string()), b, 8);
  EXPECT_LE(c.differingFraction, 0.002) << "pre-turned OBJ: max difference " << c.maxChannelDifference;
  // And the mesh is really there, and really turned: the unrotated OBJ gives another picture.
  std::size_t lit = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) lit += a.rgba[i] > 20;
  EXPECT_GT(lit, 800u);
  writeFile(dir_ / "plain.json", R"({"meshes": [{"mesh": "mesh.obj", "position": [0.3, -0.2, 0.1],
                                       "color": [0.8, 0.6, 0.4]}], )" +
                                     camera + "}");
  ASSERT_EQ(orbit({"render", (dir_ / "plain.json").string(), "-o", (dir_ / "plain.png").string()}).exitStatus, 0);
  EXPECT_GT(orbit::image::compareImages(orbit::image::readPng((dir_ / "plain.png").string()), a, 8).differingFraction,
            0.02);
}

TEST_F(RenderCli, AGltfCameraNodesPictureIsOrbitRenderFromTheSamePose) {
  // A camera node below a moved and scaled parent: its world pose is the parent's translation
  // plus the parent's scale times its own translation, its orientation the parent's rotation
  // times its own (scale left out). The same pose written as a scene file's camera, from another
  // distance along the same line of sight, gives the same picture.
  const TestMesh mesh = lopsidedOctahedron();
  const double half = 0.3;  // the camera turned 0.6 rad about +Y, its parent 0.25 rad about +X
  char nodes[1024];
  std::snprintf(nodes, sizeof nodes,
                R"("cameras": [{"type": "perspective", "name": "side", "perspective": {"yfov": 0.7, "znear": 0.1}}],
  "nodes": [{"mesh": 0}, {"children": [2], "translation": [0.5, 0.2, 0], "rotation": [%.17g, 0, 0, %.17g],
             "scale": [2, 2, 2]}, {"camera": 0, "translation": [0.8, 0.1, 2.4], "rotation": [0, %.17g, 0, %.17g]}],
  "scene": 0, "scenes": [{"nodes": [0, 1]}])",
                std::sin(0.125), std::cos(0.125), std::sin(half), std::cos(half));
  writeFile(dir_ / "camera.glb", glb(mesh, nodes));

  // Independently: parent P = T(0.5, 0.2, 0)·Rx(0.25)·S(2), child T(0.8, 0.1, 2.4)·Ry(0.6).
  const double a = 0.25, b = 0.6;
  const double local[3] = {0.8 * 2, 0.1 * 2, 2.4 * 2};  // S(2) first
  const double eye[3] = {0.5 + local[0], 0.2 + std::cos(a) * local[1] - std::sin(a) * local[2],
                         std::sin(a) * local[1] + std::cos(a) * local[2]};
  // C = Rx(a)·Ry(b) as a quaternion (w, x, y, z): (cos a/2, sin a/2, 0, 0)·(cos b/2, 0, sin b/2, 0).
  const double ca = std::cos(a / 2), sa = std::sin(a / 2), cb = std::cos(b / 2), sb = std::sin(b / 2);
  const double c[4] = {ca * cb, sa * cb, ca * sb, sa * sb};
  // Its forward, C·(0, 0, -1), is minus the third column of the rotation matrix.
  const double forward[3] = {-(2 * (c[1] * c[3] + c[0] * c[2])), -(2 * (c[2] * c[3] - c[0] * c[1])),
                             -(1 - 2 * (c[1] * c[1] + c[2] * c[2]))};
  // The scene places the file: scale 1.5, 0.4 rad about +Y, moved by (1, -0.5, 0.3). The camera
  // follows: eye' = 1.5·Ry·eye + t, C' = Ry·C (the quaternion product written out).
  const double th = 0.4, k = 1.5, move[3] = {1, -0.5, 0.3};
  const auto turn = [th](const double v[3], double out[3]) {
    out[0] = v[0] * std::cos(th) + v[2] * std::sin(th);
    out[1] = v[1];
    out[2] = -v[0] * std::sin(th) + v[2] * std::cos(th);
  };
  double placedEye[3], placedForward[3];
  turn(eye, placedEye);
  turn(forward, placedForward);
  for (int i = 0; i < 3; ++i) placedEye[i] = k * placedEye[i] + move[i];
  const double aw = std::cos(th / 2), ay = std::sin(th / 2);
  const double placedC[4] = {aw * c[0] - ay * c[2], aw * c[1] + ay * c[3], aw * c[2] + ay * c[0],
                             aw * c[3] - ay * c[1]};
  const std::string placement = R"("mesh": "camera.glb", "scale": 1.5, "position": [1, -0.5, 0.3],
                                   "orientation": {"axis_angle": {"axis": [0, 1, 0], "angle_deg": 22.918311805232928}})";
  const double d = 3.5;
  char scene[1536];
  std::snprintf(scene, sizeof scene,
                R"({"meshes": [{%s}], "background": [0, 0, 0, 1],
                   "render": {"width": 160, "height": 120, "samples": 1},
                   "camera": {"target": [%.17g, %.17g, %.17g], "distance": %.17g, "fov_deg": %.17g,
                              "orientation": {"quat_wxyz": [%.17g, %.17g, %.17g, %.17g]}}})",
                placement.c_str(), placedEye[0] + d * placedForward[0], placedEye[1] + d * placedForward[1],
                placedEye[2] + d * placedForward[2], d, 0.7 * 180 / M_PI, placedC[0], placedC[1], placedC[2],
                placedC[3]);
  writeFile(dir_ / "expected.json", scene);
  writeFile(dir_ / "from-camera.json", R"({"meshes": [{)" + placement + R"(}], "background": [0, 0, 0, 1],
                                           "render": {"width": 160, "height": 120, "samples": 1}})");
  const ProcessResult e = orbit({"render", (dir_ / "expected.json").string(), "-o", (dir_ / "expected.png").string()});
  ASSERT_EQ(e.exitStatus, 0) << e.err;
  for (const char* choice : {"side", "0"}) {
    const ProcessResult r = orbit(
        {"render", (dir_ / "from-camera.json").string(), "--camera", choice, "-o", (dir_ / "camera.png").string()});
    ASSERT_EQ(r.exitStatus, 0) << choice << ": " << r.err;
    EXPECT_EQ(r.err, "");
    const orbit::image::ImageDifference diff =
        orbit::image::compareImages(orbit::image::readPng((dir_ / "camera.png").string()),
                                    orbit::image::readPng((dir_ / "expected.png").string()), 8);
    EXPECT_LE(diff.differingFraction, 0.002) << choice << ": max difference " << diff.maxChannelDifference;
  }
  const orbit::image::Image picture = orbit::image::readPng((dir_ / "expected.png").string());
  std::size_t lit = 0;
  for (std::size_t i = 0; i < picture.rgba.size(); i += 4) lit += picture.rgba[i] > 20;
  EXPECT_GT(lit, 300u) << "the mesh is in view";
  const ProcessResult bad =
      orbit({"render", (dir_ / "from-camera.json").string(), "--camera", "front", "-o", (dir_ / "x.png").string()});
  EXPECT_EQ(bad.exitStatus, 2);
  EXPECT_NE(bad.err.find("--camera 'front'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("0 'side'"), std::string::npos) << bad.err;
}

TEST_F(RenderCli, DefaultSceneToAFileSilently) {
  const fs::path out = dir_ / "default.png";
  const ProcessResult r = orbit({"render", "--size", "64x48", "-o", out.string()});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(isPng(readFile(out)));
  expectOnly({"default.png"});
}

TEST_F(RenderCli, StdoutAndDeterminism) {
  const ProcessResult a = orbit({"render", "--size", "64x48", "-o", "-"});
  const ProcessResult b = orbit({"render", "--size", "64x48", "-o", "-"});
  ASSERT_EQ(a.exitStatus, 0) << a.err;
  EXPECT_EQ(a.err, "");
  EXPECT_TRUE(isPng(a.out));
  EXPECT_EQ(a.out, b.out) << "two renders of the same scene differ";
}

TEST_F(RenderCli, TimingsNameEveryStage) {
  const ProcessResult r = orbit({"render", "--size", "32x32", "-o", (dir_ / "t.png").string(), "--timings"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  for (const char* stage :
       {"instance and device", "mesh loading", "shader compile", "posing", "draw", "readback", "PNG encoding", "total"})
    EXPECT_NE(r.err.find(stage), std::string::npos) << stage << " missing from:\n" << r.err;
  EXPECT_EQ(r.err.find("Validation"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind("timings (ms):", 0), 0u) << "stderr holds more than the timings:\n" << r.err;
}

TEST_F(RenderCli, AMissingMaterialIsOneWarningAndTheRenderGoesOn) {
  // Two face groups name materials of a .mtl that does not exist: tinyobjloader warns per
  // group; orbit says it once per distinct message, after the picture is written.
  writeFile(dir_ / "tri.obj",
            "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl a\nf 1 2 3\nusemtl a\nf 2 4 3\n");
  const ProcessResult r =
      orbit({"render", (dir_ / "tri.obj").string(), "--size", "16x16", "-o", (dir_ / "t.png").string()});
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.err.find("missing.mtl"), std::string::npos) << r.err;
  std::vector<std::string> lines;
  std::istringstream in(r.err);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t j = i + 1; j < lines.size(); ++j) EXPECT_NE(lines[i], lines[j]) << "said twice: " << lines[i];
  for (const std::string& line : lines) EXPECT_EQ(line.rfind("orbit: warning: ", 0), 0u) << line;
  EXPECT_TRUE(isPng(readFile(dir_ / "t.png")));
}

TEST_F(RenderCli, AClosedPipeOrAFullDiskIsAWriteErrorNotASignal) {
  // A reader that goes away after one byte (the PNG of 1024x1024 is larger than a pipe holds):
  // the write fails with EPIPE, reported in one line, exit status 1, no SIGPIPE death.
  const std::string orbitPath = ORBIT_EXECUTABLE;
  const ProcessResult pipe =
      runProcess({"/bin/bash", "-c",
                  "'" + orbitPath + "' render --size 1024x1024 -o - | head -c 1 >/dev/null; exit ${PIPESTATUS[0]}"},
                 std::nullopt, orbit::testing::kOrbitEnvironment);
  EXPECT_EQ(pipe.exitStatus, 1) << pipe.err;
  EXPECT_NE(pipe.err.find("cannot write to standard output"), std::string::npos) << pipe.err;
  EXPECT_EQ(pipe.err.find('\n'), pipe.err.size() - 1) << pipe.err;
  const ProcessResult full =
      runProcess({"/bin/sh", "-c", "exec '" + orbitPath + "' render --size 16x16 -o - >/dev/full"}, std::nullopt,
                 orbit::testing::kOrbitEnvironment);
  EXPECT_EQ(full.exitStatus, 1) << full.err;
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
}

TEST_F(RenderCli, AnAllocationTheDeviceCannotMakeIsOneLineAndExitStatus1) {
  // ORBIT_DEVICE_MEMORY_LIMIT makes the device's heaps that small, as on a small GPU: a 2048x2048
  // 4x MSAA target (160 MiB with depth and readback) cannot fit 16 MiB, nor the default scene's
  // vertices 64 KiB. The estimate refuses both before anything is allocated.
  struct Case {
    std::string limit, size, expected;
  };
  for (const Case& c : {Case{"16M", "2048x2048", "frame targets 160.0 MiB), more than the device's 16.0 MiB"},
                        Case{"64K", "16x16", "more than the device's 0.1 MiB"}}) {
    std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
    env.push_back("ORBIT_DEVICE_MEMORY_LIMIT=" + c.limit);
    const ProcessResult r = runProcess(
        {ORBIT_EXECUTABLE, "render", "--size", c.size, "-o", (dir_ / "big.png").string()}, std::nullopt, env);
    EXPECT_EQ(r.exitStatus, 1) << c.limit << ": " << r.err;
    EXPECT_EQ(r.signal, 0);
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    expectOnly({});
  }
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("ORBIT_DEVICE_MEMORY_LIMIT=lots");
  const ProcessResult bad =
      runProcess({ORBIT_EXECUTABLE, "render", "-o", (dir_ / "x.png").string()}, std::nullopt, env);
  EXPECT_EQ(bad.exitStatus, 2) << bad.err;
  EXPECT_NE(bad.err.find("ORBIT_DEVICE_MEMORY_LIMIT 'lots' is not a size"), std::string::npos) << bad.err;
  expectOnly({});
}

// ---- Outputs that are not plain files (issue 12) ------------------------------------------------

mode_t typeOf(const fs::path& p) {
  struct stat st {};
  EXPECT_EQ(::lstat(p.c_str(), &st), 0) << p;
  return st.st_mode & S_IFMT;
}

TEST_F(RenderCli, AFifoIsWrittenInPlaceAndItsReaderDecodesThePng) {
  const fs::path fifo = dir_ / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = readFile(fifo); });  // blocks until orbit opens the FIFO
  const ProcessResult r = orbit({"render", "--size", "96x64", "-o", fifo.string()});
  // Had orbit failed before opening it, the reader would wait for ever: open it here (a write
  // end that closes at once gives the reader its end of file).
  const int unblock = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  if (unblock >= 0) ::close(unblock);
  reader.join();
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const orbit::image::Image picture =
      orbit::image::decodePng(std::span(reinterpret_cast<const std::uint8_t*>(received.data()), received.size()));
  EXPECT_EQ(picture.width, 96u);
  EXPECT_EQ(picture.height, 64u);
  EXPECT_EQ(typeOf(fifo), S_IFIFO) << "the FIFO was replaced";
  expectOnly({"pipe.png"});
}

TEST_F(RenderCli, ASymbolicLinkSurvivesAndItsTargetHoldsThePng) {
  fs::create_directory(dir_ / "renders");
  fs::create_symlink("renders/latest.png", dir_ / "link.png");  // dangling at first: its target is made
  for (const char* size : {"32x32", "48x40"}) {                 // then replaced through the link
    const ProcessResult r = orbit({"render", "--size", size, "-o", (dir_ / "link.png").string()});
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(typeOf(dir_ / "link.png"), S_IFLNK);
    EXPECT_EQ(fs::read_symlink(dir_ / "link.png"), "renders/latest.png");
  }
  EXPECT_EQ(orbit::image::readPng((dir_ / "renders/latest.png").string()).width, 48u);
  std::vector<std::string> inRenders;
  for (const auto& e : fs::directory_iterator(dir_ / "renders")) inRenders.push_back(e.path().filename().string());
  EXPECT_EQ(inRenders, std::vector<std::string>{"latest.png"}) << "a temporary file was left";
  // /dev/stdout is a link too, to whatever stdout is: here the test's pipe.
  const ProcessResult out = orbit({"render", "--size", "16x16", "-o", "/dev/stdout"});
  EXPECT_EQ(out.exitStatus, 0) << out.err;
  EXPECT_TRUE(isPng(out.out));
}

TEST_F(RenderCli, DeviceNodesAreWrittenInPlaceAndStayDevices) {
  // Nodes made here, never the machine's own /dev/null (which a rename would destroy).
  const fs::path null = dir_ / "null", full = dir_ / "full";
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      ::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "making device nodes needs root (mknod: " << std::strerror(errno) << ")";
  const ProcessResult ok = orbit({"render", "--size", "32x32", "-o", null.string()});
  EXPECT_EQ(ok.exitStatus, 0) << ok.err;
  const ProcessResult failed = orbit({"render", "--size", "32x32", "-o", full.string()});
  EXPECT_EQ(failed.exitStatus, 1) << failed.err;
  EXPECT_EQ(failed.err, "orbit: cannot write " + full.string() + ": " + std::strerror(ENOSPC) + "\n");
  const ProcessResult frames =
      orbit({"turntable", "--frames", "2", "--size", "16x16", "-o", dir_.string(), "-q", "--poses", "none"});
  EXPECT_EQ(frames.exitStatus, 0) << frames.err;
  for (const fs::path& node : {null, full}) EXPECT_EQ(typeOf(node), S_IFCHR) << node << " is no longer a device";
  expectOnly({"frame_0000.png", "frame_0001.png", "full", "null"});
}

TEST_F(RenderCli, HostileStructureFailsFastInBoundedMemory) {
  // Issue 12: JSON nested 100,000 levels deep, and 20,000 teapots against a 1 GiB device (each
  // needs its own 374 KiB of posed vertices: 7.3 GiB). Both are refused before memory is spent:
  // the child's peak resident memory stays that of a process that read a small file.
  std::string deep = R"({"meshes": [{"mesh": "builtin:cube", "position": )";
  deep += std::string(100'000, '[') + std::string(100'000, ']') + "}]}";
  writeFile(dir_ / "deep.json", deep);
  std::string many = R"({"meshes": [)";
  for (int i = 0; i < 20'000; ++i)
    many += std::string(i ? ", " : "") + R"({"mesh": "builtin:teapot", "position": [)" + std::to_string(i % 100 * 2) +
            ", " + std::to_string(i / 100 * 2) + ", 0]}";
  writeFile(dir_ / "many.json", many + "]}");
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("ORBIT_DEVICE_MEMORY_LIMIT=1G");
  struct Case {
    std::string scene;
    int status;
    std::string expected;
  };
  for (const Case& c : {Case{"deep.json", 2, "deep.json: JSON nested deeper than 256 levels"},
                        Case{"many.json", 1, "GPU memory for 20000 objects (posed vertices 7470.1, "}}) {
    const ProcessResult r = runProcess(
        {ORBIT_EXECUTABLE, "render", (dir_ / c.scene).string(), "-o", (dir_ / "out.png").string()}, std::nullopt, env);
    EXPECT_EQ(r.exitStatus, c.status) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_LT(r.maxResidentKiB, 400 * 1024) << c.scene << ": peak resident memory " << r.maxResidentKiB << " KiB";
    std::printf("%s: exit %d, peak resident memory %.1f MiB\n", c.scene.c_str(), r.exitStatus,
                static_cast<double>(r.maxResidentKiB) / 1024.0);
  }
  expectOnly({"deep.json", "many.json"});
}

TEST_F(RenderCli, SigintOrSigtermStopsARenderAndWritesNothing) {
  // 1,000 teapots (22 million triangles) take seconds to draw, in parts: a signal at any time
  // before the write stops the render at the next boundary (between parts, or before writing),
  // exit 128 + signal, one line, no PNG and no temporary file.
  std::string scene = R"({"meshes": [)";
  for (int i = 0; i < 1000; ++i)
    scene += std::string(i ? ", " : "") + R"({"mesh": "builtin:teapot", "position": [)" + std::to_string(i % 40 * 2.5) +
             ", " + std::to_string(i / 40 * 2.5) + ", 0]}";
  writeFile(dir_ / "teapots.json", scene + "]}");
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path err = dir_ / "stderr.txt";
    const pid_t pid =
        orbit::testing::spawnInBackground({ORBIT_EXECUTABLE, "render", (dir_ / "teapots.json").string(), "--size",
                                           "256x256", "--samples", "1", "-o", (dir_ / "out.png").string()},
                                          orbit::testing::kOrbitEnvironment, err.string());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    int status = 0;
    // A device that draws it all in half a second leaves nothing to stop (lavapipe here: 3 s).
    if (::waitpid(pid, &status, WNOHANG) == pid) GTEST_SKIP() << "the render finished before the signal";
    ::kill(pid, sig);
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig) << readFile(err);
    const std::string text = readFile(err);
    EXPECT_EQ(text.rfind(std::string("orbit: interrupted by ") + (sig == SIGINT ? "SIGINT" : "SIGTERM"), 0), 0u)
        << text;
    EXPECT_EQ(text.find('\n'), text.size() - 1) << "not one line: " << text;
    fs::remove(err);
    expectOnly({"teapots.json"});
  }
}

}  // namespace render_cli_test
