#include "base/output_file.hpp"

#include <fcntl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "base/error.hpp"
#include "base/input_files.hpp"
#include "base/interrupt.hpp"

namespace orbit::base {
namespace {

namespace fs = std::filesystem;

std::atomic<unsigned long> tempCounter{0};

[[noreturn]] void fail(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

/// "out.png" or, when links were followed, "out.png (a link to /data/out.png)".
std::string describe(const std::string& path, const std::string& resolved) {
  return resolved == path ? path : path + " (a link to " + resolved + ")";
}

/// The target of the link `current` (st: its lstat). st_size can be short of the truth (the
/// kernel's own links under /proc say 64), so the buffer grows until the target fits.
std::string readLink(const std::string& path, const std::string& current, const struct stat& st) {
  std::string target(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
  for (;;) {
    const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
    if (n < 0) fail(path, errno);
    if (static_cast<std::size_t>(n) < target.size()) return target.substr(0, static_cast<std::size_t>(n));
    target.resize(target.size() * 2);
  }
}

/// The descriptor a path names when it is one of this process's own ("-" and /dev/stdout,
/// /dev/stderr, /dev/fd/N, /proc/self/fd/N), or -1. Written as the descriptor, not as the file it leads to:
/// `orbit render -o /dev/stdout >> log` appends to the log as `-o -` would, where following
/// the link and renaming over its target would replace the log.
int ownDescriptor(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::size_t length = std::strlen(prefix);
    if (path.size() <= length || path.size() > length + 9 || path.compare(0, length, prefix) != 0) continue;
    if (path.find_first_not_of("0123456789", length) != std::string::npos) return -1;
    return std::stoi(path.substr(length));
  }
  return -1;
}

/// The end of the chain of symbolic links that starts at `path`: the first name that is no
/// link (it may not exist: a dangling link). Relative link targets are taken from the link's
/// own folder, as the kernel does.
std::string followLinks(const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat st {};
    if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
    const std::string target = readLink(path, current, st);
    const fs::path link(current);
    current = fs::path(target).is_absolute() ? target : (link.parent_path() / target).string();
  }
  fail(path, ELOOP);
}

/// The folder a file at `resolved` is created in must exist and be writable.
void checkFolder(const std::string& path, const std::string& resolved) {
  const fs::path p(resolved);
  if (!p.has_filename() || p.filename() == "." || p.filename() == "..") fail(describe(path, resolved), EISDIR);
  const std::string folder = p.parent_path().empty() ? "." : p.parent_path().string();
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0) fail(describe(path, resolved), errno);
  if (!S_ISDIR(st.st_mode))
    throw std::runtime_error("cannot write " + describe(path, resolved) + ": " + folder + " is not a directory");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) fail(describe(path, resolved), errno);
}

void refuseInput(const std::string& path, const struct stat& st) {
  if (const std::optional<std::string> input = inputFileAt(st.st_dev, st.st_ino))
    throw InputError("cannot write " + path + ": it is an input of this command" +
                     (*input == path ? std::string() : " (" + *input + ")"));
}

OutputTarget classify(const std::string& path, const struct stat& st, bool viaLink) {
  if (S_ISDIR(st.st_mode)) fail(path, EISDIR);
  if (S_ISBLK(st.st_mode))
    throw InputError("cannot write " + path + ": it is a block device (a disk); refusing to write over it");
  refuseInput(path, st);
  if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)) return {OutputKind::Stream, path};
  const std::string resolved = viaLink ? followLinks(path) : path;
  checkFolder(path, resolved);
  return {OutputKind::RegularFile, resolved};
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

/// /dev/stdout is stdout itself (stdio's buffer first); another descriptor is written as it is.
void writeDescriptor(const std::string& path, int fd, std::span<const std::uint8_t> bytes) {
  if (fd == 1) return writeToStdout(bytes);
  if (::fcntl(fd, F_GETFD) < 0) fail(path, EBADF);
  if (const int error = writeAll(fd, bytes); error != 0) fail(path, error);
}

/// Closes the descriptor whatever path leads out.
struct Descriptor {
  int fd = -1;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
  int release() { return std::exchange(fd, -1); }
};

/// A Unix socket is not opened but connected to.
int connectSocket(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) fail(path, ENAMETOOLONG);
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  Descriptor s{::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0)};
  if (s.fd < 0) fail(path, errno);
  if (::connect(s.fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) fail(path, errno);
  return s.release();
}

