// The `orbit rotation` and `orbit slerp` processes: JSON on stdout for good input; for bad
// input exit status 2, exactly one line on stderr and nothing on stdout (docs/design.md).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/convert.hpp"
#include "math/euler.hpp"
#include "rotation_testing.hpp"
#include "subprocess.hpp"

namespace cli_test {

using nlohmann::json;
using orbit::testing::ProcessResult;
using orbit::testing::rotationDiff;
using orbit::testing::runProcess;
namespace m = orbit::math;

ProcessResult orbit(std::vector<std::string> args) {
  args.insert(args.begin(), ORBIT_EXECUTABLE);
  return runProcess(args);
}

json okJson(const std::vector<std::string>& args) {
  const ProcessResult r = orbit(args);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return json::parse(r.out);
}

m::Quat quatOf(const json& j) {
  const auto v = j.at("quat_wxyz").get<std::vector<double>>();
  return m::Quat(v.at(0), v.at(1), v.at(2), v.at(3));
}

const double kHalf = std::sqrt(0.5);

TEST(CliRotation, EverySpecFormNamesTheSameQuarterTurnAboutZ) {
  // 90° about +z, written in each SPEC form; the expected output is worked out by hand.
  const std::vector<std::string> specs = {"quat:0.7071067811865476,0,0,0.7071067811865476",
                                          "quat:-2,0,0,-2",  // scale and sign are free
                                          "matrix:0,-1,0,1,0,0,0,0,1",
                                          "axis-angle:0,0,1,90",
                                          "axis-angle:0,0,5,90",
                                          "axis-angle:0,0,-1,-90",
                                          "rotvec:0,0,1.5707963267948966",
                                          "euler:xyz:0,0,90",
                                          "euler:ZYX:90,0,0",
                                          "euler:zxz:90,0,0",
                                          "euler:YXY:-90,90,90"};
  for (const std::string& spec : specs) {
    const json j = okJson({"rotation", spec});
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"axis_angle", "matrix", "quat_wxyz", "rotvec"})) << spec;
    EXPECT_LT(rotationDiff(quatOf(j), m::Quat(kHalf, 0, 0, kHalf)), 1e-15) << spec;
    EXPECT_GE(j["quat_wxyz"][0].get<double>(), 0.0);
    const auto rows = j["matrix"].get<std::vector<std::vector<double>>>();
    const double expected[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(rows.at(r).at(c), expected[r][c], 1e-15) << spec;
    EXPECT_NEAR(j["axis_angle"]["angle_deg"].get<double>(), 90.0, 1e-12) << spec;
    EXPECT_NEAR(j["axis_angle"]["axis"][2].get<double>(), 1.0, 1e-15) << spec;
    EXPECT_NEAR(j["rotvec"][2].get<double>(), m::kPi / 2, 1e-15) << spec;
    EXPECT_NEAR(j["rotvec"][0].get<double>(), 0.0, 1e-15) << spec;
  }
}

TEST(CliRotation, KeysComeInTheDesignOrder) {
  const ProcessResult r = orbit({"rotation", "axis-angle:1,2,3,40", "--to", "euler:xyz"});
  ASSERT_EQ(r.exitStatus, 0);
  std::size_t last = 0;
  for (const char* key : {"\"quat_wxyz\"", "\"matrix\"", "\"axis_angle\"", "\"rotvec\"", "\"euler\""}) {
    const std::size_t at = r.out.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    EXPECT_GE(at, last) << key;
    last = at;
  }
}

TEST(CliRotation, NumbersRoundTripToTheLastBit) {
  // What is printed parses back to exactly the doubles the library computes (the command
  // normalizes the parsed rotation and takes the w >= 0 representative).
  const std::string spec = "axis-angle:0.3,-0.8,0.52,123.456";
  const json j = okJson({"rotation", spec});
  const m::Quat q = m::canonical(m::normalize(m::toQuat(m::AxisAngle{m::Vec3(0.3, -0.8, 0.52), m::radians(123.456)})));
  EXPECT_EQ(j["quat_wxyz"].get<std::vector<double>>(), (std::vector<double>{q.w, q.x, q.y, q.z}));
  const m::Mat3 mat = m::toMat3(q);
  EXPECT_EQ(j["matrix"][1][2].get<double>(), m::at(mat, 1, 2));
}

