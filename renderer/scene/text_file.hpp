#pragma once
// Text files that a user names (scene files, viewer scripts), read whole with the errors a user
// can act on.

#include <string>

namespace orbit::scene {

/// The whole text of `path`, a `kind` ("scene file", "script file") that a user gave. Throws
/// InputError "PATH: ..." when it does not exist, is a directory, is not a regular file (only
/// with `regularOnly`; a pipe such as `<(...)` is fine otherwise), cannot be opened (with the
/// reason) or read, or is UTF-16 (a byte order mark: what Windows editors save as "Unicode").
std::string readUserText(const std::string& path, const std::string& kind, bool regularOnly);

}  // namespace orbit::scene
