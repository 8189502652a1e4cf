// Device memory kept in a file, under a file size limit (gpu/memory_file.hpp): Mesa's lavapipe
// 24+ grows one memfd per device without checking ftruncate, so past RLIMIT_FSIZE the first
// touch of new memory is SIGBUS. Orbit refuses the allocation first, with one line.

#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <string>

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include "gpu/buffer.hpp"
#include "gpu/memory_file.hpp"
#include "gpu/vulkan_error.hpp"
#include "gpu_fixture.hpp"

namespace memory_file_test {

using orbit::gpu::GpuError;

/// A file size limit for the scope of one test; SIGXFSZ ignored meanwhile (as orbit's main does),
/// so that passing the limit is an error return, not a signal.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &saved_);
    handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    ok_ = ::setrlimit(RLIMIT_FSIZE, &limit) == 0;
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;
  bool ok() const { return ok_; }

 private:
  rlimit saved_{};
  void (*handler_)(int) = SIG_DFL;
  bool ok_ = false;
};

std::string messageOfCheck(const std::vector<int>& files, std::uint64_t bytes) {
  try {
    orbit::gpu::checkMemoryFileRoom(files, bytes, "a buffer");
  } catch (const GpuError& e) {
    return e.what();
  }
  return "";
}

TEST(MemoryFile, AFileNamedAsMesasIsFoundAndBoundsTheNextAllocation) {
  // A memfd of the driver's name stands in for lavapipe 25's, whatever driver this machine has.
  const std::vector<int> before = orbit::gpu::driverMemoryFiles();
  const int fd = ::memfd_create("allocation fd", MFD_CLOEXEC);
  ASSERT_GE(fd, 0) << std::strerror(errno);
  const long page = ::sysconf(_SC_PAGESIZE);
  ASSERT_EQ(::ftruncate(fd, 3 * page + 1), 0);
  const std::vector<int> files = orbit::gpu::newMemoryFiles(before, orbit::gpu::driverMemoryFiles());
  ASSERT_EQ(files, std::vector<int>{fd});
  // The end of a new allocation: at most the file's end rounded up to a page, plus its size.
  EXPECT_EQ(orbit::gpu::memoryFileGrowth(files, 1000), static_cast<std::uint64_t>(4 * page + 1000));
  {
    FileSizeLimit limit(4 * page + 1000);
    ASSERT_TRUE(limit.ok());
    EXPECT_EQ(messageOfCheck(files, 1000), "");
    const std::string message = messageOfCheck(files, 1001);
    EXPECT_NE(message.find("file size limit (ulimit -f) of " + std::to_string(4 * page + 1000) + " bytes"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("would grow to " + std::to_string(4 * page + 1001)), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_EQ(messageOfCheck(files, 1ull << 40), "") << "no limit: no refusal";
  EXPECT_EQ(messageOfCheck({}, 1ull << 40), "") << "no file: no refusal";
  ::close(fd);
}

class MemoryFileDevice : public orbit::testing::GpuTest {};

TEST_F(MemoryFileDevice, AnAllocationPastTheLimitIsRefusedAndTheProcessLives) {
  if (context().memoryFiles().empty())
    GTEST_SKIP() << "this device keeps no GPU memory in a file (lavapipe 22.3, GPUs): no limit applies to it";
  const std::uint64_t now = orbit::gpu::memoryFileGrowth(context().memoryFiles(), 0);
  constexpr VkDeviceSize kSmall = 64 * 1024;
  constexpr VkDeviceSize kLarge = 64 * 1024 * 1024;
  FileSizeLimit limit(now + 4 * 1024 * 1024);
  ASSERT_TRUE(limit.ok());
  std::string message;
  try {
    orbit::gpu::Buffer large(context(), kLarge, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, orbit::gpu::MemoryUse::Device);
  } catch (const GpuError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("file size limit"), std::string::npos) << "not refused: '" << message << "'";
  // Memory that fits is still given, and can be written (a SIGBUS would end the test binary).
  orbit::gpu::Buffer small(context(), kSmall, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, orbit::gpu::MemoryUse::Device);
  ASSERT_NE(small.mapped(), nullptr);
  std::memset(small.mapped(), 0x5a, kSmall);
  EXPECT_EQ(static_cast<const unsigned char*>(small.mapped())[kSmall - 1], 0x5a);
}

}  // namespace memory_file_test
