// The GPU commands as processes: `orbit devices` and `orbit bench rotate`, with the validation
// layer on (and silent), with a device chosen by index or name, and with no driver at all.
#include <gtest/gtest.h>

#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "subprocess.hpp"

namespace gpu_cli_test {

using orbit::testing::ProcessResult;
using orbit::testing::runProcess;

const std::vector<std::string> kValidation = {"ORBIT_VALIDATION=1"};
// The loader finds no ICD at all: what a machine without a Vulkan driver looks like.
const std::vector<std::string> kNoDriver = {"VK_DRIVER_FILES=/nonexistent/icd.json",
                                            "VK_ICD_FILENAMES=/nonexistent/icd.json"};

ProcessResult orbit(std::vector<std::string> args, const std::vector<std::string>& env) {
  args.insert(args.begin(), ORBIT_EXECUTABLE);
  return runProcess(args, std::nullopt, env);
}

void expectOneLineError(const ProcessResult& r, int status, const std::string& mentions) {
  EXPECT_EQ(r.exitStatus, status) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find(mentions), std::string::npos) << r.err;
}

TEST(GpuCli, DevicesListsTheDefaultDeviceSilently) {
  const ProcessResult r = orbit({"devices"}, kValidation);
  EXPECT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("(default)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Vulkan"), std::string::npos) << r.out;
  // --json: the same devices, one marked default, as the table's rows say.
  const ProcessResult j = orbit({"devices", "--json"}, kValidation);
  ASSERT_EQ(j.exitStatus, 0) << j.err;
  EXPECT_EQ(j.err, "");
  const nlohmann::json devices = nlohmann::json::parse(j.out).at("devices");
  ASSERT_FALSE(devices.empty());
  int defaults = 0;
  for (const auto& d : devices) {
    const std::string row = std::to_string(d.at("index").get<int>()) + " ";
    const std::size_t at = r.out.find("\n" + row);
    ASSERT_NE(at, std::string::npos) << "no table row for device " << d.at("index");
    const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find(d.at("name").get<std::string>()), std::string::npos) << line;
    EXPECT_NE(line.find(d.at("driver").get<std::string>()), std::string::npos) << line;
    EXPECT_NE(line.find(d.at("vulkan").get<std::string>()), std::string::npos) << line;
    EXPECT_EQ(d.at("default").get<bool>(), line.find("(default)") != std::string::npos) << line;
    EXPECT_EQ(d.at("unusable").is_null(), line.find("(unusable") == std::string::npos) << line;
    defaults += d.at("default").get<bool>();
  }
  EXPECT_EQ(defaults, 1);
}

TEST(GpuCli, BenchRotateReportsEveryPathWithinTheErrorBudget) {
  const ProcessResult r = orbit({"bench", "rotate", "--vertices", "100003", "--repeat", "3", "--json"}, kValidation);
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("vertices"), 100003);
  std::vector<std::string> names;
  for (const auto& p : j.at("paths")) {
    names.push_back(p.at("name"));
    EXPECT_GT(p.at("vertices_per_s").get<double>(), 0.0);
    EXPECT_LE(p.at("max_error_ulps").get<double>(), 4.0) << p.at("name");
  }
  EXPECT_EQ(names, (std::vector<std::string>{"gpu", "gpu-baseline", "cpu-1-thread", "cpu-all-threads"}));
  EXPECT_GT(j.at("copy_gb_per_s").get<double>(), 0.0);
}

TEST(GpuCli, DeviceChosenByIndexOrNameOrRefused) {
  // Take the default device's index and the first word of its name from `orbit devices`.
  const ProcessResult list = orbit({"devices"}, {});
  ASSERT_EQ(list.exitStatus, 0) << list.err;
  const std::size_t mark = list.out.find("(default)");
  ASSERT_NE(mark, std::string::npos);
  const std::size_t lineStart = list.out.rfind('\n', mark) + 1;
  std::istringstream line(list.out.substr(lineStart, mark - lineStart));
  std::string index, word;
  line >> index >> word;
  std::string upper = word;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const std::string& pick : {index, word, upper}) {
    const ProcessResult r =
        orbit({"bench", "rotate", "--vertices", "1000", "--repeat", "1", "--device", pick}, kValidation);
    EXPECT_EQ(r.exitStatus, 0) << pick << ": " << r.err;
    EXPECT_EQ(r.err, "") << pick;
  }
  expectOneLineError(orbit({"bench", "rotate", "--vertices", "1000", "--device", "no-such-gpu"}, kValidation), 1,
                     "no Vulkan device matches 'no-such-gpu'");
  expectOneLineError(orbit({"bench", "rotate", "--vertices", "1000"}, {"ORBIT_DEVICE=99"}), 1,
                     "no Vulkan device matches '99'");
}

TEST(GpuCli, NoDriverIsARuntimeFailureWithOneLine) {
  expectOneLineError(orbit({"devices"}, kNoDriver), 1, "no Vulkan driver");
  expectOneLineError(orbit({"bench", "rotate", "--vertices", "1000"}, kNoDriver), 1, "no Vulkan driver");
  // The rotation toolkit needs no Vulkan at all.
  EXPECT_EQ(orbit({"rotation", "quat:1,0,0,0"}, kNoDriver).exitStatus, 0);
}

TEST(GpuCli, BadBenchOptionsAreBadInput) {
  expectOneLineError(orbit({"bench", "rotate", "--vertices", "0"}, {}), 2, "--vertices");
  expectOneLineError(orbit({"bench", "rotate", "--vertices", "1.5"}, {}), 2, "--vertices");
  expectOneLineError(orbit({"bench", "rotate", "--repeat", "many"}, {}), 2, "--repeat");
  expectOneLineError(orbit({"bench"}, {}), 2, "subcommand");
}

}  // namespace gpu_cli_test
