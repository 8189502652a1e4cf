// Meshes: the built-in generators (closed, outward-facing, exact normals), smooth normals,
// the OBJ loader on files written here, and the real meshes of ../shared/models when present.
#include <gtest/gtest.h>

#include "temp_dir.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "base/error.hpp"
#include "scene/builtin_meshes.hpp"
#include "scene/mesh.hpp"
#include "scene/obj_loader.hpp"
#include "scene/teapot.hpp"

namespace mesh_test {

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

/// Vertex ids after welding positions that agree to 1e-5: seams and poles repeat a position in
/// several vertices (for their uvs or normals), and must count as one point of the surface.
std::vector<std::uint32_t> weldedIds(const Mesh& m) {
  std::map<std::array<long, 3>, std::uint32_t> idOf;
  std::vector<std::uint32_t> ids;
  for (const glm::vec3& p : m.positions) {
    const std::array<long, 3> key{std::lround(p.x * 1e5), std::lround(p.y * 1e5), std::lround(p.z * 1e5)};
    ids.push_back(idOf.try_emplace(key, static_cast<std::uint32_t>(idOf.size())).first->second);
  }
  return ids;
}

/// The triangles as welded ids, without those that welding collapses (at poles).
std::vector<std::array<std::uint32_t, 3>> weldedTriangles(const Mesh& m) {
  const std::vector<std::uint32_t> id = weldedIds(m);
  std::vector<std::array<std::uint32_t, 3>> out;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> tri{id[m.indices[t]], id[m.indices[t + 1]], id[m.indices[t + 2]]};
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0]) out.push_back(tri);
  }
  return out;
}

/// How many directed edges break closedness: a closed, consistently wound surface uses every
/// directed edge once and its reverse once.
std::size_t unpairedEdges(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> count;
  for (const auto& tri : weldedTriangles(m))
    for (int k = 0; k < 3; ++k) ++count[{tri[k], tri[(k + 1) % 3]}];
  std::size_t bad = 0;
  for (const auto& [edge, n] : count) {
    const auto reverse = count.find({edge.second, edge.first});
    if (n != 1 || reverse == count.end() || reverse->second != 1) ++bad;
  }
  return bad;
}

/// Signed volume of each connected piece (triangles sharing welded vertices), largest first.
std::vector<double> pieceVolumes(const Mesh& m) {
  const auto tris = weldedTriangles(m);
  std::vector<std::uint32_t> parent(m.positions.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto root = [&parent](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& tri : tris) {
    parent[root(tri[1])] = root(tri[0]);
    parent[root(tri[2])] = root(tri[0]);
  }
  // Positions of welded ids: any vertex with that id will do.
  const std::vector<std::uint32_t> id = weldedIds(m);
  std::vector<glm::dvec3> at(m.positions.size());
  for (std::size_t v = 0; v < id.size(); ++v) at[id[v]] = glm::dvec3(m.positions[v]);
  std::map<std::uint32_t, double> volume;
  for (const auto& tri : tris) volume[root(tri[0])] += glm::dot(at[tri[0]], glm::cross(at[tri[1]], at[tri[2]])) / 6.0;
  std::vector<double> out;
  for (const auto& [r, v] : volume) out.push_back(v);
  std::sort(out.rbegin(), out.rend());
  return out;
}

TEST(BuiltinMeshes, ClosedOutwardFacingWithUnitNormals) {
  const double pi = 3.14159265358979323846;
  const double torusScale = 1.0 / (0.7 + 0.3);
  // Volumes with a closed form; the teapot's has none (BuiltinTeapot checks it part by part).
  const std::map<std::string, std::pair<double, double>> expectedVolume{
      {"cube", {8.0, 1e-6}},
      {"sphere", {4.0 / 3.0 * pi, 0.02}},  // a 32 x 64 polyhedron is a little smaller
      {"torus", {2 * pi * pi * 0.7 * 0.3 * 0.3 * std::pow(torusScale, 3), 0.02}}};
  std::vector<std::string> names;
  for (std::string_view n : builtinMeshNames()) names.emplace_back(n);
  EXPECT_EQ(names, (std::vector<std::string>{"cube", "sphere", "torus", "teapot"}));
  for (const std::string& name : names) {
    const Mesh m = builtinMesh(name);
    ASSERT_NO_THROW(validate(m, name));
    EXPECT_EQ(unpairedEdges(m), 0u) << name;
    EXPECT_GT(signedVolume(m), 0.0) << name;
    if (const auto e = expectedVolume.find(name); e != expectedVolume.end()) {
      EXPECT_NEAR(signedVolume(m), e->second.first, e->second.first * e->second.second) << name;
    }
    const Bounds b = m.bounds();
    EXPECT_NEAR(std::max({b.max.x - b.min.x, b.max.y - b.min.y, b.max.z - b.min.z}), 2.0, 1e-5) << name;
    EXPECT_NEAR(glm::length(b.center()), 0.0, 1e-5) << name;
    for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << name;
    // Each triangle's winding agrees with its vertices' normals.
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const glm::vec3 a = m.positions[m.indices[t]], b2 = m.positions[m.indices[t + 1]],
                      c = m.positions[m.indices[t + 2]];
      const glm::vec3 g = glm::cross(b2 - a, c - a);
      if (glm::length(g) < 1e-9f) continue;  // the sphere's pole triangles are degenerate
      for (int k = 0; k < 3; ++k)
        ASSERT_GT(glm::dot(g, m.normals[m.indices[t + k]]), 0.0f) << name << " triangle " << t / 3;
    }
  }
  EXPECT_THROW(builtinMesh("teacup"), orbit::InputError);
}

