#pragma once
// The `orbit` command line: parses arguments (CLI11), dispatches to a subcommand, and applies
// the exit-status rule of DESIGN.md once: 0 success, 2 bad input, 1 runtime failure, with a
// one-line message on stderr for every failure.

namespace orbit::app {

int runCli(int argc, char** argv);

}  // namespace orbit::app
