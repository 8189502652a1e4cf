#pragma once
// Bad input about one option of a library's typed options (docs/design.md, "Errors"). The
// message names the option in the library's own words ("the trim must be in [0, 1)"); a front end
// that spells its options otherwise (the command line's flags) rewrites it from option() and
// rule(), which together say all the message says. Each library names its options with an enum
// of its own and says how a message starts with one: `optionSubject(Option)` beside the enum,
// found by argument-dependent lookup.

#include <string>

#include "base/error.hpp"

namespace orbit::base {

template <class Option>
class OptionError : public InputError {
 public:
  /// `rule`: what the option breaks, to follow its subject ("must be positive").
  OptionError(Option option, const std::string& rule)
      : InputError(optionSubject(option) + rule), option_(option), rule_(rule) {}
  Option option() const { return option_; }
  const std::string& rule() const { return rule_; }

 private:
  Option option_;
  std::string rule_;
};

}  // namespace orbit::base
