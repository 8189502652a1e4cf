#pragma once
// Stopping on SIGINT, SIGTERM and SIGHUP at a frame boundary (docs/design.md: "SIGINT/SIGTERM stop at
// a frame boundary, leave whole frames only, and exit 130/143").
//
// installInterruptHandlers() (called once by `main`) makes the first such signal only record
// itself: the work polls interruptSignal() or throwIfInterrupted() where stopping leaves every
// file whole (before a frame is drawn, before a finished file is renamed into place), and the
// output writer removes its temporary file instead of renaming it. A second signal, for a user
// who will not wait, removes every temporary file still registered and ends the process at once
// by the signal's default action. Without the handlers (unit tests, libraries used elsewhere)
// signals keep their default action and nothing is ever recorded.
//
// TemporaryFileRegistration lists a temporary file for that second signal: fixed slots of plain
// memory, so that the handler only reads memory and calls unlink(), which is async-signal-safe.

#include <string>

namespace orbit::base {

/// Installs the handlers described above (SA_RESTART: system calls in flight are not broken).
void installInterruptHandlers();

/// The first signal received since the handlers were installed, or 0.
int interruptSignal();

/// Throws orbit::Interrupted ("interrupted by SIGINT" and `what`, e.g. "; 12 of 36 frames
/// written") when a signal has been received.
void throwIfInterrupted(const std::string& what = "");

/// Name of a signal for messages: "SIGINT", "SIGTERM", "SIGHUP" or "a signal".
const char* signalName(int signal);

/// For tests: forget a recorded signal.
void clearInterrupt();

class TemporaryFileRegistration {
 public:
  /// Lists `path` (no slot when all are taken or it is too long: the file is then only removed
  /// on the normal paths).
  explicit TemporaryFileRegistration(const std::string& path);
  ~TemporaryFileRegistration();
  TemporaryFileRegistration(const TemporaryFileRegistration&) = delete;
  TemporaryFileRegistration& operator=(const TemporaryFileRegistration&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace orbit::base
