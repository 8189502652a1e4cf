// Atomic file writes (atomic_file.hpp): the target changes only when the whole write
// succeeded, no temporary file is left behind, "-" is standard output. Every test works in a
// temporary directory of its own.

#include "image_testing.hpp"

using namespace orbit::testing::images;

// ---- base::writeOutput -----------------------------------------------------------------------

TEST(AtomicFile, CreatesTheFile) {
  TempDir dir;
  const Bytes bytes = {0, 1, 2, 255, 13, 10, 26};
  base::writeOutput(dir.file("new.bin"), bytes);
  EXPECT_EQ(readBytes(dir.file("new.bin")), bytes);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"new.bin"});
}

TEST(AtomicFile, WritesAnEmptyFile) {
  TempDir dir;
  base::writeOutput(dir.file("empty"), {});
  EXPECT_TRUE(fs::exists(dir.file("empty")));
  EXPECT_EQ(fs::file_size(dir.file("empty")), 0u);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  TempDir dir;
  writeBytes(dir.file("out.png"), bytesOf("the old contents, longer than the new"));
  base::writeOutput(dir.file("out.png"), bytesOf("new"));
  EXPECT_EQ(readBytes(dir.file("out.png")), bytesOf("new"));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"out.png"});
}

TEST(AtomicFile, RelativePathInTheCurrentDirectory) {
  TempDir dir;
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  EXPECT_NO_THROW(base::writeOutput("here.bin", bytesOf("x")));
  fs::current_path(before);
  EXPECT_EQ(readBytes(dir.file("here.bin")), bytesOf("x"));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"here.bin"});
}

TEST(AtomicFile, MissingDirectoryFails) {
  TempDir dir;
  const std::string path = (dir.path() / "no-such-dir" / "x.png").string();
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::writeOutput(path, bytesOf("data")); }),
            "cannot write " + path + ": " + std::strerror(ENOENT));
  EXPECT_TRUE(listDir(dir.path()).empty());
}

TEST(AtomicFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
  // Make the write itself fail, as a full disk would: a file size limit of 1000 bytes (which
  // binds root too) turns writing 5000 bytes into EFBIG.
  TempDir dir;
  const std::string path = dir.file("keep.png");
  writeBytes(path, bytesOf("old file"));
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  void (*savedHandler)(int) = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 1000;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = messageOf<std::runtime_error>([&] { base::writeOutput(path, Bytes(5000, 7)); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, savedHandler);
  EXPECT_EQ(message, "cannot write " + path + ": " + std::strerror(EFBIG));
  EXPECT_EQ(readBytes(path), bytesOf("old file"));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"keep.png"});
}

TEST(AtomicFile, DirectoryAsTargetFails) {
  TempDir dir;
  fs::create_directory(dir.path() / "sub");
  writeBytes((dir.path() / "sub" / "inside").string(), bytesOf("untouched"));
  const std::string path = (dir.path() / "sub").string();
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::writeOutput(path, bytesOf("data")); }),
            "cannot write " + path + ": " + std::strerror(EISDIR));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"sub"});
  EXPECT_EQ(listDir(dir.path() / "sub"), std::vector<std::string>{"inside"});
  EXPECT_EQ(readBytes((dir.path() / "sub" / "inside").string()), bytesOf("untouched"));
  // A name ending in a slash names a directory too, even one that does not exist.
  const std::string slash = dir.file("notyet") + "/";
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::writeOutput(slash, bytesOf("data")); }),
            "cannot write " + slash + ": " + std::strerror(EISDIR));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"sub"});
}

TEST(AtomicFile, ConcurrentWritersNeverMixTheirBytes) {
  // Eight threads replace one file 25 times each with 64 KiB of their own byte. Every version
  // seen afterwards is one writer's complete file, and no temporary is left behind.
  TempDir dir;
  const std::string path = dir.file("shared.bin");
  std::vector<std::thread> writers;
  std::atomic<int> failures{0};
  for (int t = 0; t < 8; ++t)
    writers.emplace_back([&, t] {
      const Bytes mine(65536, static_cast<std::uint8_t>(t + 1));
      for (int i = 0; i < 25; ++i) {
        try {
          base::writeOutput(path, mine);
        } catch (const std::exception&) {
          ++failures;
        }
      }
    });
  for (std::thread& w : writers) w.join();
  EXPECT_EQ(failures.load(), 0);
  const Bytes last = readBytes(path);
  ASSERT_EQ(last.size(), 65536u);
  EXPECT_TRUE(std::all_of(last.begin(), last.end(), [&](std::uint8_t b) { return b == last[0]; }));
  EXPECT_GE(last[0], 1);
  EXPECT_LE(last[0], 8);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"shared.bin"});
}

namespace output_file_test {

/// Runs `f` with file descriptor 1 sent to `target`, then puts stdout back.
template <typename F>
void withStdoutTo(const std::string& target, int flags, F&& f) {
  std::fflush(stdout);
  const int saved = ::dup(1);
  ASSERT_GE(saved, 0);
  const int fd = ::open(target.c_str(), flags, 0644);
  ASSERT_GE(fd, 0) << target;
  ::dup2(fd, 1);
  ::close(fd);
  f();
  std::fflush(stdout);
  std::clearerr(stdout);
  ::dup2(saved, 1);
  ::close(saved);
}


TEST(AtomicFile, DashWritesToStandardOutput) {
  TempDir dir;
  const std::string captured = dir.file("stdout.bin");
  const Bytes bytes = {0x89, 'P', 'N', 'G', 0, 1, 2, 3, '\n', '\r'};
  withStdoutTo(captured, O_WRONLY | O_CREAT | O_TRUNC, [&] { base::writeOutput("-", bytes); });
  EXPECT_EQ(readBytes(captured), bytes);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"stdout.bin"}) << "no file named '-'";
}

TEST(AtomicFile, DashReportsAFailingStandardOutput) {
  std::string message;
  withStdoutTo("/dev/full", O_WRONLY, [&] {
    message = messageOf<std::runtime_error>([] { base::writeOutput("-", Bytes(10, 'x')); });
  });
  EXPECT_EQ(message, std::string("cannot write to standard output: ") + std::strerror(ENOSPC));
}

}  // namespace output_file_test
