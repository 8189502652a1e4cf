#pragma once
// The `orbit` command line: parses arguments (CLI11), dispatches to a subcommand, and applies
// the exit-status rule of docs/design.md once: 0 success, 2 bad input, 1 runtime failure, 128 +
// signal when SIGINT, SIGTERM or SIGHUP stopped the work, with a one-line message on stderr for
// every failure.

namespace orbit::cli {

/// The exit status follows base/error.hpp's exitStatusFor.
int runCli(int argc, char** argv);

}  // namespace orbit::cli