/// Vertices of `m` whose mirror image (each coordinate multiplied by `flip`) has no vertex of
/// `m` within `radius`, found through a grid of cells `radius` wide.
std::size_t unmatchedMirrorImages(const Mesh& m, const glm::vec3& flip, float radius) {
  auto cell = [radius](const glm::vec3& p) {
    return std::array<long, 3>{std::lround(std::floor(p.x / radius)), std::lround(std::floor(p.y / radius)),
                               std::lround(std::floor(p.z / radius))};
  };
  std::map<std::array<long, 3>, std::vector<glm::vec3>> grid;
  for (const glm::vec3& p : m.positions) grid[cell(p)].push_back(p);
  std::size_t unmatched = 0;
  for (const glm::vec3& p : m.positions) {
    const glm::vec3 q = p * flip;
    const std::array<long, 3> c = cell(q);
    bool found = false;
    for (long dx = -1; dx <= 1 && !found; ++dx)
      for (long dy = -1; dy <= 1 && !found; ++dy)
        for (long dz = -1; dz <= 1 && !found; ++dz) {
          const auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (const glm::vec3& r : it->second) found = found || glm::distance(q, r) <= radius;
        }
    if (!found) ++unmatched;
  }
  return unmatched;
}

TEST(BuiltinTeapot, ValidatesWithOneMaterialAndUnitNormals) {
  const Mesh m = builtinMesh("teapot");
  ASSERT_NO_THROW(validate(m, "builtin:teapot"));
  EXPECT_GT(m.triangleCount(), 10000u);
  EXPECT_EQ(m.materials.size(), 1u);
  for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
  for (const glm::vec2& uv : m.uvs) {
    ASSERT_GE(std::min(uv.x, uv.y), 0.0f);
    ASSERT_LE(std::max(uv.x, uv.y), 1.0f);
  }
}

TEST(BuiltinTeapot, CentredWithLargestExtentTwoAlongTheSpout) {
  const Bounds b = builtinMesh("teapot").bounds();
  const glm::vec3 size = b.max - b.min;
  EXPECT_NEAR(glm::length(b.center()), 0.0f, 1e-5f);
  EXPECT_NEAR(size.x, 2.0f, 1e-5f);  // spout tip to handle: the largest extent
  EXPECT_LT(size.y, size.x);
  EXPECT_LT(size.z, size.x);
  EXPECT_GT(size.y, 0.8f);  // a teapot, not a disc: taller than half its length
  EXPECT_GT(size.z, 0.8f);
  // Asymmetric along X: measured from the body's axis (through the knob's top, the highest
  // point), the spout (+X) reaches farther than the handle (-X), so centring the bounds moves the
  // axis off the origin towards -X.
  const Mesh m = makeTeapot();
  const glm::vec3 top = *std::max_element(m.positions.begin(), m.positions.end(),
                                          [](const glm::vec3& p, const glm::vec3& q) { return p.y < q.y; });
  EXPECT_NEAR(top.z, 0.0f, 1e-6f);
  const float spoutReach = b.max.x - top.x, handleReach = top.x - b.min.x;
  EXPECT_GT(spoutReach, handleReach + 0.05f) << spoutReach << " vs " << handleReach;
  EXPECT_LT(top.x, -0.025f);
}

