#pragma once
// JSON as the CLI prints it: one top-level key a line, values compact with ", " between items,
// numbers in the shortest form that reads back as the same double (so no digit is lost; this
// is what docs/design.md's "%.17g" asks for, without the noise digits).

#include <string>

#include <nlohmann/json.hpp>

namespace orbit::cli {

using Json = nlohmann::ordered_json;

/// The text of j followed by a newline, laid out as above.
std::string formatJson(const Json& j);

/// Writes the whole text to stdout or throws: a full disk or closed pipe is a runtime failure.
void emit(const std::string& text);

}  // namespace orbit::cli