/// Opens a device or FIFO for writing, in place. A FIFO with no reader yet is waited for
/// (open() would block where a signal could not stop it), polling for an interrupt.
int openStream(const std::string& path) {
  for (;;) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (fd >= 0) {
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
      return fd;
    }
    const int error = errno;
    if (error == ENXIO) {
      struct stat st {};
      if (::stat(path.c_str(), &st) == 0 && S_ISSOCK(st.st_mode)) return connectSocket(path);
      if (::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode)) {
        throwIfInterrupted(" while waiting for a reader of " + path);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
    }
    if (error != EINTR) fail(path, error);
  }
}

void writeStream(const std::string& path, std::span<const std::uint8_t> bytes) {
  Descriptor d{openStream(path)};
  // Resolved as a stream a moment ago; a regular file now (replaced in between) would be
  // overwritten in place, untruncated: refused instead.
  struct stat st {};
  if (::fstat(d.fd, &st) == 0 && S_ISREG(st.st_mode))
    throw std::runtime_error("cannot write " + path + ": it became a regular file while being opened");
  if (const int error = writeAll(d.fd, bytes); error != 0) fail(path, error);
  if (::close(d.release()) != 0 && errno != EINTR) fail(path, errno);
}

/// Removes the temporary file unless renamed: whatever path leads out of the write.
struct TempFile {
  std::string path;
  int fd = -1;
  std::unique_ptr<TemporaryFileRegistration> registration;  // released after the file is gone
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!path.empty()) ::unlink(path.c_str());
  }
};

void writeReplacing(const std::string& path, const std::string& resolved, std::span<const std::uint8_t> bytes) {
  const fs::path p(resolved);
  const fs::path dir = p.parent_path();
  const std::string stem = "." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-";
  TempFile temp;
  for (int attempt = 0; temp.fd < 0; ++attempt) {
    const std::string name = stem + std::to_string(tempCounter.fetch_add(1));
    const std::string candidate = dir.empty() ? name : (dir / name).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      temp.registration = std::make_unique<TemporaryFileRegistration>(candidate);
      temp.path = candidate;
      temp.fd = fd;
    } else if (errno != EEXIST || attempt >= 100) {
      fail(describe(path, resolved), errno);
    }
  }
  if (const int error = writeAll(temp.fd, bytes); error != 0) fail(describe(path, resolved), error);
  if (::close(std::exchange(temp.fd, -1)) != 0) fail(describe(path, resolved), errno);
  throwIfInterrupted("; " + path + " was not written");  // the temporary file goes with `temp`
  if (::rename(temp.path.c_str(), resolved.c_str()) != 0) fail(describe(path, resolved), errno);
  temp.path.clear();  // renamed: nothing left to remove
}

}  // namespace

OutputTarget resolveOutput(const std::string& path) {
  if (ownDescriptor(path) >= 0) return {OutputKind::Descriptor, path};
  if (path.empty()) throw std::runtime_error("cannot write a file with an empty name");
  if (!fs::path(path).has_filename()) fail(path, EISDIR);  // "out/" names a directory, existing or not
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno != ENOENT && errno != ENOTDIR) fail(path, errno);  // ENOTDIR: checkFolder names the folder
    checkFolder(path, path);
    return {OutputKind::NewFile, path};
  }
  if (!S_ISLNK(st.st_mode)) return classify(path, st, false);
  if (::stat(path.c_str(), &st) == 0) return classify(path, st, true);
  if (errno != ENOENT) fail(path, errno);          // ELOOP: "Too many levels of symbolic links"
  const std::string resolved = followLinks(path);  // dangling: its target is created
  checkFolder(path, resolved);
  return {OutputKind::NewFile, resolved};
}

void writeOutput(const std::string& path, std::span<const std::uint8_t> bytes) {
  const OutputTarget target = resolveOutput(path);
  switch (target.kind) {
    case OutputKind::Stream:
      return writeStream(target.path, bytes);
    case OutputKind::Descriptor:
      return writeDescriptor(path, ownDescriptor(path), bytes);
    case OutputKind::NewFile:
    case OutputKind::RegularFile:
      return writeReplacing(path, target.path, bytes);
  }
}

void writeTextOutput(const std::string& path, std::string_view text) {
  writeOutput(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace orbit::base
