// `orbit align` as a user runs it: ICP of the bunny (an OBJ the test writes from the shared
// model's vertices, moved by a known transform) onto the shared model, posed on the GPU and on
// the CPU: both print the same result, digit for digit, and it is the transform the test applied;
// `-o` writes the source moved onto the target; the target as bare points with its normals
// estimated; the text point format; and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "orbit_process.hpp"
#include "temp_dir.hpp"

namespace align_cli_test {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::readFile;

ProcessResult orbit(std::vector<std::string> args) { return orbit::testing::runOrbit(std::move(args)); }

const fs::path kBunny = fs::path(ORBIT_SHARED_MODELS) / "stanford-bunny.obj";

/// The bunny's `v` lines.
std::vector<glm::dvec3> bunnyVertices() {
  std::vector<glm::dvec3> v;
  std::istringstream in(readFile(kBunny));
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) != 0) continue;
    glm::dvec3 p;
    std::sscanf(line.c_str() + 2, "%lf %lf %lf", &p.x, &p.y, &p.z);
    v.push_back(p);
  }
  return v;
}

class AlignCli : public ::testing::Test {
 protected:
  orbit::testing::TempDir temp_{"orbit-align"};
  fs::path dir_ = temp_.path();
};

TEST_F(AlignCli, IcpOfTheBunnyOnTheGpuAndTheCpuPrintsTheSameTransformAndItIsTheOneApplied) {
  if (!fs::exists(kBunny)) GTEST_SKIP() << ORBIT_SHARED_MODELS << " lacks the Stanford bunny";
  // Every 3rd vertex, moved by the inverse of (20° about (1, 2, 2)/3, then + (0.02, 0, -0.01)):
  // ICP's answer, mapping this source onto the bunny, is that transform itself.
  const glm::dquat turn = glm::angleAxis(glm::radians(20.0), glm::normalize(glm::dvec3(1, 2, 2)));
  const glm::dvec3 shift(0.02, 0.0, -0.01);
  std::string source;
  char line[128];
  for (std::size_t i = 0; const glm::dvec3& p : bunnyVertices())
    if (i++ % 3 == 0) {
      const glm::dvec3 q = glm::conjugate(turn) * (p - shift);
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", q.x, q.y, q.z);
      source += line;
    }
  temp_.write("scan.xyz", source);
  // The target once more as bare points, x y z a line (float digits, as tinyobjloader reads the
  // OBJ), its normals then fitted to 10 neighbours by orbit.
  std::string bare;
  for (const glm::dvec3& p : bunnyVertices()) {
    std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", float(p.x), float(p.y), float(p.z));
    bare += line;
  }
  temp_.write("bunny.xyz", bare);
  std::string printed[3];
  for (int k = 0; k < 3; ++k) {
    std::vector<std::string> args = {
        "align",    (dir_ / "scan.xyz").string(), kBunny.string(),  "--method", "icp-plane", "--json",
        "--posing", k == 1 ? "cpu" : "gpu",       "--max-distance", "0.05"};
    if (k == 2) {
      args[2] = (dir_ / "bunny.xyz").string();
      args.insert(args.end(), {"--estimate-normals", "10"});
    }
    const ProcessResult r = orbit(args);
    ASSERT_EQ(r.exitStatus, 0) << r.err;
    EXPECT_EQ(r.err, "");
    printed[k] = r.out;
  }
  EXPECT_EQ(printed[0], printed[1]) << "the GPU's posing and the CPU's gave different answers";
  for (int k : {0, 2}) {
    const nlohmann::json j = nlohmann::json::parse(printed[k]);
    const std::vector<double> q = j["rotation"]["quat_wxyz"];
    const glm::dquat found(q[0], q[1], q[2], q[3]);
    // The source is a subset of the target: whatever the normals, the pairs' residuals vanish
    // only at the transform applied.
    EXPECT_LT(std::abs(std::abs(glm::dot(found, turn)) - 1.0), 1e-12) << k;
    const std::vector<double> t = j["translation"];
    EXPECT_LT(glm::length(glm::dvec3(t[0], t[1], t[2]) - shift), 1e-8) << k;
    EXPECT_EQ(j["stopped"], "converged") << k;
    EXPECT_LT(j["rmse"].get<double>(), 1e-7) << k;  // the source's 17 digits, the target's float vertices
    EXPECT_GT(j["fitness"].get<double>(), 0.999) << k;
    EXPECT_EQ(j["target_normals"], k == 0 ? "from the file" : "estimated from 10 neighbours");
    for (const char* key : {"matrix", "axis_angle", "rotvec"}) EXPECT_TRUE(j["rotation"].contains(key)) << key;
  }
}

