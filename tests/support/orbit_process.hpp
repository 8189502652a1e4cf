#pragma once
// The `orbit` executable as the CLI tests run it: validation layer on, stdout and stderr
// captured, and file helpers for what it writes.
//
// Leak checking stays on in the spawned process (and its findings end it with an error):
// CTest passes tests/lsan.supp in LSAN_OPTIONS (cmake/sanitizers.cmake), which the child
// inherits.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "subprocess.hpp"

namespace orbit::testing {

inline const std::vector<std::string> kOrbitEnvironment = {"ORBIT_VALIDATION=1",
                                                           "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1"};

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