TEST(BuiltinTeapot, MirrorSymmetricInZButNotInX) {
  const Mesh m = makeTeapot();
  // Spout and handle lie in the z = 0 plane: z -> -z maps the teapot onto itself...
  EXPECT_EQ(unmatchedMirrorImages(m, glm::vec3(1, 1, -1), 1e-4f), 0u);
  // ...and x -> -x does not: the spout's mirror image lands where the handle is not.
  const std::size_t unmatched = unmatchedMirrorImages(m, glm::vec3(-1, 1, 1), 0.02f);
  EXPECT_GT(unmatched, m.positions.size() / 10) << unmatched << " of " << m.positions.size();
}

TEST(BuiltinTeapot, EveryPartIsClosedAndWoundOutwards) {
  const Mesh m = makeTeapot();
  EXPECT_EQ(unpairedEdges(m), 0u);
  // Body (with lid), spout and handle share no vertex: three closed pieces, each of positive
  // volume (an inside-out piece would have a negative one).
  const std::vector<double> volumes = pieceVolumes(m);
  ASSERT_EQ(volumes.size(), 3u);
  for (double v : volumes) EXPECT_GT(v, 0.0);
  // The body holds most of it, and less than its bounding box (2 x 1.1 x 1.1 or so).
  const Bounds b = m.bounds();
  const double box = static_cast<double>((b.max.x - b.min.x) * (b.max.y - b.min.y) * (b.max.z - b.min.z));
  EXPECT_LT(volumes[0], box / 2);
  EXPECT_GT(volumes[0], 5 * (volumes[1] + volumes[2]));
  // Winding agrees with the normals on every triangle: the face normal points the way of the
  // mean of its vertices' normals.
  std::size_t disagree = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b2 = m.positions[m.indices[t + 1]],
                    c = m.positions[m.indices[t + 2]];
    const glm::vec3 mean = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
    if (glm::dot(glm::cross(b2 - a, c - a), mean) <= 0.0f) ++disagree;
  }
  EXPECT_EQ(disagree, 0u);
}

TEST(BuiltinTeapot, DetailSetsTheTessellation) {
  const Mesh coarse = makeTeapot(4), fine = makeTeapot(16);
  EXPECT_LT(coarse.triangleCount() * 8, fine.triangleCount());
  EXPECT_EQ(unpairedEdges(coarse), 0u);
  const Bounds b = coarse.bounds();
  EXPECT_NEAR(b.max.x - b.min.x, 2.0f, 1e-5f);
  try {
    makeTeapot(3);
    ADD_FAILURE() << "detail 3 was accepted";
  } catch (const orbit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos) << e.what();
  }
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
  std::string write(const std::string& name, const std::string& text) { return temp_.write(name, text).string(); }
  orbit::testing::TempDir temp_{"orbit-obj-test"};
  const fs::path& dir_ = temp_.path();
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
  write("tex.png", "only its existence is checked here");
  const std::string path = write("m.obj",
                                 "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 2\n"
                                 "usemtl red\nf 1/1/1 2/2/1 3/3/1\n");
  const LoadedMesh loaded = loadObj(path);
  const Mesh& m = loaded.mesh;
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  ASSERT_EQ(m.triangleCount(), 1u);
  EXPECT_EQ(m.normals[0], glm::vec3(0, 0, 1));  // normalized from the file's (0, 0, 2)
  EXPECT_EQ(m.uvs[1], glm::vec2(1, 0));         // kept as in the file: v = 0 is the image's bottom
  ASSERT_LT(m.triangleMaterial[0], m.materials.size());
  const Material& red = m.materials[m.triangleMaterial[0]];
  EXPECT_EQ(red.diffuse, glm::vec3(1, 0, 0));
  EXPECT_EQ(fs::path(red.diffuseTexture), dir_ / "tex.png");
}

