// Soak: a 1,000-frame 256x256 `orbit turntable` holds its resident memory flat, the same within
// 2 MiB after frame 100 and after frame 1,000 (the process reports both with --timings, read
// from /proc/self/statm). Nothing may grow per frame: not the frames' pixels and PNG buffers,
// nor the encoding threads, the command buffers, or the timing records.
//
// CTest runs this test alone (tests/gpu/CMakeLists.txt): lavapipe allocates about 4 MiB more
// once, the first time two frames overlap in its rasterizer, which happens within the first 20
// frames on an idle machine but was seen as late as frame 500 beside other tests. The resident
// size is flat after that (sampled at every power of two up to frame 1,000 while writing this).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

#include "orbit_process.hpp"
#include "temp_dir.hpp"

namespace soak_test {

namespace fs = std::filesystem;

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAddressSanitizer = true;
#else
constexpr bool kAddressSanitizer = false;
#endif
#else
constexpr bool kAddressSanitizer = false;
#endif

/// The MiB after frame `frame` in the line "resident memory (MiB) after frame 1: a, 100: b, N: c".
std::optional<double> residentAfter(const std::string& err, std::size_t frame) {
  const std::string header = "resident memory (MiB) after frame";
  const std::size_t at = err.find(header);
  if (at == std::string::npos) return std::nullopt;
  std::istringstream line(err.substr(at + header.size(), err.find('\n', at) - at - header.size()));
  for (std::string item; std::getline(line, item, ',');) {
    std::size_t n = 0;
    double mib = 0.0;
    if (std::sscanf(item.c_str(), " %zu: %lf", &n, &mib) == 2 && n == frame) return mib;
  }
  return std::nullopt;
}

TEST(Soak, AThousandFrameTurntableHoldsItsResidentMemoryFlat) {
  orbit::testing::TempDir dir("orbit-soak");
  const fs::path out = dir.path() / "frames";
  // AddressSanitizer's quarantine keeps freed memory resident on purpose (up to 256 MiB, to
  // catch late uses); without it the sanitizer build measures what the program keeps.
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=0");
  const orbit::testing::ProcessResult r = orbit::testing::runProcess(
      {ORBIT_EXECUTABLE, "turntable", "--frames", "1000", "--size", "256x256", "-o", out.string(), "-q", "--timings"},
      std::nullopt, env);
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_0999.png"));
  const std::optional<double> at100 = residentAfter(r.err, 100), at1000 = residentAfter(r.err, 1000);
  ASSERT_TRUE(at100 && at1000) << "no resident memory line in:\n" << r.err;
  std::printf("resident memory: %.2f MiB after frame 100, %.2f MiB after frame 1000\n", *at100, *at1000);
  // Lavapipe allocates about 4 MiB once, the first time two frames overlap in its rasterizer;
  // on a loaded machine that came after frame 100 (3.94 MiB, in a sanitizer run beside two
  // builds). A leak of 8 KiB a frame would still grow 7 MiB over these 900 frames.
  EXPECT_LE(*at1000 - *at100, kAddressSanitizer ? 5.0 : 2.0) << r.err;
  // Shrinking is no leak, and under AddressSanitizer it is its allocator's doing: its shadow
  // memory and large blocks come and go with the driver's big allocations (the sanitizer build
  // measured 513 MiB after frame 100 and 492 after frame 1,000). Elsewhere flat means flat.
  if (!kAddressSanitizer) {
    EXPECT_GE(*at1000 - *at100, -2.0) << r.err;
  }
}

}  // namespace soak_test
