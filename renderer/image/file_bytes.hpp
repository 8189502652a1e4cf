#pragma once
// The whole of an image file, for the decoders (png.hpp, exr.hpp) that work in memory, read by
// the one reader of a user's file (base/user_file.hpp). Not noted as an input: these readers
// also look at outputs already there (a sequence's check of the frames it would resume), which
// must stay writable.

#include <cstdint>
#include <string>
#include <vector>

namespace orbit::image {

/// The bytes of the regular file at `path`, a `kind` ("PNG file"). Throws InputError as
/// base::readUserFileBlocks() does ("PATH: PNG file does not exist", "PATH: is a directory, not
/// a PNG file", ...).
std::vector<std::uint8_t> readFileBytes(const std::string& path, const std::string& kind);

}  // namespace orbit::image
