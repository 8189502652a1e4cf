#pragma once
// A registration option that cannot be used (base/option_error.hpp): the message names the option
// in the library's own words ("the trim", "a scale"), and a front end that spells the options
// otherwise rewrites it from option() and rule().

#include <string>

#include "base/option_error.hpp"

namespace orbit::align {

/// Which option an OptionError is about.
enum class Option { Trim, MaxDistance, MaxIterations, Scale, TargetNormals };

/// The option's name as a message starts with it (with what parts it from the rule).
inline std::string optionSubject(Option option) {
  switch (option) {
    case Option::Trim:
      return "the trim ";
    case Option::MaxDistance:
      return "the maximum distance ";
    case Option::MaxIterations:
      return "the maximum number of iterations ";
    case Option::Scale:
      return "a scale: ";
    case Option::TargetNormals:
      return "";  // the rule names them
  }
  return "";
}

using OptionError = base::OptionError<Option>;

}  // namespace orbit::align
