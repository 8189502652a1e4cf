#include "image/file_bytes.hpp"

#include "base/user_file.hpp"

namespace orbit::image {

std::vector<std::uint8_t> readFileBytes(const std::string& path, const std::string& kind) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(base::sizeHint(path));
  base::readUserFileBlocks(path, {.kind = kind, .noteInput = false},
                           [&bytes](std::string_view block) { bytes.insert(bytes.end(), block.begin(), block.end()); });
  return bytes;
}

}  // namespace orbit::image
