#include "scene/text_file.hpp"

#include "base/error.hpp"
#include "base/user_file.hpp"

namespace orbit::scene {
namespace {

void refuseUtf16(std::string_view start, const std::string& path, const std::string& kind) {
  if (start.starts_with("\xFF\xFE") || start.starts_with("\xFE\xFF"))
    throw InputError(path + ": " + kind + " is UTF-16 (it starts with a byte order mark); save it as UTF-8");
}

}  // namespace

std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly) {
  std::string text = base::readUserFile(path, {.kind = kind, .regularOnly = regularOnly});
  refuseUtf16(text, path, kind);
  return text;
}

void forEachUserLine(const std::string& path, const std::string& kind,
                     const std::function<void(std::string_view)>& line) {
  std::string carried;  // a line begun in one block and ended in a later one
  bool first = true;
  base::readUserFileBlocks(path, {.kind = kind}, [&](std::string_view rest) {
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
  });
  if (!carried.empty()) line(carried);
}

}  // namespace orbit::scene