TEST(CliRotation, EveryEulerConventionReproducesTheRotation) {
  const std::string spec = "quat:0.3,-0.5,0.7,0.2";
  const m::Quat q = m::normalize(m::Quat(0.3, -0.5, 0.7, 0.2));
  for (const m::EulerSequence& seq : m::allEulerSequences()) {
    const json j = okJson({"rotation", spec, "--to", "euler:" + seq.name()});
    const json& e = j.at("euler");
    EXPECT_EQ(e.at("seq"), seq.name());
    EXPECT_EQ(e.at("gimbal_lock"), false);
    const auto deg = e.at("angles_deg").get<std::vector<double>>();
    ASSERT_EQ(deg.size(), 3u);
    // Rebuild the rotation from the printed angles with elementary rotations.
    const m::Mat3 a = m::axisRotation(seq.axes[0], m::radians(deg[0]));
    const m::Mat3 b = m::axisRotation(seq.axes[1], m::radians(deg[1]));
    const m::Mat3 c = m::axisRotation(seq.axes[2], m::radians(deg[2]));
    const m::Mat3 rebuilt = seq.intrinsic ? a * b * c : c * b * a;
    EXPECT_LT(rotationDiff(m::toQuat(rebuilt), q), 1e-14) << seq.name();
    EXPECT_LE(std::abs(deg[0]), 180.0);
    EXPECT_LE(std::abs(deg[2]), 180.0);
    if (seq.isProperEuler()) {
      EXPECT_GE(deg[1], 0.0);
      EXPECT_LE(deg[1], 180.0);
    } else {
      EXPECT_LE(std::abs(deg[1]), 90.0);
    }
  }
}

TEST(CliRotation, ReportsGimbalLock) {
  const json j = okJson({"rotation", "euler:xyz:10,90,20", "--to", "euler:xyz"});
  EXPECT_EQ(j["euler"]["gimbal_lock"], true);
  EXPECT_EQ(j["euler"]["angles_deg"][2], 0.0);
  // Rz(20) Ry(90) Rx(10) = Ry(90) Rx(10 - 20): the first angle absorbs the third.
  EXPECT_NEAR(j["euler"]["angles_deg"][0].get<double>(), -10.0, 1e-12);
  EXPECT_NEAR(j["euler"]["angles_deg"][1].get<double>(), 90.0, 1e-12);
}

TEST(CliSlerp, KnownValuesShortAndLong) {
  // A quarter of the way from identity to 90° about +y is 22.5° about +y...
  const m::Quat q = quatOf(okJson({"slerp", "quat:1,0,0,0", "axis-angle:0,1,0,90", "--t", "0.25"}));
  EXPECT_LT(rotationDiff(q, m::Quat(std::cos(m::radians(11.25)), 0, std::sin(m::radians(11.25)), 0)), 1e-15);
  // ...and the long way, a quarter of 270° about -y.
  const m::Quat l = quatOf(okJson({"slerp", "quat:1,0,0,0", "axis-angle:0,1,0,90", "--t", "0.25", "--long"}));
  EXPECT_LT(rotationDiff(l, m::Quat(std::cos(m::radians(33.75)), 0, -std::sin(m::radians(33.75)), 0)), 1e-15);
  // Negative t extrapolates; the sign of a quaternion input does not change the short way.
  const m::Quat e =
      quatOf(okJson({"slerp", "quat:1,0,0,0", "quat:-0.7071067811865476,0,-0.7071067811865476,0", "--t", "-0.5"}));
  EXPECT_LT(rotationDiff(e, m::Quat(std::cos(m::radians(-22.5)), 0, std::sin(m::radians(-22.5)), 0)), 1e-15);
  const ProcessResult raw = orbit({"slerp", "quat:1,0,0,0", "axis-angle:0,1,0,90", "--t=1"});
  EXPECT_EQ(raw.out.rfind("{\"quat_wxyz\": [", 0), 0u) << raw.out;
}

TEST(CliHelp, TopLevelAndSubcommandsShowUsageWithAnExample) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"--help"},
                                                                                    {"rotation", "--help"},
                                                                                    {"slerp", "--help"},
                                                                                    {"devices", "--help"},
                                                                                    {"bench", "--help"},
                                                                                    {"bench", "rotate", "--help"}}) {
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, 0);
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Example"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("orbit "), std::string::npos) << r.out;
  }
}

