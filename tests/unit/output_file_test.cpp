// The output writer (base/output_file.hpp): a file changes only when the whole write succeeded,
// no temporary file is left behind, "-" is standard output, symbolic links are followed and
// stay, devices, FIFOs and sockets are written in place and stay what they are, inputs and block
// devices are refused. Every test works in a temporary directory of its own.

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
  EXPECT_EQ(base::resolveOutput("-").kind, base::OutputKind::Descriptor);  // as /dev/stdout
  withStdoutTo(captured, O_WRONLY | O_CREAT | O_TRUNC, [&] { base::writeOutput("-", bytes); });
  EXPECT_EQ(readBytes(captured), bytes);
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"stdout.bin"}) << "no file named '-'";
}

TEST(AtomicFile, DashReportsAFailingStandardOutput) {
  std::string message;
  withStdoutTo("/dev/full", O_WRONLY,
               [&] { message = messageOf<std::runtime_error>([] { base::writeOutput("-", Bytes(10, 'x')); }); });
  EXPECT_EQ(message, std::string("cannot write to standard output: ") + std::strerror(ENOSPC));
}

}  // namespace output_file_test

// ---- what the writer looks at: links, streams, devices, inputs --------------------------------

namespace output_file_test {

std::string linkTarget(const std::string& link) {
  struct stat st {};
  EXPECT_EQ(::lstat(link.c_str(), &st), 0) << link;
  EXPECT_TRUE(S_ISLNK(st.st_mode)) << link << " is no longer a symbolic link";
  return fs::read_symlink(link).string();
}

/// Reads everything from a FIFO or socket descriptor on a thread of its own. `unblock` makes
/// a reader still waiting to open (the writer failed before it connected) give up: get() and
/// the destructor call it, so that a failing test ends instead of waiting for ever.
class Drain {
 public:
  Drain(std::function<int()> open, std::function<void()> unblock)
      : unblock_(std::move(unblock)), thread_([this, open] {
          const int fd = open();
          if (fd < 0) return;
          std::uint8_t chunk[4096];
          for (ssize_t n; (n = ::read(fd, chunk, sizeof chunk)) > 0;) bytes_.insert(bytes_.end(), chunk, chunk + n);
          ::close(fd);
        }) {}
  ~Drain() {
    if (thread_.joinable()) get();
  }
  Drain(const Drain&) = delete;
  Drain& operator=(const Drain&) = delete;
  Bytes get() {
    unblock_();
    thread_.join();
    return bytes_;
  }

 private:
  std::function<void()> unblock_;
  Bytes bytes_;
  std::thread thread_;
};

/// Connects to a Unix socket and hangs up: an accept() still waiting returns.
void connectAndClose(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  std::memcpy(address.sun_path, path.c_str(), std::min(path.size() + 1, sizeof address.sun_path - 1));
  ::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address);
  ::close(fd);
}

/// Undoes what a test did to this process's state, whatever assertion ends it.
struct Finally {
  std::function<void()> undo;
  ~Finally() { undo(); }
};

/// A device node made in the test's own folder (never the real /dev entry), or nothing when
/// this user may not make one.
bool makeNode(const std::string& path, mode_t type, unsigned major, unsigned minor) {
  return ::mknod(path.c_str(), type | 0666, makedev(major, minor)) == 0;
}

TEST(OutputFile, ALinkIsFollowedItsTargetReplacedAndTheLinkStays) {
  TempDir dir;
  fs::create_directory(dir.path() / "data");
  writeBytes(dir.file("data/real.png"), bytesOf("old"));
  fs::create_symlink("data/real.png", dir.path() / "link.png");  // relative to the link's folder
  const Bytes bytes(70000, 42);
  base::writeOutput(dir.file("link.png"), bytes);
  EXPECT_EQ(linkTarget(dir.file("link.png")), "data/real.png");
  EXPECT_EQ(readBytes(dir.file("data/real.png")), bytes);
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"data", "link.png"}));
  EXPECT_EQ(listDir(dir.path() / "data"), std::vector<std::string>{"real.png"}) << "no temporary file left";
}