TEST_F(ObjFiles, TexturesResolveAgainstTheFolderOfTheirMtl) {
  // The .mtl sits in a subfolder and names its texture relative to itself, once with the
  // backslashes of a file written on Windows.
  fs::create_directories(dir_ / "materials" / "maps");
  write("materials/maps/wood.png", "x");
  write("materials/maps/tile.png", "x");
  write("materials/a.mtl",
        "newmtl wood\nKd 1 1 1\nmap_Kd maps/wood.png\nnewmtl tile\nKd 1 1 1\nmap_Kd maps\\tile.png\n");
  const std::string path = write("two.obj",
                                 "mtllib materials/a.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                 "usemtl wood\nf 1 2 3\nusemtl tile\nf 2 4 3\n");
  const LoadedMesh loaded = loadObj(path);
  EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  const Mesh& m = loaded.mesh;
  ASSERT_EQ(m.triangleCount(), 2u);
  EXPECT_EQ(m.materials[m.triangleMaterial[0]].name, "wood");
  EXPECT_EQ(fs::path(m.materials[m.triangleMaterial[0]].diffuseTexture), dir_ / "materials/maps/wood.png");
  EXPECT_EQ(m.materials[m.triangleMaterial[1]].name, "tile");
  EXPECT_EQ(fs::path(m.materials[m.triangleMaterial[1]].diffuseTexture), dir_ / "materials/maps/tile.png");
}

TEST_F(ObjFiles, AMissingTextureIsAWarningAndKeepsTheColour) {
  write("m.mtl", "newmtl green\nKd 0 1 0\nmap_Kd gone.png\n");
  const std::string path = write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl green\nf 1 2 3\n");
  const LoadedMesh loaded = loadObj(path);
  const Material& green = loaded.mesh.materials[loaded.mesh.triangleMaterial[0]];
  EXPECT_EQ(green.name, "green");
  EXPECT_EQ(green.diffuse, glm::vec3(0, 1, 0));
  EXPECT_TRUE(green.diffuseTexture.empty()) << green.diffuseTexture;
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const std::string& w = loaded.warnings.front();
  EXPECT_NE(w.find(path), std::string::npos) << w;                          // which OBJ
  EXPECT_NE(w.find("green"), std::string::npos) << w;                       // which material
  EXPECT_NE(w.find((dir_ / "gone.png").string()), std::string::npos) << w;  // which file
}

TEST_F(ObjFiles, BadFilesNameThemselves) {
  const std::string garbage = write("garbage.obj", std::string("\x7f"
                                                               "ELF\x01\x02\x03\0\0\xff\xfe",
                                                               12));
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

TEST(ObjText, CoordinatesThatAreNotNumbersAreRefusedWithTheirLine) {
  // tinyobjloader alone reads these as 0; whatever ends the lines (\n, \r\n, \r).
  for (const char* end : {"\n", "\r\n", "\r"}) {
    const auto text = [end](std::initializer_list<const char*> lines) {
      std::string t;
      for (const char* l : lines) t += std::string(l) + end;
      return t;
    };
    struct Bad {
      const char* line;
      const char* says;
    };
    for (const Bad& bad :
         {Bad{"v 0 nan 0", "'nan' is not a number"}, Bad{"vn inf 0 1", "'inf' is not a number"},
          Bad{"  vt 0.5 abc", "'abc' is not a number"}, Bad{"v 1,5 0 0", "'1,5' is not a number"},
          Bad{"v 1.2.3 0 0", "'1.2.3' is not a number"}, Bad{"v . 0 0", "'.' is not a number"},
          Bad{"v - 0 0", "'-' is not a number"}, Bad{"v 1e 0 0", "'1e' is not a number"},
          Bad{"v 1e1234567890 0 0", "'1e1234567890' is not a number"},
          Bad{"v 1 2", "a 'v' line needs 3 numbers, it has 2"},
          Bad{"v 1 2 # 3", "a 'v' line needs 3 numbers, it has 2"},
          Bad{"vn 0 1", "a 'vn' line needs 3 numbers, it has 2"}, Bad{"vt ", "a 'vt' line needs 1 number, it has 0"}}) {
      try {
        parseObj(text({"# a triangle", "v 0 0 0", "v 1 0 0", "v 0 1 0", bad.line, "f 1 2 3"}), "/nonexistent",
                 "OBJ 't'");
        ADD_FAILURE() << bad.line << " was accepted";
      } catch (const orbit::InputError& e) {
        EXPECT_NE(std::string(e.what()).find(std::string("OBJ 't': line 5: ") + bad.says), std::string::npos)
            << bad.line << ": " << e.what();
      }
    }
    // Numbers in every form tinyobjloader reads, a comment after them, and vertex colours.
    const LoadedMesh ok = parseObj(text({"v -1.5e+0 +0 .5 # a comment", "v 1. 0 0 0.2 0.4 0.6", "v 0 1E-3 0", "vt 0",
                                         "vn 0 0 1", "f 1/1/1 2/1/1 3/1/1"}),
                                   "/nonexistent", "OBJ 't'");
    EXPECT_EQ(ok.mesh.positions.size(), 3u);
    EXPECT_FLOAT_EQ(ok.mesh.positions[0].x, -1.5f);
  }
}

TEST(ObjText, SkinWeightLinesAreIgnored) {
  // fuzz/regressions/obj: a joint number beyond int was undefined behaviour inside tinyobjloader
  // (the sanitizer build, which compiles its parser instrumented, aborted on it).
  const LoadedMesh loaded =
      parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\n\tvw 0 1e30 0.5\nvw 2 5 1\nf 1 2 3\n", "/nonexistent", "OBJ 'w'");
  EXPECT_EQ(loaded.mesh.positions.size(), 3u);
  EXPECT_EQ(loaded.mesh.indices.size(), 3u);
}

TEST(ObjText, NormalsBeyondFloatRangeAreRefusedAndLargeOnesNormalized) {
  // fuzz/regressions/obj: a vn beyond float range became a NaN normal when normalized.
  try {
    parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 6e104 0 1\nf 1//1 2//1 3//1\n", "/nonexistent", "OBJ 'n'");
    ADD_FAILURE() << "an infinite normal was accepted";
  } catch (const orbit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OBJ 'n': a vertex normal is not finite"), std::string::npos) << e.what();
  }
  // Finite, but its squared length overflows a float: normalized in double all the same.
  const LoadedMesh big =
      parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 3e30 0 4e30\nf 1//1 2//1 3//1\n", "/nonexistent", "OBJ 'n'");
  ASSERT_EQ(big.mesh.normals.size(), 3u);
  EXPECT_FLOAT_EQ(big.mesh.normals[0].x, 0.6f);
  EXPECT_FLOAT_EQ(big.mesh.normals[0].z, 0.8f);
}

TEST(ObjText, AFaceCutShortIsRefused) {
  try {
    parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2", "/nonexistent", "OBJ 'cut'");
    ADD_FAILURE() << "a two-vertex face was accepted";
  } catch (const orbit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OBJ 'cut': a face has fewer than three vertices"), std::string::npos)
        << e.what();
  }
}

/// A convex polygon of `corners` corners on the unit circle, as one OBJ face.
std::string polygonObj(std::size_t corners) {
  std::string obj;
  for (std::size_t k = 0; k < corners; ++k) {
    const double a = 2.0 * 3.14159265358979323846 * double(k) / double(corners);
    obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
  }
  obj += "f";
  for (std::size_t k = 1; k <= corners; ++k) obj += " " + std::to_string(k);
  return obj + "\n";
}

TEST(ObjText, AFaceOfMoreThan1024CornersIsRefusedBeforeTriangulation) {
  // The fuzzer's face of 12,297 corners (fuzz/regressions/obj) took tinyobjloader's ear clipping
  // more than 10 s. 1,024 corners triangulate into 1,022 triangles; one more is refused.
  EXPECT_EQ(parseObj(polygonObj(1024), "/nonexistent", "OBJ 'gon'").mesh.triangleCount(), 1022u);
  try {
    parseObj(polygonObj(1025), "/nonexistent", "OBJ 'gon'");
    ADD_FAILURE() << "a face of 1025 corners was accepted";
  } catch (const orbit::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("OBJ 'gon': line 1026: a face of 1025 corners; at most 1024 are read"),
              std::string::npos)
        << e.what();
  }
}

TEST(SharedModels, LoadWithTheCountsOfTheirReadme) {
  const fs::path models = ORBIT_SHARED_MODELS;
  if (!fs::exists(models))
    GTEST_SKIP() << "no " << models << " (a fresh clone has no ../shared): real meshes not tested";
  const struct {
    const char* file;
    std::size_t triangles;
  } expected[] = {{"spot_control_mesh.obj", 372},
                  {"spot.obj", 5856},
                  {"teapot.obj", 6320},
                  {"spot_textured/spot.obj", 5856},
                  {"stanford-bunny.obj", 69451}};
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

}  // namespace mesh_test

namespace orbit::scene {
namespace mesh_test {

TEST(MeshClosed, BuiltinsAreClosedAndABrokenCubeIsNot) {
  for (std::string_view name : builtinMeshNames()) EXPECT_TRUE(builtinMesh(name).closed) << name;
  Mesh holed = makeCube();
  holed.indices.resize(holed.indices.size() - 3);  // one triangle missing: a hole
  holed.triangleMaterial.pop_back();
  EXPECT_FALSE(isClosed(holed));
  Mesh flipped = makeCube();
  std::swap(flipped.indices[1], flipped.indices[2]);  // one triangle wound the other way
  EXPECT_FALSE(isClosed(flipped));
  EXPECT_TRUE(isClosed(makeCube()));
}

TEST(MeshClosed, TetrahedronByHand) {
  // Four outward-wound faces of a tetrahedron: closed; drop one face, or repeat one: not.
  const std::vector<std::uint32_t> tetra = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  EXPECT_TRUE(isClosed(tetra, 4));
  EXPECT_FALSE(isClosed(std::span(tetra).first(9), 4));
  std::vector<std::uint32_t> doubled = tetra;
  doubled.insert(doubled.end(), {0, 2, 1});
  EXPECT_FALSE(isClosed(doubled, 4));
  // A degenerate triangle changes nothing.
  std::vector<std::uint32_t> withDegenerate = tetra;
  withDegenerate.insert(withDegenerate.end(), {1, 1, 2});
  EXPECT_TRUE(isClosed(withDegenerate, 4));
}

TEST(MeshClosed, TheSharedBunnyHasHoles) {
  const std::string bunny = std::string(ORBIT_SHARED_MODELS) + "/stanford-bunny.obj";
  if (!std::filesystem::exists(bunny)) GTEST_SKIP() << bunny << " is absent";
  EXPECT_FALSE(loadObj(bunny).mesh.closed);
}

}  // namespace mesh_test
}  // namespace orbit::scene

// ---- optimizeTriangleOrder ---------------------------------------------------------------------

namespace mesh_order_test {

using namespace orbit::scene;

/// Each triangle as its smallest rotation (winding kept) with its material, sorted: what a
/// reordering must leave unchanged.
std::vector<std::array<std::uint32_t, 4>> triangleSet(const Mesh& m) {
  std::vector<std::array<std::uint32_t, 4>> set;
  for (std::size_t t = 0; t < m.triangleCount(); ++t) {
    std::array<std::uint32_t, 3> v{m.indices[3 * t], m.indices[3 * t + 1], m.indices[3 * t + 2]};
    while (v[0] != std::min({v[0], v[1], v[2]})) std::rotate(v.begin(), v.begin() + 1, v.end());
    set.push_back({v[0], v[1], v[2], m.triangleMaterial[t]});
  }
  std::sort(set.begin(), set.end());
  return set;
}

/// Vertices shaded per triangle with a FIFO cache of 16, as a rasterizer's vertex reuse works:
/// the figure vertex-cache order lowers (written out here, not meshoptimizer's own analysis).
double missesPerTriangle(const Mesh& m) {
  std::vector<std::uint32_t> cache;
  std::size_t misses = 0;
  for (const std::uint32_t v : m.indices) {
    if (std::find(cache.begin(), cache.end(), v) != cache.end()) continue;
    ++misses;
    cache.push_back(v);
    if (cache.size() > 16) cache.erase(cache.begin());
  }
  return double(misses) / double(m.triangleCount());
}

TEST(TriangleOrder, KeepsEveryTriangleAndItsMaterialGroupsMaterialsAndReusesVertices) {
  const Mesh m = builtinMesh("torus");
  // Shuffle the triangles (a scanned mesh's order can be about this bad) and give them two
  // materials, interleaved.
  std::vector<std::uint32_t> order(m.triangleCount());
  for (std::uint32_t t = 0; t < order.size(); ++t) order[t] = t;
  std::uint32_t state = 7;
  for (std::size_t i = order.size(); i > 1; --i) {
    state = state * 1664525u + 1013904223u;
    std::swap(order[i - 1], order[state % i]);
  }
  Mesh shuffled = m;
  shuffled.materials.push_back(orbit::scene::colorMaterial("second", glm::vec3(0.2f)));
  for (std::size_t t = 0; t < order.size(); ++t) {
    std::copy_n(m.indices.begin() + 3 * order[t], 3, shuffled.indices.begin() + 3 * t);
    shuffled.triangleMaterial[t] = static_cast<std::uint32_t>(t % 2);
  }
  Mesh optimized = shuffled;
  optimizeTriangleOrder(optimized);
  EXPECT_EQ(triangleSet(optimized), triangleSet(shuffled));
  EXPECT_TRUE(std::is_sorted(optimized.triangleMaterial.begin(), optimized.triangleMaterial.end()));
  EXPECT_EQ(optimized.positions, shuffled.positions);  // vertices untouched
  const double before = missesPerTriangle(shuffled), after = missesPerTriangle(optimized);
  std::printf("vertices shaded per triangle: %.2f shuffled, %.2f in vertex-cache order\n", before, after);
  EXPECT_LT(after, 0.6 * before);
}

}  // namespace mesh_order_test
