#pragma once
// OBJ text screened before tinyobjloader reads it (obj_loader.hpp): what tinyobjloader would read
// wrongly without a word, or slowly, is refused here with the line it is on.

#include <string>

namespace orbit::scene {

/// Prepares OBJ text for tinyobjloader, in one pass over its lines (split at \n or \r, as
/// tinyobjloader splits them; the keyword may follow blanks):
///   - skin-weight lines ("vw ...") become comments: nothing here uses them, and tinyobjloader
///     converts their joint numbers to int unchecked, undefined behaviour for "vw 0 1e30 1"
///     (found by the OBJ fuzz target; fuzz/regressions/obj);
///   - the fields of a v, vn or vt line, up to a field that starts a comment (#), must be
///     numbers (isObjNumber), at least three of them (one for vt): otherwise an InputError names
///     the line, where tinyobjloader would read 0 without a word.
void screenObjText(std::string& text, const std::string& what);

}  // namespace orbit::scene
