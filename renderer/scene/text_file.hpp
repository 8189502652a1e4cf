#pragma once
// Text files that a user names (scene files, viewer scripts, point files, meshes), read whole or
// a line at a time through the one reader of a user's file (base/user_file.hpp), and refused
// when they are UTF-16.

#include <functional>
#include <string>
#include <string_view>

namespace orbit::scene {

/// The whole text of `path`, a `kind` ("scene file", "script file") that a user gave, noted as
/// an input. Throws InputError "PATH: ..." as base::readUserFile() does (a file that is not
/// regular only with `regularOnly`; a pipe such as `<(...)` is fine otherwise), or when it is
/// UTF-16 (a byte order mark: what Windows editors save as "Unicode").
std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly);

/// Calls `line` with each line of the regular file `path` in turn (without its '\n'; a last
/// line without one too), reading it in small blocks: a file of any size in little memory, and
/// no pass over a copy of it. The same checks and errors as readUserText.
void forEachUserLine(const std::string& path, const std::string& kind,
                     const std::function<void(std::string_view)>& line);

}  // namespace orbit::scene
