#include "render/frame_files.hpp"

#include <filesystem>

namespace orbit::render {

std::optional<FrameFileKind> frameFileOf(std::string_view name) {
  std::optional<FrameFileKind> best;
  for (const FrameFileKind& kind : kFrameFiles)
    if (name.size() >= kind.suffix.size() && name.substr(name.size() - kind.suffix.size()) == kind.suffix &&
        (!best || kind.suffix.size() > best->suffix.size()))
      best = kind;
  return best;
}

std::string siblingPath(const std::string& colorPath, std::string_view suffix) {
  const std::filesystem::path p(colorPath);
  return (p.parent_path() / (p.stem().string() + std::string(suffix))).string();
}

std::string framePath(const std::string& colorPath, FrameFile file) {
  return siblingPath(colorPath, frameFileKind(file).suffix);
}

}  // namespace orbit::render
