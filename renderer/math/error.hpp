#pragma once
// The project's error policy (DESIGN.md, "Errors"): failures are exceptions whose message says
// what and where; `main` catches them once. Bad input from a user (arguments, rotation specs,
// files, scenes) is an InputError and exits with status 2; everything else that goes wrong at
// run time (devices, memory, I/O) is a std::runtime_error and exits with status 1.

#include <stdexcept>

namespace orbit {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace orbit
