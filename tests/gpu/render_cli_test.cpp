// `orbit render` as a process: it writes a PNG (or PNG bytes on stdout), twice the same bytes,
// and every bad input gets one line on stderr, the documented exit status and no output file;
// an existing output survives a failed render. The validation layer is on and must stay silent.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using orbit::testing::ProcessResult;
using orbit::testing::runProcess;

const std::vector<std::string> kValidation = {"ORBIT_VALIDATION=1"};

ProcessResult orbit(std::vector<std::string> args) {
  args.insert(args.begin(), ORBIT_EXECUTABLE);
  return runProcess(args, std::nullopt, kValidation);
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("orbit-render-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The directory holds exactly the given names (no output, no temporary file left behind).
  void expectOnly(std::vector<std::string> names) const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) found.push_back(e.path().filename().string());
    std::sort(found.begin(), found.end());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(found, names);
  }

  fs::path dir_;
};

bool isPng(const std::string& bytes) { return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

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
  for (const char* stage : {"instance and device", "mesh loading", "shader compile", "posing", "draw", "readback",
                            "PNG encoding", "total"})
    EXPECT_NE(r.err.find(stage), std::string::npos) << stage << " missing from:\n" << r.err;
}

TEST_F(RenderCli, TransparentBackgroundWritesRgba) {
  const ProcessResult r = orbit({"render", "--size", "32x32", "--background", "transparent", "-o", "-"});
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  ASSERT_TRUE(isPng(r.out));
  // IHDR's colour type byte (offset 25): 6 = RGBA.
  EXPECT_EQ(static_cast<unsigned char>(r.out[25]), 6);
  const ProcessResult rgb = orbit({"render", "--size", "32x32", "--background", "#336699", "-o", "-"});
  ASSERT_EQ(rgb.exitStatus, 0) << rgb.err;
  EXPECT_EQ(static_cast<unsigned char>(rgb.out[25]), 2);
}

struct BadCase {
  std::string name;
  std::vector<std::string> args;  // {OUT} is replaced by the output path, {DIR} by the folder
  int status;
  std::string mentions;
};

