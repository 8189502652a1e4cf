#pragma once
// The `orbit` command line: parses arguments (CLI11), dispatches to a subcommand, and applies
// the exit-status rule of DESIGN.md once: 0 success, 2 bad input, 1 runtime failure, 128 +
// signal when SIGINT, SIGTERM or SIGHUP stopped the work, with a one-line message on stderr for
// every failure.

#include <exception>

namespace orbit::cli {

int runCli(int argc, char** argv);

/// The exit status of a failure (base/error.hpp): 2 for InputError, 128 + signal for
/// Interrupted, 1 for everything else (devices, memory, I/O, InternalError).
int exitStatusFor(const std::exception& e);

}  // namespace orbit::cli
