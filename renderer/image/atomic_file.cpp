#include "image/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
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

/// Removes the temporary file unless released: whatever path leads out of the write.
struct TempFile {
  std::string path;
  int fd = -1;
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