TEST(OutputFile, AChainOfLinksEndsInTheFileThatIsReplaced) {
  TempDir dir, other;
  writeBytes(other.file("end.png"), bytesOf("old"));
  fs::create_symlink(other.file("end.png"), dir.path() / "b");  // absolute, into another folder
  fs::create_symlink("b", dir.path() / "a");
  const base::OutputTarget target = base::resolveOutput(dir.file("a"));
  EXPECT_EQ(target.kind, base::OutputKind::RegularFile);
  EXPECT_EQ(target.path, other.file("end.png"));
  base::writeOutput(dir.file("a"), bytesOf("new"));
  EXPECT_EQ(readBytes(other.file("end.png")), bytesOf("new"));
  EXPECT_EQ(linkTarget(dir.file("a")), "b");
  EXPECT_EQ(linkTarget(dir.file("b")), other.file("end.png"));
  EXPECT_EQ(listDir(other.path()), std::vector<std::string>{"end.png"});
}

TEST(OutputFile, ADanglingLinkCreatesItsTarget) {
  TempDir dir;
  fs::create_symlink("made.png", dir.path() / "link.png");
  EXPECT_EQ(base::resolveOutput(dir.file("link.png")).kind, base::OutputKind::NewFile);
  base::writeOutput(dir.file("link.png"), bytesOf("png"));
  EXPECT_EQ(linkTarget(dir.file("link.png")), "made.png");
  EXPECT_EQ(readBytes(dir.file("made.png")), bytesOf("png"));
  // One into a folder that does not exist is the folder's error, naming the link and its target.
  fs::create_symlink("missing/x.png", dir.path() / "deep.png");
  const std::string message =
      messageOf<std::runtime_error>([&] { base::writeOutput(dir.file("deep.png"), bytesOf("x")); });
  EXPECT_NE(message.find(dir.file("deep.png") + " (a link to "), std::string::npos) << message;
  EXPECT_NE(message.find(std::strerror(ENOENT)), std::string::npos) << message;
}

TEST(OutputFile, ALinkLoopIsAnErrorAndCreatesNothing) {
  TempDir dir;
  fs::create_symlink("two", dir.path() / "one");
  fs::create_symlink("one", dir.path() / "two");
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::writeOutput(dir.file("one"), bytesOf("x")); }),
            "cannot write " + dir.file("one") + ": " + std::strerror(ELOOP));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"one", "two"}));
}

TEST(OutputFile, AFifoIsWrittenInPlaceAndStaysAFifo) {
  TempDir dir;
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(base::resolveOutput(fifo).kind, base::OutputKind::Stream);
  Drain reader([&] { return ::open(fifo.c_str(), O_RDONLY); },
               [&] {
                 const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // a reader waits: end of file for it
                 if (fd >= 0) ::close(fd);
               });
  const Bytes bytes(300000, 7);  // several times a pipe's buffer
  base::writeOutput(fifo, bytes);
  EXPECT_EQ(reader.get(), bytes);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"pipe"});
}

TEST(OutputFile, AUnixSocketIsConnectedToAndStays) {
  TempDir dir;
  const std::string path = dir.file("sock");
  const int server = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  ASSERT_EQ(::bind(server, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  ASSERT_EQ(::listen(server, 1), 0);
  bool wrote = false;
  Drain reader([&] { return ::accept(server, nullptr, nullptr); },
               [&] {
                 if (!wrote) connectAndClose(path);
               });
  base::writeOutput(path, bytesOf("through a socket"));
  wrote = true;
  EXPECT_EQ(reader.get(), bytesOf("through a socket"));
  ::close(server);
  struct stat st {};
  ASSERT_EQ(::lstat(path.c_str(), &st), 0);
  EXPECT_TRUE(S_ISSOCK(st.st_mode));
}

TEST(OutputFile, CharacterDevicesAreWrittenInPlaceAndStayDevices) {
  TempDir dir;
  const std::string null = dir.file("null"), full = dir.file("full");
  if (!makeNode(null, S_IFCHR, 1, 3) || !makeNode(full, S_IFCHR, 1, 7))
    GTEST_SKIP() << "making device nodes needs root (mknod: " << std::strerror(errno) << ")";
  base::writeOutput(null, Bytes(5000, 1));
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::writeOutput(full, Bytes(5000, 1)); }),
            "cannot write " + full + ": " + std::strerror(ENOSPC));
  for (const std::string& node : {null, full}) {
    struct stat st {};
    ASSERT_EQ(::lstat(node.c_str(), &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << node << " is no longer a device";
  }
  // Through a link, as /dev/stdout is one.
  fs::create_symlink(null, dir.path() / "link");
  EXPECT_EQ(base::resolveOutput(dir.file("link")).kind, base::OutputKind::Stream);
  base::writeOutput(dir.file("link"), Bytes(10, 1));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"full", "link", "null"}));
}

