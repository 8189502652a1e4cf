#include <csignal>

#include "app/cli.hpp"
#include "app/heap_tuning.hpp"

int main(int argc, char** argv) {
  // Before anything fills the heap (see heap_tuning.hpp): costs a few system calls, touches no
  // memory.
  orbit::app::tuneHeapForRendering();
  // A closed pipe (`orbit render -o - | head -c 1`) must be a write error with a message and
  // exit status 1, not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  return orbit::app::runCli(argc, argv);
}
