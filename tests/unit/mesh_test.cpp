// Meshes: the built-in generators (closed, outward-facing, exact normals), smooth normals,
// the OBJ loader on files written here, and the real meshes of ../shared/models when present.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <glm/geometric.hpp>

#include "math/error.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/obj_loader.hpp"

namespace {

using namespace orbit::scene;
namespace fs = std::filesystem;

/// Signed volume enclosed by the triangles (divergence theorem): positive when every face is
/// counter-clockwise seen from outside.
double signedVolume(const Mesh& m) {
  double v = 0.0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

TEST(BuiltinMeshes, ClosedOutwardFacingWithUnitNormals) {
  const double pi = 3.14159265358979323846;
  const double torusScale = 1.0 / (0.7 + 0.3);
  const struct {
    const char* name;
    double volume, tolerance;
  } expected[] = {{"cube", 8.0, 1e-6},
                  {"sphere", 4.0 / 3.0 * pi, 0.02},  // a 32 x 64 polyhedron is a little smaller
                  {"torus", 2 * pi * pi * 0.7 * 0.3 * 0.3 * std::pow(torusScale, 3), 0.02}};
  ASSERT_EQ(builtinMeshNames().size(), std::size(expected));
  for (const auto& e : expected) {
    const Mesh m = builtinMesh(e.name);
    ASSERT_NO_THROW(validate(m, e.name));
    EXPECT_NEAR(signedVolume(m), e.volume, e.volume * e.tolerance) << e.name;
    const Bounds b = m.bounds();
    EXPECT_NEAR(std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z}), 2.0, 1e-5) << e.name;
    EXPECT_NEAR(glm::length(b.center()), 0.0, 1e-5) << e.name;
    for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << e.name;
    // Each triangle's winding agrees with its vertices' normals.
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::vec3 a = m.positions[m.indices[t]], b2 = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      const glm::vec3 g = glm::cross(b2 - a, c - a);
      if (glm::length(g) < 1e-9f) continue;  // the sphere's pole triangles are degenerate
      for (int k = 0; k < 3; ++k) ASSERT_GT(glm::dot(g, m.normals[m.indices[t + k]]), 0.0f) << e.name << " triangle " << t / 3;
    }
  }
  EXPECT_THROW(builtinMesh("teacup"), orbit::InputError);
}

TEST(SmoothNormals, AreAreaWeighted) {
  // One vertex shared by a big triangle in the z = 0 plane and a small one in the x = 0 plane:
  // its normal leans towards the big one's (0, 0, 1) by the ratio of their areas.
  const std::vector<glm::vec3> p{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::uint32_t> idx{0, 1, 2, 0, 3, 4};
  const std::vector<glm::vec3> n = smoothNormals(p, idx);
  // Areas 8 and 0.5: (0.5, 0, 8) normalized.
  const glm::vec3 expected = glm::normalize(glm::vec3(0.5f, 0.0f, 8.0f));
  EXPECT_NEAR(glm::distance(n[0], expected), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(n[1], glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(n[3], glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
}

class ObjFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orbit_obj_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(ObjFiles, PolygonsAreTriangulatedAndNormalsComputed) {
  // A unit square as one quad and a pentagon beside it, no normals: 2 + 3 triangles, all
  // facing +Z, and a missing .mtl that is only a warning.
  const std::string path = write("poly.obj",
                                 "mtllib missing.mtl\n"
                                 "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                 "v 2 0 0\nv 3 0 0\nv 3.5 1 0\nv 2.5 2 0\nv 1.5 1 0\n"
                                 "f 1 2 3 4\nf 5 6 7 8 9\n");
  const LoadedMesh loaded = loadObj(path);
  EXPECT_EQ(loaded.mesh.triangleCount(), 5u);
  EXPECT_EQ(loaded.mesh.positions.size(), 9u);
  for (const glm::vec3& n : loaded.mesh.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  ASSERT_FALSE(loaded.warnings.empty());
  EXPECT_NE(loaded.warnings.front().find(path), std::string::npos) << loaded.warnings.front();
}

TEST_F(ObjFiles, FileNormalsUvsAndMaterialsAreKept) {
  write("m.mtl", "newmtl red\nKd 1 0 0\nmap_Kd tex.png\n");
  const std::string path = write("m.obj",
                                 "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\n"
                                 "usemtl red\nf 1/1/1 2/2/1 3/3/1\n");
  const Mesh m = loadObj(path).mesh;
  ASSERT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));  // normalized from the file's (0, 0, 2)
  EXPECT_EQ(m.uvs[1], glm::vec2(1, 0));
  ASSERT_LT(m.triangleMaterial[0], m.materials.size());
  const Material& red = m.materials[m.triangleMaterial[0]];
  EXPECT_EQ(red.diffuse, glm::vec3(1, 0, 0));
  EXPECT_EQ(fs::path(red.diffuseTexture), dir_ / "tex.png");
}

TEST_F(ObjFiles, BadFilesNameThemselves) {
  const std::string garbage = write("garbage.obj", std::string("\x7f" "ELF\x01\x02\x03\0\0\xff\xfe", 12));
  const std::string empty = write("empty.obj", "");
  const std::string range = write("range.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const std::string negative = write("neg.obj", "v 0 0 0\nf -1 -2 -3\n");
  for (const std::string& bad : {(dir_ / "missing.obj").string(), dir_.string(), empty, garbage, range, negative}) {
    try {
      loadObj(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const orbit::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(SharedModels, LoadWithTheCountsOfTheirReadme) {
  const fs::path models = ORBIT_SHARED_MODELS;
  if (!fs::exists(models)) GTEST_SKIP() << "no " << models << " (a fresh clone has no ../shared): real meshes not tested";
  const struct {
    const char* file;
    std::size_t triangles;
  } expected[] = {{"spot_control_mesh.obj", 372}, {"spot.obj", 5856}, {"teapot.obj", 6320},
                  {"spot_textured/spot.obj", 5856}, {"stanford-bunny.obj", 69451}};
  for (const auto& e : expected) {
    const LoadedMesh loaded = loadObj((models / e.file).string());
    EXPECT_EQ(loaded.mesh.triangleCount(), e.triangles) << e.file;
    const Bounds b = loaded.mesh.bounds();
    EXPECT_GT(b.radius(), 0.0f) << e.file;
    for (const glm::vec3& n : loaded.mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f) << e.file;
  }
  const Mesh textured = loadObj((models / "spot_textured/spot.obj").string()).mesh;
  bool hasTexture = false;
  for (const Material& m : textured.materials) hasTexture = hasTexture || !m.diffuseTexture.empty();
  EXPECT_TRUE(hasTexture);
}

}  // namespace
