#pragma once
// The project's error policy (docs/design.md, "Errors"): failures are exceptions whose message says
// what and where; `main` catches them once and picks the exit status by type:
//   InputError   bad input from a user (arguments, rotation specs, files, scenes)      exit 2
//   Interrupted  SIGINT, SIGTERM or SIGHUP stopped the work at a frame boundary       exit 128 + signal
//   anything else: devices, memory, I/O, and InternalError (a broken invariant)        exit 1
// Every layer may throw these: this header needs nothing but the standard library.

#include <stdexcept>
#include <string>

namespace orbit {

class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A check inside the program failed: one layer handed another something it promised never to
/// (a transform count that does not match the objects, more lights than the GPU layer takes).
/// Not the user's fault, so exit 1 and not 2; the message still says what and where.
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what) : std::logic_error("internal error: " + what) {}
};

/// The work was stopped by a signal (base/interrupt.hpp) at a point where everything on disk is
/// whole.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// The exit status for a failure, by the policy above.
inline int exitStatusFor(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e) != nullptr) return 2;
  if (const auto* interrupted = dynamic_cast<const Interrupted*>(&e))
    return 128 + interrupted->signal();  // as a shell reports a process its signal ended: 130, 143, 129
  return 1;                              // devices, memory, I/O, and InternalError: not the user's input
}

}  // namespace orbit
