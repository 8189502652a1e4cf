#include "scene/text_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "base/error.hpp"
#include "base/input_files.hpp"

namespace orbit::scene {

std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly) {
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
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(path + ": error while reading the " + kind);
  if (text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0)
    throw InputError(path + ": " + kind + " is UTF-16 (it starts with a byte order mark); save it as UTF-8");
  return text;
}

}  // namespace orbit::scene
