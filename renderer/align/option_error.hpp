#pragma once
// A registration option that cannot be used. The message names the option in the library's own
// words ("the trim", "a scale"); a front end that spells the options otherwise (a command line's
// flags) rewrites it from option() and rule(), which together say all the message says.

#include <string>

#include "base/error.hpp"

namespace orbit::align {

/// Which option an OptionError is about.
enum class Option { Trim, MaxDistance, MaxIterations, Scale, TargetNormals };

class OptionError : public InputError {
 public:
  /// `rule`: what the option breaks, to follow its name ("must be positive").
  OptionError(Option option, const std::string& rule) : InputError(subject(option) + rule), option_(option), rule_(rule) {}
  Option option() const { return option_; }
  const std::string& rule() const { return rule_; }

  /// The option's name as a message starts with it (with what parts it from the rule).
  static std::string subject(Option option) {
    switch (option) {
      case Option::Trim: return "the trim ";
      case Option::MaxDistance: return "the maximum distance ";
      case Option::MaxIterations: return "the maximum number of iterations ";
      case Option::Scale: return "a scale: ";
      case Option::TargetNormals: return "";  // the rule names them
    }
    return "";
  }

 private:
  Option option_;
  std::string rule_;
};

}  // namespace orbit::align
