#include "scene/scene_json_text.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "base/error.hpp"
#include "scene/json_read.hpp"
#include "scene/scene_json.hpp"

namespace orbit::scene {
namespace {

using nlohmann::json;

/// Builds the document like nlohmann's own DOM parser, and additionally refuses duplicate keys
/// (which the library would resolve silently, keeping the last) and keeps the byte position of a
/// syntax error, so every message can say where.
class StrictDomBuilder : public nlohmann::json_sax<json> {
 public:
  bool null() override { return place(json(nullptr)); }
  bool boolean(bool b) override { return place(json(b)); }
  bool number_integer(number_integer_t i) override { return place(json(i)); }
  bool number_unsigned(number_unsigned_t u) override { return place(json(u)); }
  bool number_float(number_float_t d, const string_t&) override { return place(json(d)); }
  bool string(string_t& s) override { return place(json(s)); }
  bool binary(binary_t& b) override { return place(json::binary(b)); }
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Frame& f = stack_.back();
    if (f.node->contains(k)) {
      error_ = jsonChild(f.path, k) + ": duplicate key";
      return false;
    }
    f.key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::json::exception& ex) override {
    errorPosition_ = position;
    std::string what = ex.what();
    const std::size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    error_ = what;
    locatedByLibrary_ = dynamic_cast<const nlohmann::json::parse_error*>(&ex) != nullptr;
    return false;
  }

  json& root() { return root_; }
  const std::string& error() const { return error_; }
  /// Byte offset of a syntax error; npos for a duplicate key.
  std::size_t errorPosition() const { return errorPosition_; }
  /// True when the library's message already says line and column.
  bool locatedByLibrary() const { return locatedByLibrary_; }

 private:
  struct Frame {
    json* node;
    std::string path;
    std::string key;  ///< the key whose value comes next (objects only)
  };

  /// Where the next value goes, and the JSON path it will have.
  std::pair<json*, std::string> slot() {
    if (stack_.empty()) return {&root_, ""};
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      const std::string p = jsonIndex(f.path, f.node->size());
      f.node->push_back(nullptr);
      return {&f.node->back(), p};
    }
    return {&(*f.node)[f.key], jsonChild(f.path, f.key)};
  }
  bool place(json v) {
    *slot().first = std::move(v);
    return true;
  }
  bool open(json container) {
    if (stack_.size() >= kMaxJsonDepth) {
      error_ = "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (the limit for scene files)";
      return false;
    }
    auto [node, path] = slot();
    *node = std::move(container);
    stack_.push_back({node, std::move(path), {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  json root_;
  std::vector<Frame> stack_;
  std::string error_;
  std::size_t errorPosition_ = std::string::npos;
  bool locatedByLibrary_ = false;
};

std::string lineAndColumn(const std::string& text, std::size_t position) {
  const std::size_t end = std::min(position, text.size());
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < end; ++i)
    if (text[i] == '\n') {
      ++line;
      lineStart = i + 1;
    }
  return "line " + std::to_string(line) + ", column " + std::to_string(end - lineStart);
}

}  // namespace

json parseSceneJson(std::string_view text, const std::string& name) {
  StrictDomBuilder builder;
  if (!json::sax_parse(text, &builder)) {
    std::string where;
    if (builder.errorPosition() != std::string::npos && !builder.locatedByLibrary())
      where = " at " + lineAndColumn(std::string(text), builder.errorPosition());
    const bool syntax = builder.errorPosition() != std::string::npos;
    throw InputError(name + ": " + (syntax ? "invalid JSON" + where + ": " : std::string()) + builder.error());
  }
  return std::move(builder.root());
}

}  // namespace orbit::scene
