#include "scene/obj_screen.hpp"

#include <cstring>
#include <string_view>

#include "base/error.hpp"

namespace orbit::scene {
namespace {

/// True when `field` is a whole number as OBJ files write them: [+-] digits [. digits] or
/// [+-] . digits, then an optional exponent of at most nine digits. tinyobjloader reads such a
/// field whole; anything else it reads as 0 ("nan", "abc", ".", "-", "1e") or in part ("1.2.3"
/// is 1.2, "1,5" is 1), without a word.
bool isObjNumber(std::string_view f) {
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  std::size_t i = 0, digits = 0;
  if (i < f.size() && (f[i] == '+' || f[i] == '-')) ++i;
  for (; i < f.size() && digit(f[i]); ++i) ++digits;
  if (i < f.size() && f[i] == '.')
    for (++i; i < f.size() && digit(f[i]); ++i) ++digits;
  if (digits == 0) return false;
  if (i < f.size() && (f[i] == 'e' || f[i] == 'E')) {
    ++i;
    if (i < f.size() && (f[i] == '+' || f[i] == '-')) ++i;
    std::size_t exponent = 0;
    for (; i < f.size() && digit(f[i]); ++i) ++exponent;
    if (exponent == 0 || exponent > 9) return false;
  }
  return i == f.size();
}

/// The most corners one OBJ face may have (real files: a few, a CAD cap now and then dozens).
constexpr std::size_t kMaxFaceCorners = 1024;

namespace screen {

bool blank(char c) { return c == ' ' || c == '\t'; }
bool lineEnd(char c) { return c == '\n' || c == '\r'; }

/// Refuses a face line at `i` (its 'f') of more than kMaxFaceCorners corners: tinyobjloader
/// triangulates a polygon in time growing with the square of its corners (a fuzzed face of
/// 12,298 took more than 10 s).
void checkFaceCorners(std::string_view text, std::size_t i, std::size_t line, const std::string& what) {
  const std::size_t n = text.size();
  std::size_t corners = 0;
  for (std::size_t j = i + 1; j < n && !lineEnd(text[j]) && text[j] != '#';) {
    while (j < n && blank(text[j])) ++j;
    if (j >= n || lineEnd(text[j]) || text[j] == '#') break;
    ++corners;
    while (j < n && !blank(text[j]) && !lineEnd(text[j])) ++j;
  }
  if (corners > kMaxFaceCorners)
    throw InputError(what + ": line " + std::to_string(line) + ": a face of " + std::to_string(corners) +
                     " corners; at most " + std::to_string(kMaxFaceCorners) + " are read");
}

/// Checks the fields of the v, vn or vt line whose keyword (`keyword` characters) starts at `i`:
/// numbers up to a comment, at least `needed`. Returns where the line's fields end.
std::size_t checkNumbers(std::string_view text, std::size_t i, std::size_t keyword, std::size_t needed,
                         std::size_t line, const std::string& what) {
  const std::size_t n = text.size();
  const std::string name(text.substr(i, keyword));
  std::size_t numbers = 0;
  for (i += keyword; i < n && !lineEnd(text[i]);) {
    if (blank(text[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < n && !blank(text[end]) && !lineEnd(text[end])) ++end;
    const std::string_view field = text.substr(i, end - i);
    if (field.front() == '#') break;
    if (!isObjNumber(field))
      throw InputError(what + ": line " + std::to_string(line) + ": '" + std::string(field.substr(0, 40)) +
                       "' is not a number");
    ++numbers;
    i = end;
  }
  if (numbers < needed)
    throw InputError(what + ": line " + std::to_string(line) + ": a '" + name + "' line needs " +
                     std::to_string(needed) + (needed == 1 ? " number" : " numbers") + ", it has " +
                     std::to_string(numbers));
  return i;
}

}  // namespace screen

}  // namespace

void screenObjText(std::string& text, const std::string& what) {
  using screen::blank;
  const std::size_t n = text.size();
  const char* const data = text.data();
  std::size_t line = 1;
  std::size_t nextNewline = 0;  // of the \n at or after i; found again only once passed
  for (std::size_t i = 0; i < n;) {
    while (i < n && blank(text[i])) ++i;
    if (i + 2 < n && text[i] == 'v' && text[i + 1] == 'w' && blank(text[i + 2])) text[i] = '#';
    std::size_t keyword = 0, needed = 0;  // the keyword's length, and the numbers it needs
    if (i + 1 < n && text[i] == 'v' && blank(text[i + 1])) {
      keyword = 1;
      needed = 3;
    } else if (i + 2 < n && text[i] == 'v' && (text[i + 1] == 'n' || text[i + 1] == 't') && blank(text[i + 2])) {
      keyword = 2;
      needed = text[i + 1] == 'n' ? 3 : 1;
    }
    if (i + 1 < n && text[i] == 'f' && blank(text[i + 1])) screen::checkFaceCorners(text, i, line, what);
    if (keyword > 0) i = screen::checkNumbers(text, i, keyword, needed, line, what);
    // On to the next line: memchr finds a \n fast; a \r before it that is not part of \r\n
    // ends a line too (old Mac files).
    if (nextNewline < i || nextNewline == 0) {
      const void* found = std::memchr(data + i, '\n', n - i);
      nextNewline = found != nullptr ? static_cast<std::size_t>(static_cast<const char*>(found) - data) : n;
    }
    const void* cr = std::memchr(data + i, '\r', nextNewline - i);
    const std::size_t crAt = cr != nullptr ? static_cast<std::size_t>(static_cast<const char*>(cr) - data) : n;
    i = (crAt + 1 < nextNewline ? crAt : nextNewline) + 1;
    ++line;
  }
}

}  // namespace orbit::scene
