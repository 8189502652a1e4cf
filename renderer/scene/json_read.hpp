#pragma once
// Checked reading of scene JSON: every accessor names the JSON path of the value it refuses, in
// one line, as docs/design.md asks ("Unknown keys, wrong types and out-of-range values are errors
// that name the JSON path"): `meshes[2].scale: must be a number, got "big"`. Paths are written
// `a.b[3].c`; the document itself is "top level".

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/types.hpp"

namespace orbit::scene {

/// Throws InputError "<path>: <what>" ("top level" for the empty path).
[[noreturn]] void failAt(const std::string& path, const std::string& what);

/// `path.key`, or `key` at the top level (empty path).
std::string jsonChild(const std::string& path, std::string_view key);
/// `path[index]`.
std::string jsonIndex(const std::string& path, std::size_t index);
/// A short, one-line description of a value for messages: its JSON text (cut at 40 characters),
/// or NaN / inf / -inf for non-finite numbers.
std::string describeJson(const nlohmann::json& j);

/// Throws unless j is an object whose keys are all in `allowed`; an unknown key is reported at
/// its own path (`camera.zoom: unknown key; ...`) with the keys allowed there.
void requireObject(const nlohmann::json& j, const std::string& path, std::initializer_list<std::string_view> allowed);
/// An array of exactly n finite numbers.
std::vector<double> readNumbers(const nlohmann::json& j, const std::string& path, std::size_t n);
/// A finite number (integer or not). Booleans are not numbers.
double readNumber(const nlohmann::json& j, const std::string& path);
/// An array of exactly three finite numbers.
math::Vec3 readVec3(const nlohmann::json& j, const std::string& path);
/// readVec3, refused when zero, returned scaled to unit length (a direction or an axis).
math::Vec3 readDirection(const nlohmann::json& j, const std::string& path);
/// A string.
std::string readString(const nlohmann::json& j, const std::string& path);

}  // namespace orbit::scene
