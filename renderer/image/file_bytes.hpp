#pragma once
// The whole of an image file, for the decoders (png.hpp, exr.hpp) that work in memory.

#include <cstdint>
#include <string>
#include <vector>

namespace orbit::image {

/// The bytes of the file at `path`. Throws InputError naming it when it is missing ("no such
/// file"), a directory ("is a directory, not <kind>") or unreadable.
std::vector<std::uint8_t> readFileBytes(const std::string& path, const std::string& kind);

}  // namespace orbit::image