TEST_F(AlignCli, HornOnPointFilesWritesTheSourceMovedOntoTheTarget) {
  // Four points and the same four turned 90° about z and moved: the printed transform, and
  // aligned.obj's vertices on the target's.
  temp_.write("a.xyz", "0 0 0\n1 0 0\n0 2 0\n0 0 3\n");
  temp_.write("b.xyz", "# turned and moved\n5 6 7\n5 7 7\n3 6 7\n5 6 10\n");
  const ProcessResult r = orbit({"align", (dir_ / "a.xyz").string(), (dir_ / "b.xyz").string(), "--method", "horn",
                                 "-o", (dir_ / "aligned.obj").string()});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_NE(r.out.find("translation  [5, 6, 7]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("angle 90"), std::string::npos) << r.out;
  std::istringstream obj(readFile(dir_ / "aligned.obj"));
  std::vector<glm::dvec3> v;
  for (std::string l; std::getline(obj, l);)
    if (l.rfind("v ", 0) == 0) {
      glm::dvec3 p;
      std::sscanf(l.c_str() + 2, "%lf %lf %lf", &p.x, &p.y, &p.z);
      v.push_back(p);
    }
  const glm::dvec3 expected[4] = {{5, 6, 7}, {5, 7, 7}, {3, 6, 7}, {5, 6, 10}};
  ASSERT_EQ(v.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_LT(glm::length(v[std::size_t(i)] - expected[i]), 1e-7) << i;
}

TEST_F(AlignCli, BadInputIsOneLineAndExitStatusTwo) {
  temp_.write("empty.xyz", "");
  temp_.write("nan.xyz", "0 0 0\n1 nan 0\n0 1 0\n");
  temp_.write("three.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  temp_.write("four.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  temp_.write("line.xyz", "0 0 0\n1 1 1\n2 2 2\n3 3 3\n");
  temp_.write("five.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 2 3 4\n");
  const std::string d = dir_.string() + "/";
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"align", d + "empty.xyz", d + "four.xyz"}, d + "empty.xyz: no points"},
      {{"align", d + "nan.xyz", d + "four.xyz"}, d + "nan.xyz: line 2: 'nan' is not finite"},
      {{"align", d + "three.xyz", d + "four.xyz", "--method", "horn"}, "pairs points by index: 3 source and 4 target"},
      {{"align", d + "four.xyz", d + "four.xyz", "--method", "kabsch"},
       "--method 'kabsch': expected horn, icp or icp-plane"},
      {{"align", d + "line.xyz", d + "line.xyz", "--method", "horn"}, "collinear or fewer than 3 distinct points"},
      {{"align", d + "five.xyz", d + "four.xyz"}, "five.xyz: line 5: expected x y z or x y z nx ny nz, got 4 numbers"},
      {{"align", d + "four.xyz", d + "four.xyz", "--method", "icp-plane"},
       "point-to-plane ICP needs the target's normals"},
      {{"align", d + "four.xyz", d + "four.xyz", "--trim", "1"}, "--trim must be in [0, 1)"},
      {{"align", d + "missing.xyz", d + "four.xyz"}, d + "missing.xyz"},
      {{"align", d + "four.xyz", d + "four.xyz", "-o", d + "four.xyz"}, "four.xyz: it is an input of this command"},
      {{"align", d + "four.xyz", d + "four.xyz", "--max-distance", "1e-30", "--init", "axis-angle:0,0,1,40"},
       "ICP found no transform: too few pairs (is --max-distance 1e-30 too small?)"},
      {{"align", d + "four.xyz", d + "four.xyz", "--method", "horn", "--max-iterations", "30"},
       "--method horn pairs points by index and solves once"},
      {{"align", d + "four.xyz", d + "four.xyz", "--method", "icp-plane", "--estimate-normals", "2"},
       "--estimate-normals '2' must be a whole number from 3 to 100"},
      {{"align", d + "four.xyz", d + "four.xyz", "--estimate-normals", "10"},
       "--estimate-normals is for --method icp-plane"},
  };
  for (const auto& c : cases) {
    const ProcessResult r = orbit(c.args);
    EXPECT_EQ(r.exitStatus, 2) << c.message << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_EQ(readFile(dir_ / "four.xyz"), "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");  // an input named by -o is left alone
}

}  // namespace align_cli_test
