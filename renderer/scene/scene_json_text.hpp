#pragma once
// A scene file's text to a JSON document (scene_json.hpp reads the document): stricter than the
// library's own parser, so that every message can say where and nothing is dropped silently.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace orbit::scene {

/// The document `text` holds, built as nlohmann's DOM parser builds it, refusing duplicate keys
/// (which the library would resolve silently, keeping the last) and nesting deeper than
/// kMaxJsonDepth. Throws InputError "<name>: invalid JSON at line L, column C: ..." for a syntax
/// error, "<name>: <JSON path>: duplicate key" for a duplicate key.
nlohmann::json parseSceneJson(std::string_view text, const std::string& name);

}  // namespace orbit::scene
