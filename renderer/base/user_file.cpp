#include "base/user_file.hpp"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>
#include <vector>

#include "base/error.hpp"
#include "base/input_files.hpp"

namespace orbit::base {
namespace {

constexpr std::size_t kBlock = 1 << 16;

/// "a scene file", "an OBJ file": the kind with its article, by its first letter.
std::string withArticle(const std::string& kind) {
  const bool vowel = !kind.empty() && std::string_view("aeiouAEIOU").find(kind.front()) != std::string_view::npos;
  return (vowel ? "an " : "a ") + kind;
}

/// ": REASON" for the errno a failed call left, or nothing.
std::string reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

/// `path` opened for reading, after the checks a user can act on.
std::ifstream openUserFile(const std::string& path, const UserFile& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  // Checked first: a directory opens as a stream that reads nothing, which would pass for an
  // empty file.
  if (ec || !fs::exists(st)) throw InputError(path + ": " + file.kind + " does not exist");
  if (fs::is_directory(st)) throw InputError(path + ": is a directory, not " + withArticle(file.kind));
  if (file.regularOnly && !fs::is_regular_file(st)) throw InputError(path + ": is not a regular file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the " + file.kind + " for reading" + reason());
  if (file.noteInput) noteInputFile(path);
  return in;
}

}  // namespace

void readUserFileBlocks(const std::string& path, const UserFile& file,
                        const std::function<void(std::string_view)>& block) {
  std::ifstream in = openUserFile(path, file);
  std::vector<char> bytes(kBlock);  // on the heap: this may run on a thread with a small stack
  for (std::size_t got = kBlock; got == kBlock;) {
    errno = 0;
    in.read(bytes.data(), static_cast<std::streamsize>(kBlock));
    if (in.bad()) throw InputError(path + ": error while reading the " + file.kind + reason());
    got = static_cast<std::size_t>(in.gcount());
    if (got > 0) block(std::string_view(bytes.data(), got));
  }
}

std::string readUserFile(const std::string& path, const UserFile& file) {
  std::string text;
  text.reserve(sizeHint(path));
  readUserFileBlocks(path, file, [&text](std::string_view bytes) { text.append(bytes); });
  return text;
}

std::size_t sizeHint(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<std::size_t>(size);
}

}  // namespace orbit::base
