#include "base/number_text.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "base/error.hpp"

namespace orbit::base {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 256;
  if (text.size() <= kMax) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMax - 3)) + "...' (" + std::to_string(text.size()) + " characters)";
}

double parseNumber(std::string_view text, std::string_view what) {
  std::string_view s = trim(text);
  if (s.empty()) throw InputError(std::string(what) + " is missing");
  if (s.front() == '+') s.remove_prefix(1);  // from_chars takes '-' but not '+'
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range)
    throw InputError(std::string(what) + " " + quoted(text) + " is out of range");
  if (ec != std::errc() || end != s.data() + s.size())
    throw InputError(std::string(what) + " " + quoted(text) + " is not a number");
  if (!std::isfinite(value)) throw InputError(std::string(what) + " " + quoted(text) + " is not finite");
  return value;
}

std::uint64_t parseWholeNumber(std::string_view text, std::string_view what, std::uint64_t lo, std::uint64_t hi) {
  const double v = parseNumber(text, what);
  if (v != std::floor(v) || v < static_cast<double>(lo) || v > static_cast<double>(hi))
    throw InputError(std::string(what) + " '" + std::string(text) + "' must be a whole number from " +
                     std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<std::uint64_t>(v);
}

}  // namespace orbit::base
