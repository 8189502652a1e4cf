#include <csignal>

#include "app/cli.hpp"

int main(int argc, char** argv) {
  // A closed pipe (`orbit render -o - | head -c 1`) must be a write error with a message and
  // exit status 1, not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  return orbit::app::runCli(argc, argv);
}