TEST(OutputFile, ABlockDeviceIsRefused) {
  TempDir dir;
  const std::string disk = dir.file("disk");
  if (!makeNode(disk, S_IFBLK, 7, 0))
    GTEST_SKIP() << "making device nodes needs root (mknod: " << std::strerror(errno) << ")";
  const std::string message = messageOf<orbit::InputError>([&] { base::writeOutput(disk, bytesOf("x")); });
  EXPECT_NE(message.find("block device"), std::string::npos) << message;
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"disk"});
}

TEST(OutputFile, AnInputIsNeverWrittenNorReplacedThroughALink) {
  TempDir dir;
  writeBytes(dir.file("scene.json"), bytesOf("{}"));
  fs::create_symlink("scene.json", dir.path() / "alias.png");
  base::noteInputFile(dir.file("scene.json"));
  const Finally forget{[] { base::forgetInputFiles(); }};
  const std::string message =
      messageOf<orbit::InputError>([&] { base::writeOutput(dir.file("scene.json"), bytesOf("x")); });
  EXPECT_EQ(message, "cannot write " + dir.file("scene.json") + ": it is an input of this command");
  const std::string viaLink =
      messageOf<orbit::InputError>([&] { base::writeOutput(dir.file("alias.png"), bytesOf("x")); });
  EXPECT_NE(viaLink.find("it is an input of this command (" + dir.file("scene.json") + ")"), std::string::npos)
      << viaLink;
  EXPECT_EQ(readBytes(dir.file("scene.json")), bytesOf("{}"));
  EXPECT_EQ(listDir(dir.path()), (std::vector<std::string>{"alias.png", "scene.json"}));
}

TEST(OutputFile, DevStdoutIsTheDescriptorNotTheFileItLeadsTo) {
  // `orbit render -o /dev/stdout >> log`: appended to the log, which stays the same file (a
  // rename over the link's target would have replaced it, the log lost).
  TempDir dir;
  const std::string log = dir.file("log");
  writeBytes(log, bytesOf("earlier lines\n"));
  struct stat before {};
  ASSERT_EQ(::stat(log.c_str(), &before), 0);
  EXPECT_EQ(base::resolveOutput("/dev/stdout").kind, base::OutputKind::Descriptor);
  withStdoutTo(log, O_WRONLY | O_APPEND, [&] { base::writeOutput("/dev/stdout", bytesOf("PNG")); });
  EXPECT_EQ(readBytes(log), bytesOf("earlier lines\nPNG"));
  struct stat after {};
  ASSERT_EQ(::stat(log.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino) << "the log was replaced";
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"log"});
  // /dev/fd/N and /proc/self/fd/N: a pipe's write end.
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  base::writeOutput("/dev/fd/" + std::to_string(ends[1]), bytesOf("one "));
  base::writeOutput("/proc/self/fd/" + std::to_string(ends[1]), bytesOf("two"));
  ::close(ends[1]);
  char buffer[16] = {};
  EXPECT_EQ(::read(ends[0], buffer, sizeof buffer), 7);
  EXPECT_EQ(std::string(buffer), "one two");
  ::close(ends[0]);
  // A descriptor that is not open is the system's error, not a file named like it.
  EXPECT_EQ(messageOf<std::runtime_error>([] { base::writeOutput("/dev/fd/987", bytesOf("x")); }),
            std::string("cannot write /dev/fd/987: ") + std::strerror(EBADF));
}

TEST(OutputFile, AFolderThatIsNoFolderIsNamed) {
  TempDir dir;
  writeBytes(dir.file("plain"), bytesOf("a file"));
  EXPECT_EQ(messageOf<std::runtime_error>([&] { base::resolveOutput(dir.file("plain") + "/x.png"); }),
            "cannot write " + dir.file("plain") + "/x.png: " + dir.file("plain") + " is not a directory");
}

}  // namespace output_file_test
