#pragma once
// Text files that a user names (scene files, viewer scripts, point files), read whole or a line
// at a time, with the errors a user can act on.

#include <functional>
#include <string>
#include <string_view>

namespace orbit::scene {

/// The whole text of `path`, a `kind` ("scene file", "script file") that a user gave. Throws
/// InputError "PATH: ..." when it does not exist, is a directory, is not a regular file (only
/// with `regularOnly`; a pipe such as `<(...)` is fine otherwise), cannot be opened (with the
/// reason) or read, or is UTF-16 (a byte order mark: what Windows editors save as "Unicode").
std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly);

/// Calls `line` with each line of the regular file `path` in turn (without its '\n'; a last
/// line without one too), reading it in small blocks: a file of any size in little memory, and
/// no pass over a copy of it. The same checks and errors as readUserText.
void forEachUserLine(const std::string& path, const std::string& kind,
                     const std::function<void(std::string_view)>& line);

}  // namespace orbit::scene