TEST_F(RenderCli, BadInputGetsOneLineAndNoOutput) {
  writeFile(dir_ / "empty.obj", "");
  writeFile(dir_ / "notobj.obj", "this is not a mesh\n\x01\x02\x03 binary junk\n");
  writeFile(dir_ / "unknown-key.json", R"({"meshes": [{"mesh": "builtin:cube"}], "colour": [1, 0, 0]})");
  writeFile(dir_ / "wrong-type.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": "big"}]})");
  writeFile(dir_ / "nan.json", R"({"meshes": [{"mesh": "builtin:cube", "position": [0, 1e999, 0]}]})");
  writeFile(dir_ / "nan-literal.json", R"({"meshes": [{"mesh": "builtin:cube", "scale": NaN}]})");
  writeFile(dir_ / "zero-axis.json",
            R"({"meshes": [{"mesh": "builtin:cube", "orientation": {"axis_angle": {"axis": [0, 0, 0], "angle_deg": 30}}}]})");
  writeFile(dir_ / "bad.json", "{\"meshes\": [");
  fs::create_directory(dir_ / "folder.obj");
  const std::vector<std::string> inputs = {"empty.obj", "notobj.obj", "unknown-key.json", "wrong-type.json",
                                           "nan.json",  "nan-literal.json", "zero-axis.json", "bad.json", "folder.obj"};
  const std::vector<BadCase> cases = {
      {"missing file", {"render", "{DIR}/missing.obj", "-o", "{OUT}"}, 2, "missing.obj"},
      {"missing scene", {"render", "{DIR}/missing.json", "-o", "{OUT}"}, 2, "missing.json"},
      {"empty file", {"render", "{DIR}/empty.obj", "-o", "{OUT}"}, 2, "empty.obj"},
      {"not OBJ", {"render", "{DIR}/notobj.obj", "-o", "{OUT}"}, 2, "notobj.obj"},
      {"directory", {"render", "{DIR}/folder.obj", "-o", "{OUT}"}, 2, "folder.obj"},
      {"unknown key", {"render", "{DIR}/unknown-key.json", "-o", "{OUT}"}, 2, "colour"},
      {"wrong type", {"render", "{DIR}/wrong-type.json", "-o", "{OUT}"}, 2, "meshes[0].scale"},
      // JSON has no NaN; 1e999 is what overflows to infinity, refused with its place in the file.
      {"NaN", {"render", "{DIR}/nan.json", "-o", "{OUT}"}, 2, "line 1, column 58"},
      {"NaN literal", {"render", "{DIR}/nan-literal.json", "-o", "{OUT}"}, 2, "nan-literal.json"},
      {"zero-length axis", {"render", "{DIR}/zero-axis.json", "-o", "{OUT}"}, 2, "meshes[0].orientation"},
      {"invalid JSON", {"render", "{DIR}/bad.json", "-o", "{OUT}"}, 2, "bad.json"},
      {"size 0x0", {"render", "--size", "0x0", "-o", "{OUT}"}, 2, "0x0"},
      {"size too large", {"render", "--size", "100000x64", "-o", "{OUT}"}, 2, "100000x64"},
      {"size garbage", {"render", "--size", "12by12", "-o", "{OUT}"}, 2, "--size"},
      {"samples 3", {"render", "--samples", "3", "-o", "{OUT}"}, 2, "--samples"},
      {"background", {"render", "--background", "#12345g", "-o", "{OUT}"}, 2, "--background"},
      {"elevation", {"render", "--elevation", "91", "-o", "{OUT}"}, 2, "--elevation"},
      {"NaN azimuth", {"render", "--azimuth", "nan", "-o", "{OUT}"}, 2, "--azimuth"},
      {"zero orientation", {"render", "--orientation", "0,0,0,0", "-o", "{OUT}"}, 2, "--orientation"},
      {"orientation count", {"render", "--orientation", "1,0,0", "-o", "{OUT}"}, 2, "--orientation"},
      {"negative distance", {"render", "--distance", "-2", "-o", "{OUT}"}, 2, "--distance"},
      {"unwritable output", {"render", "--size", "16x16", "-o", "{DIR}/no/such/dir/out.png"}, 1, "no/such/dir"},
      {"output is a directory", {"render", "--size", "16x16", "-o", "{DIR}/folder.obj"}, 1, "folder.obj"},
  };
  for (const BadCase& c : cases) {
    std::vector<std::string> args;
    for (std::string a : c.args) {
      if (a == "{OUT}") a = (dir_ / "out.png").string();
      if (a.rfind("{DIR}", 0) == 0) a = dir_.string() + a.substr(5);
      args.push_back(a);
    }
    const ProcessResult r = orbit(args);
    EXPECT_EQ(r.exitStatus, c.status) << c.name << ": " << r.err;
    EXPECT_EQ(r.out, "") << c.name;
    ASSERT_FALSE(r.err.empty()) << c.name;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << c.name << ": not one line: " << r.err;
    EXPECT_NE(r.err.find(c.mentions), std::string::npos) << c.name << ": " << r.err;
    EXPECT_EQ(r.err.find("Validation"), std::string::npos) << c.name << ": " << r.err;
    std::vector<std::string> expected = inputs;
    expectOnly(expected);
  }
}

TEST_F(RenderCli, AFailedRenderLeavesAnExistingOutputAlone) {
  const fs::path out = dir_ / "keep.png";
  writeFile(out, "previous contents");
  const ProcessResult r = orbit({"render", "--size", "0x0", "-o", out.string()});
  EXPECT_EQ(r.exitStatus, 2);
  EXPECT_EQ(readFile(out), "previous contents");
  const ProcessResult ok = orbit({"render", "--size", "16x16", "-o", out.string()});
  EXPECT_EQ(ok.exitStatus, 0) << ok.err;
  EXPECT_TRUE(isPng(readFile(out)));
  expectOnly({"keep.png"});
}

}  // namespace
