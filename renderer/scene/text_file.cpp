#include "scene/text_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "base/error.hpp"
#include "base/input_files.hpp"

namespace orbit::scene {
namespace {

constexpr std::size_t kBlock = 1 << 16;

/// `path` opened for reading, after the checks a user can act on.
std::ifstream openUserFile(const std::string& path, const std::string& kind, bool regularOnly) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  // Checked first: a directory opens as a stream that reads nothing, which would pass for an
  // empty file.
  if (ec || !fs::exists(st)) throw InputError(path + ": " + kind + " does not exist");
  if (fs::is_directory(st)) throw InputError(path + ": is a directory, not a " + kind);
  if (regularOnly && !fs::is_regular_file(st)) throw InputError(path + ": is not a regular file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path + ": cannot open the " + kind + " for reading" +
                     (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
  base::noteInputFile(path);
  return in;
}

/// Reads up to kBlock bytes into `block`; the count read. Throws on a read error.
std::size_t readBlock(std::ifstream& in, char* block, const std::string& path, const std::string& kind) {
  errno = 0;
  in.read(block, static_cast<std::streamsize>(kBlock));
  if (in.bad())
    throw InputError(path + ": error while reading the " + kind +
                     (errno != 0 ? std::string(": ") + std::strerror(errno) : std::string()));
  return static_cast<std::size_t>(in.gcount());
}

void refuseUtf16(std::string_view start, const std::string& path, const std::string& kind) {
  if (start.starts_with("\xFF\xFE") || start.starts_with("\xFE\xFF"))
    throw InputError(path + ": " + kind + " is UTF-16 (it starts with a byte order mark); save it as UTF-8");
}

}  // namespace

std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly) {
  std::ifstream in = openUserFile(path, kind, regularOnly);
  std::string text;
  std::error_code ec;  // room for the size the file has now (it may still change), if it has one
  if (const std::uintmax_t size = std::filesystem::file_size(path, ec); !ec) text.reserve(size);
  std::vector<char> block(kBlock);  // on the heap: this may run on a thread with a small stack
  for (std::size_t got = kBlock; got == kBlock;) {
    got = readBlock(in, block.data(), path, kind);
    text.append(block.data(), got);
  }
  refuseUtf16(text, path, kind);
  return text;
}

void forEachUserLine(const std::string& path, const std::string& kind,
                     const std::function<void(std::string_view)>& line) {
  std::ifstream in = openUserFile(path, kind, true);
  std::string carried;              // a line begun in one block and ended in a later one
  std::vector<char> block(kBlock);  // on the heap: this may run on a thread with a small stack
  bool first = true;
  for (std::size_t got = kBlock; got == kBlock;) {
    got = readBlock(in, block.data(), path, kind);
    std::string_view rest(block.data(), got);
    if (first) refuseUtf16(rest, path, kind), first = false;
    for (std::size_t end; (end = rest.find('\n')) != std::string_view::npos; rest.remove_prefix(end + 1)) {
      if (carried.empty()) {
        line(rest.substr(0, end));
      } else {
        carried.append(rest.substr(0, end));
        line(carried);
        carried.clear();
      }
    }
    carried.append(rest);
  }
  if (!carried.empty()) line(carried);
}

}  // namespace orbit::scene
