// Soak: a 1,000-frame 256x256 `orbit turntable` keeps nothing per frame: not the frames' pixels
// and PNG buffers, nor the encoding threads, the command buffers, or the timing records.
//
// What a sequence keeps per frame is measured from the process's resident memory
// (/proc/<pid>/statm), sampled while it runs against the frames it has written: the growth per
// frame in each of five equal windows from frame 100 to frame 1,000, and the second largest of
// the five (the median under AddressSanitizer, whose allocator moves memory between windows). A leak grows every window from where it starts, so it shows in two windows or more;
// a one-time allocation (lavapipe takes a few MiB once, the first time two frames overlap in its
// rasterizer, which can come late on a loaded machine) or release falls in one window and is
// passed over. The same measurement of this test's own loop proves it: a few KiB kept a frame are
// reported, also when they start late in the run, and a one-time 6 MiB is not.
//
// CTest runs this test alone (tests/gpu/CMakeLists.txt).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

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

constexpr std::size_t kFrames = 1000;
constexpr std::size_t kFrom = 100;  ///< the first frames pay for caches and pools
/// The most a sequence may keep per frame: the rule, and what the own-loop cases prove the
/// measurement tells apart.
constexpr double kKeptLimitKiB = 1.0;
/// What the real run is held to. Under AddressSanitizer its allocator's own blocks and shadow
/// memory come and go with the driver's big allocations: the median window has read 2.1 KiB a
/// frame over a run whose memory fell overall, so there the bound is loose (a leak of 8 KiB a
/// frame or more), and the normal build carries the precise one.
constexpr double kRunLimitKiB = kAddressSanitizer ? 8.0 : kKeptLimitKiB;

/// Resident memory after some frames of a sequence.
struct Sample {
  std::size_t frames = 0;
  double residentKiB = 0.0;
};

/// The resident size of process `pid` in KiB, or nothing once it has ended (a process that has
/// exited and not yet been waited for reads 0). It allocates nothing, so that sampling this
/// process does not grow it (under AddressSanitizer freed blocks stay resident a while).
std::optional<double> residentKiB(pid_t pid) {
  char path[64], text[128] = {};
  std::snprintf(path, sizeof path, "/proc/%d/statm", static_cast<int>(pid));
  const int fd = open(path, O_RDONLY);
  if (fd < 0) return std::nullopt;
  const ssize_t n = read(fd, text, sizeof text - 1);
  close(fd);
  unsigned long totalPages = 0, residentPages = 0;
  if (n <= 0 || std::sscanf(text, "%lu %lu", &totalPages, &residentPages) != 2 || residentPages == 0) {
    return std::nullopt;
  }
  return static_cast<double>(residentPages) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1024.0;
}

/// Which of the five windows' growths a measurement reports.
enum class Rank {
  /// Passes over one window (a one-time allocation) and catches a leak from any frame before the
  /// last fifth, less the few frames its size needs (see below).
  SecondLargest,
  /// Passes over two windows: also over a release and a regrowth in two others, which
  /// AddressSanitizer's allocator makes of the driver's big blocks (up to 0.7 MiB a window when
  /// measured); a leak must then span three windows. The sanitizer build's LeakSanitizer catches
  /// lost memory there besides (kRunLimitKiB).
  Median,
};
/// The rank the real run is held to, by build.
constexpr Rank kRunRank = kAddressSanitizer ? Rank::Median : Rank::SecondLargest;

/// What a sequence keeps per frame, in KiB: of five equal, half-open windows from frame `from` to
/// frame `to`, each with the resident growth per frame between its first and last samples
/// (`samples` in the order taken), the one of `rank`. A one-time allocation falls in one window.
/// A leak of L KiB a frame from frame s reads L in every window after s and
/// L·(end of its window - s) / (a window's length) in the window of s. Nothing when a window's
/// samples span less than half of it.
std::optional<double> keptPerFrameKiB(const std::vector<Sample>& samples, std::size_t from, std::size_t to,
                                      Rank rank) {
  constexpr std::size_t kWindows = 5;
  std::vector<double> perFrame;
  for (std::size_t w = 0; w < kWindows; ++w) {
    const std::size_t begin = from + (to - from) * w / kWindows, end = from + (to - from) * (w + 1) / kWindows;
    const Sample *first = nullptr, *last = nullptr;
    for (const Sample& s : samples) {
      if (s.frames < begin || s.frames >= end) continue;  // half-open: no sample counts in two windows
      if (first == nullptr) first = &s;
      last = &s;
    }
    if (first == nullptr || 2 * (last->frames - first->frames) < end - begin) return std::nullopt;
    perFrame.push_back((last->residentKiB - first->residentKiB) / static_cast<double>(last->frames - first->frames));
  }
  std::sort(perFrame.begin(), perFrame.end());
  return perFrame[rank == Rank::SecondLargest ? kWindows - 2 : kWindows / 2];
}

/// How many frames of a sequence are in `folder` (frame_0000.png on; the output writer's
/// temporary files start with a dot).
std::size_t framesWritten(const fs::path& folder) {
  std::size_t n = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    n += name.starts_with("frame_") && name.ends_with(".png") ? 1 : 0;
  }
  return n;
}

struct Sampled {
  int exitStatus = -1;
  std::string err;
  std::vector<Sample> samples;
};

