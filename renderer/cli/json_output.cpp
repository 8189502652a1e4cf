#include "cli/json_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace orbit::cli {
namespace {

void appendCompact(std::string& out, const Json& j) {
  if (j.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i != 0) out += ", ";
      appendCompact(out, j[i]);
    }
    out += ']';
  } else if (j.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      if (!first) out += ", ";
      first = false;
      out += Json(key).dump() + ": ";
      appendCompact(out, value);
    }
    out += '}';
  } else {
    out += j.dump();
  }
}

}  // namespace

std::string formatJson(const Json& j) {
  if (!j.is_object() || j.empty()) {
    std::string out;
    appendCompact(out, j);
    return out + "\n";
  }
  std::string out = "{";
  bool first = true;
  for (const auto& [key, value] : j.items()) {
    if (!first) out += ",\n ";
    first = false;
    out += Json(key).dump() + ": ";
    appendCompact(out, value);
  }
  return out + "}\n";
}

void emit(const std::string& text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw std::runtime_error(std::string("cannot write to standard output: ") +
                             std::strerror(errno != 0 ? errno : EIO));
}

}  // namespace orbit::cli
