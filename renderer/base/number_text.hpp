#pragma once
// Numbers typed by a user: a command-line argument, a field of a rotation SPEC, a word of a
// viewer script. One grammar everywhere: optional sign, digits, optional fraction and exponent,
// spaces and tabs around it allowed; NaN, infinity and values out of a double's range refused.
// `what` names the number in the one-line error (InputError), so that the caller who knows
// where the text came from (a flag, a script's line) says so.

#include <cstdint>
#include <string>
#include <string_view>

namespace orbit::base {

/// One decimal number. Throws InputError: "WHAT is missing", "WHAT 'text' is not a number",
/// "... is out of range", "... is not finite".
double parseNumber(std::string_view text, std::string_view what);

/// A whole number in [lo, hi] (hi at most 2^53, exact in a double): "WHAT 'text' must be a whole
/// number from lo to hi" otherwise.
std::uint64_t parseWholeNumber(std::string_view text, std::string_view what, std::uint64_t lo, std::uint64_t hi);

/// `text` in single quotes for a message, cut short past 256 characters (a 10 MB argument must
/// not become a 10 MB error line) with its length said.
std::string quoted(std::string_view text);

}  // namespace orbit::base