/// Runs `argv` and samples its resident memory against the frames in `folder` until it ends.
Sampled runSampled(const std::vector<std::string>& argv, const std::vector<std::string>& env, const fs::path& folder,
                   const fs::path& errPath) {
  const pid_t pid = orbit::testing::spawnInBackground(argv, env, errPath.string());
  Sampled run;
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    const std::size_t frames = framesWritten(folder);
    if (const std::optional<double> kib = residentKiB(pid)) run.samples.push_back({frames, *kib});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  run.exitStatus = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.err = orbit::testing::readFile(errPath);
  return run;
}

TEST(Soak, AThousandFrameTurntableKeepsNothingPerFrame) {
  orbit::testing::TempDir dir("orbit-soak");
  const fs::path out = dir.path() / "frames";
  // AddressSanitizer's quarantine keeps freed memory resident on purpose (up to 256 MiB, to
  // catch late uses); without it the sanitizer build measures what the program keeps.
  std::vector<std::string> env = orbit::testing::kOrbitEnvironment;
  env.push_back("ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:quarantine_size_mb=0");
  const Sampled r = runSampled({ORBIT_EXECUTABLE, "turntable", "--frames", std::to_string(kFrames), "--size", "256x256",
                                "-o", out.string(), "-q", "--timings"},
                               env, out, dir.path() / "stderr.txt");
  ASSERT_EQ(r.exitStatus, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "frame_0999.png"));
  EXPECT_NE(r.err.find("resident memory (MiB) after frame"), std::string::npos) << r.err;
  const std::optional<double> kept = keptPerFrameKiB(r.samples, kFrom, kFrames, kRunRank);
  ASSERT_TRUE(kept) << r.samples.size() << " samples do not cover frames " << kFrom << " to " << kFrames;
  std::printf("kept per frame: %.3f KiB (the %s of five windows, %zu samples)\n", *kept,
              kRunRank == Rank::Median ? "median" : "second largest", r.samples.size());
  EXPECT_LE(*kept, kRunLimitKiB) << r.err;
  // Shrinking is no leak, and under AddressSanitizer it is its allocator's doing (see
  // kRunLimitKiB). Elsewhere flat means flat.
  if (!kAddressSanitizer) {
    EXPECT_GE(*kept, -kKeptLimitKiB) << r.err;
  }
}

/// The measurement (of `rank`) of this process's own loop of `kFrames` frames, each from `leakFrom`
/// on keeping `leakKiB` (written, so resident) in `kept`, and at frame 500 once `onceKiB`.
std::optional<double> keptByOwnLoop(std::size_t leakKiB, std::size_t onceKiB,
                                    std::vector<std::unique_ptr<char[]>>& kept, std::size_t leakFrom = 1,
                                    Rank rank = Rank::SecondLargest) {
  const auto keep = [&kept](std::size_t kib) {
    kept.push_back(std::make_unique_for_overwrite<char[]>(kib * 1024));
    std::memset(kept.back().get(), 0x5a, kib * 1024);
  };
  std::vector<Sample> samples;
  samples.reserve(kFrames);
  for (std::size_t frame = 1; frame <= kFrames; ++frame) {
    if (leakKiB > 0 && frame >= leakFrom) keep(leakKiB);
    if (frame == 500 && onceKiB > 0) keep(onceKiB);
    if (const std::optional<double> kib = residentKiB(getpid())) samples.push_back({frame, *kib});
  }
  return keptPerFrameKiB(samples, kFrom, kFrames, rank);
}

TEST(Soak, TheMeasurementReportsAFewKiBKeptPerFrame) {
  for (const Rank rank : {Rank::SecondLargest, Rank::Median}) {
    std::vector<std::unique_ptr<char[]>> kept;  // freed at the end: kept, not lost
    const std::optional<double> perFrame = keptByOwnLoop(4, 0, kept, 1, rank);
    ASSERT_TRUE(perFrame);
    EXPECT_GT(*perFrame, kKeptLimitKiB);
    EXPECT_GE(*perFrame, 3.0);  // most of the 4 KiB
  }
}

TEST(Soak, TheMeasurementReportsALeakThatStartsLate) {
  // From frame 640, where the fourth window starts: the last two windows grow by 8 KiB a frame.
  std::vector<std::unique_ptr<char[]>> kept;
  const std::optional<double> fromAWindow = keptByOwnLoop(8, 0, kept, 640);
  ASSERT_TRUE(fromAWindow);
  EXPECT_GE(*fromAWindow, 6.0);  // most of the 8 KiB
  // From frame 760, inside the fourth window (640 to 820): a third of it leaks, 8·60/180.
  std::vector<std::unique_ptr<char[]>> keptLater;
  const std::optional<double> midWindow = keptByOwnLoop(8, 0, keptLater, 760);
  ASSERT_TRUE(midWindow);
  EXPECT_GT(*midWindow, kKeptLimitKiB);
  EXPECT_GE(*midWindow, 2.0);
}

TEST(Soak, TheMeasurementIgnoresAOneTimeAllocation) {
  for (const Rank rank : {Rank::SecondLargest, Rank::Median}) {
    std::vector<std::unique_ptr<char[]>> kept;
    const std::optional<double> perFrame = keptByOwnLoop(0, 6 * 1024, kept, 1, rank);
    ASSERT_TRUE(perFrame);
    EXPECT_LE(*perFrame, kKeptLimitKiB);
    EXPECT_GE(*perFrame, -kKeptLimitKiB);
  }
}

}  // namespace soak_test