struct BadInput {
  std::vector<std::string> args;
  const char* mentions;  ///< a word the one-line error must contain
};

TEST(CliErrors, BadInputIsOneLineOnStderrExitTwoAndNothingOnStdout) {
  const std::vector<BadInput> cases = {
      {{}, "subcommand"},
      {{"frobnicate"}, "frobnicate"},
      {{"rotation"}, "SPEC"},
      {{"rotation", "foo:1,2,3"}, "unknown form"},
      {{"rotation", "quat"}, "FORM:NUMBERS"},
      {{"rotation", "quat:1,2,3"}, "4 numbers"},
      {{"rotation", "quat:0,0,0,0"}, "zero"},
      {{"rotation", "quat:nan,0,0,1"}, "not finite"},
      {{"rotation", "quat:1,inf,0,0"}, "not finite"},
      {{"rotation", "quat:,1,0,0"}, "missing"},
      {{"rotation", "quat:1,0,0,0x1"}, "not a number"},
      {{"rotation", "matrix:1,0,0,0,1,0,0,0,-1"}, "reflection"},
      {{"rotation", "matrix:1,0,0,0,1,0,0,0,0"}, "degenerate"},
      {{"rotation", "matrix:2,0,0,0,2,0,0,0,2"}, "orthonormal"},
      {{"rotation", "matrix:1,0.2,0,0,1,0,0,0,1"}, "orthonormal"},
      {{"rotation", "matrix:1,0,0,0,1,0,0,0"}, "9 numbers"},
      {{"rotation", "axis-angle:0,0,0,45"}, "axis is zero"},
      {{"rotation", "axis-angle:0,0,1"}, "4 numbers"},
      {{"rotation", "rotvec:1,abc,0"}, "not a number"},
      {{"rotation", "rotvec:1e999,0,0"}, "out of range"},
      {{"rotation", "euler:xxy:1,2,3"}, "Euler sequence"},
      {{"rotation", "euler:xyz:1,2"}, "3 numbers"},
      {{"rotation", "euler:xyz"}, "euler:SEQ:A,B,C"},
      {{"rotation", "euler:XYZ:1,2,-inf"}, "not finite"},
      {{"rotation", "quat:1,0,0,0", "--to", "euler:abc"}, "Euler sequence"},
      {{"rotation", "quat:1,0,0,0", "--to", "matrix"}, "euler:SEQ"},
      {{"rotation", "quat:1,0,0,0", "--bogus"}, "bogus"},
      {{"rotation", "quat:1,0\n,0,0"}, "not a number"},  // a newline in input must not split the line
      {{"slerp", "quat:1,0,0,0", "--t", "0.5"}, "SPEC"},
      {{"slerp", "quat:1,0,0,0", "quat:0,1,0,0"}, "--t"},
      {{"slerp", "quat:1,0,0,0", "quat:0,1,0,0", "--t", "nan"}, "not finite"},
      {{"slerp", "quat:1,0,0,0", "quat:0,1,0,0", "--t", "half"}, "not a number"},
      {{"slerp", "quat:1,0,0,0", "quat:0,0,0,0", "--t", "0.5"}, "zero"},
  };
  ASSERT_GE(cases.size(), 15u);
  for (const BadInput& c : cases) {
    std::string shown;
    for (const std::string& a : c.args) shown += " " + a;
    const ProcessResult r = orbit(c.args);
    EXPECT_EQ(r.exitStatus, 2) << shown << "\n" << r.err;
    EXPECT_EQ(r.out, "") << shown;
    ASSERT_FALSE(r.err.empty()) << shown;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << shown << ": not exactly one line:\n" << r.err;
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << shown << ": " << r.err;
  }
}

TEST(CliErrors, AFailedWriteIsARuntimeFailure) {
  const ProcessResult r = runProcess({ORBIT_EXECUTABLE, "rotation", "quat:1,0,0,0"}, "/dev/full");
  EXPECT_EQ(r.exitStatus, 1);
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("standard output"), std::string::npos) << r.err;
}

}  // namespace cli_test
