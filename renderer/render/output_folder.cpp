#include "render/output_folder.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "base/error.hpp"
#include "image/exr.hpp"
#include "image/png.hpp"
#include "render/frame_files.hpp"

namespace orbit::render {
namespace {

namespace fs = std::filesystem;

/// True when `path` holds a complete file of the kind its name says, of the given size.
bool isWholeFile(const fs::path& path, std::uint32_t width, std::uint32_t height) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return false;
  const std::optional<FrameFileKind> kind = frameFileOf(path.filename().string());
  if (!kind) return false;
  try {
    switch (kind->encoding) {
      case FrameEncoding::FloatExr: {
        const image::ExrImage exr = image::readExr(path.string());
        return exr.width == width && exr.height == height;
      }
      case FrameEncoding::Gray16Png: {
        const image::Gray16Image gray = image::readGray16Png(path.string());
        return gray.width == width && gray.height == height;
      }
      case FrameEncoding::Rgba8Png: {
        const image::Image picture = image::readPng(path.string());
        return picture.width == width && picture.height == height;
      }
    }
  } catch (const std::exception&) {
  }
  return false;
}

}  // namespace

void checkOutputFolder(const std::string& dir) {
  if (dir.empty()) throw InternalError("a sequence was given no output folder");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw std::runtime_error("cannot write frames to " + dir + ": it is not a directory");
  fs::path existing = fs::absolute(dir, ec);
  while (!existing.empty() && !fs::exists(existing, ec) && existing.has_parent_path() &&
         existing.parent_path() != existing)
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw std::runtime_error("cannot create " + dir + ": " + existing.string() + " is not a directory");
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;  // before anything else can change it
    throw std::runtime_error((fs::exists(dir, ec) ? "cannot write frames to " : "cannot create ") + dir + ": " +
                             std::strerror(error));
  }
}

void makeOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir + ": " + ec.message());
}

bool isWholeFrame(const std::vector<std::string>& paths, std::uint32_t width, std::uint32_t height) {
  return std::all_of(paths.begin(), paths.end(),
                     [&](const std::string& path) { return isWholeFile(path, width, height); });
}

std::optional<std::size_t> frameOfFile(const std::string& name) {
  const std::string_view prefix = "frame_";
  if (name.rfind(prefix, 0) != 0) return std::nullopt;
  std::size_t end = prefix.size();
  while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
  if (end == prefix.size() || end - prefix.size() > 9) return std::nullopt;
  const std::string_view rest = std::string_view(name).substr(end);
  if (std::none_of(kFrameFiles.begin(), kFrameFiles.end(), [rest](const FrameFileKind& k) { return rest == k.suffix; }))
    return std::nullopt;
  const std::size_t index = std::stoul(name.substr(prefix.size(), end - prefix.size()));
  return frameFileName(index) == name.substr(0, end) + ".png" ? std::optional(index) : std::nullopt;
}

void removeStaleTemporaries(const fs::path& dir, const FrameRange& range) {
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const std::size_t tmp = name.find(".tmp-");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos) continue;
    const std::optional<std::size_t> frame = frameOfFile(name.substr(1, tmp - 1));
    if (frame && *frame >= range.begin && *frame < range.end) fs::remove(entry.path(), ec);
  }
}

}  // namespace orbit::render
