#pragma once
// The one reader of a file a user names (scene files, meshes, glTF files, point files, scripts,
// images): the checks a user can act on first, then the bytes in blocks, so that a file of any
// size can be read whole or streamed. Every error is an InputError that starts with the path:
//
//   PATH: KIND does not exist
//   PATH: is a directory, not a KIND                  ("an" before a vowel: "an OBJ file")
//   PATH: is not a regular file                        (with regularOnly; a pipe passes otherwise)
//   PATH: cannot open the KIND for reading: REASON
//   PATH: error while reading the KIND: REASON
//
// A file read as an input is noted (input_files.hpp), so that no output of this process
// replaces it; one read only to look at an output already there is not.

#include <functional>
#include <string>
#include <string_view>

namespace orbit::base {

/// How a file is read and named.
struct UserFile {
  std::string kind;         ///< what it is, for messages: "scene file", "PNG file"
  bool regularOnly = true;  ///< refuse what is not a regular file (a FIFO, a device)
  bool noteInput = true;    ///< note it as an input of this process (input_files.hpp)
};

/// Calls `block` with each block of `path`'s bytes in turn (at most 64 KiB each; none for an
/// empty file). Throws InputError as above.
void readUserFileBlocks(const std::string& path, const UserFile& file,
                        const std::function<void(std::string_view)>& block);

/// The whole of `path`, read as readUserFileBlocks() reads it.
std::string readUserFile(const std::string& path, const UserFile& file);

/// The size `path` has now (it may still change), or 0 when it has none: room to reserve.
std::size_t sizeHint(const std::string& path);

}  // namespace orbit::base
