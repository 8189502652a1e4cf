#include "image/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iterator>
#include <memory>
#include <mutex>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace orbit::image {
namespace {

std::atomic<unsigned long> tempCounter{0};

[[noreturn]] void fail(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

void writeToStdout(std::span<const std::uint8_t> bytes) {
  errno = 0;
  bool ok = bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), stdout) == bytes.size();
  ok = std::fflush(stdout) == 0 && ok;
  if (!ok || std::ferror(stdout) != 0) {
    const int error = errno != 0 ? errno : EIO;
    std::clearerr(stdout);
    throw std::runtime_error(std::string("cannot write to standard output: ") + std::strerror(error));
  }
}

/// Writes all of `bytes` to `fd`, retrying after signals and short writes. Returns 0 or errno.
int writeAll(int fd, std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (n == 0) return EIO;
    done += static_cast<std::size_t>(n);
  }
  return 0;
}

// Temporary files being written, for the signal handler: an interrupted render (Ctrl-C, kill)
// must not leave one behind. Fixed slots, so that the handler only reads plain memory and calls
// unlink(), which is async-signal-safe.
constexpr int kSlots = 32;
constexpr std::size_t kSlotPath = 4096;
char slotPath[kSlots][kSlotPath];
std::atomic<bool> slotUsed[kSlots];
constexpr int kInterrupts[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction previous[std::size(kInterrupts)];
std::atomic<int> writers{0};
std::mutex handlerMutex;

extern "C" void removeTempFilesAndReraise(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (slotUsed[i].load()) ::unlink(slotPath[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

/// Registers a temporary file with the handler for as long as it exists (no slot when all are
/// taken: the file is then only removed on the normal paths).
class InterruptGuard {
 public:
  explicit InterruptGuard(const std::string& path) {
    {
      const std::lock_guard lock(handlerMutex);
      if (writers++ == 0) {
        struct sigaction action {};
        action.sa_handler = removeTempFilesAndReraise;
        sigemptyset(&action.sa_mask);
        for (std::size_t i = 0; i < std::size(kInterrupts); ++i) ::sigaction(kInterrupts[i], &action, &previous[i]);
      }
    }
    if (path.size() >= kSlotPath) return;
    // Claim a slot first, then fill it: a stale name the handler might catch in between
    // belongs to a temporary file that is already gone (names are never reused).
    for (int i = 0; i < kSlots && slot_ < 0; ++i) {
      bool expected = false;
      if (!slotUsed[i].compare_exchange_strong(expected, true)) continue;
      std::memcpy(slotPath[i], path.c_str(), path.size() + 1);
      slot_ = i;
    }
  }
  ~InterruptGuard() {
    if (slot_ >= 0) slotUsed[slot_].store(false);
    const std::lock_guard lock(handlerMutex);
    if (--writers == 0)
      for (std::size_t i = 0; i < std::size(kInterrupts); ++i) ::sigaction(kInterrupts[i], &previous[i], nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  int slot_ = -1;
};

/// Removes the temporary file unless released: whatever path leads out of the write.
struct TempFile {
  std::string path;
  int fd = -1;
  std::unique_ptr<InterruptGuard> guard;  // released after the file is gone
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!path.empty()) ::unlink(path.c_str());
  }
};

}  // namespace

void writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  if (path == "-") {
    writeToStdout(bytes);
    return;
  }
  namespace fs = std::filesystem;
  if (path.empty()) throw std::runtime_error("cannot write a file with an empty name");

  struct stat target {};
  if (::stat(path.c_str(), &target) == 0 && S_ISDIR(target.st_mode)) fail(path, EISDIR);
  const fs::path p(path);
  if (!p.has_filename()) fail(path, EISDIR);  // "out/" names a directory, existing or not
  const fs::path dir = p.parent_path();
  const std::string stem = "." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-";

  TempFile temp;
  for (int attempt = 0; temp.fd < 0; ++attempt) {
    const std::string name = stem + std::to_string(tempCounter.fetch_add(1));
    const std::string candidate = dir.empty() ? name : (dir / name).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temp.guard = std::make_unique<InterruptGuard>(candidate);
      temp.path = candidate;
      temp.fd = fd;
    } else if (errno != EEXIST || attempt >= 100) {
      fail(path, errno);
    }
  }

  if (const int error = writeAll(temp.fd, bytes); error != 0) fail(path, error);
  const int fd = temp.fd;
  temp.fd = -1;
  if (::close(fd) != 0) fail(path, errno);
  if (::rename(temp.path.c_str(), path.c_str()) != 0) fail(path, errno);
  temp.path.clear();  // renamed: nothing left to remove
}

}  // namespace orbit::image
