#pragma once
// The `orbit` executable as the CLI tests run it: validation layer on, stdout and stderr
// captured, and file helpers for what it writes.
//
// Under the sanitizer build, LeakSanitizer would report two 56-byte blocks of lavapipe's global
// graphics state that become unreachable when the Vulkan loader unloads the driver at
// vkDestroyInstance (with dlclose disabled they are reachable and nothing is reported), so leak
// checking is off in the spawned process. The in-process render tests (orbit_gpu_tests) keep it
// on for the same code paths.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "subprocess.hpp"

namespace orbit::testing {

inline const std::vector<std::string> kOrbitEnvironment = {"ORBIT_VALIDATION=1",
                                                           "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1"};

/// Runs ORBIT_EXECUTABLE with `args` (the subcommand first).
inline ProcessResult runOrbit(std::vector<std::string> args) {
  args.insert(args.begin(), ORBIT_EXECUTABLE);
  return runProcess(args, std::nullopt, kOrbitEnvironment);
}

inline std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace orbit::testing
