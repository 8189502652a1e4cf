#include <csignal>

#include "base/interrupt.hpp"
#include "cli/cli.hpp"
#include "render/heap_tuning.hpp"

int main(int argc, char** argv) {
  // Before anything fills the heap (see heap_tuning.hpp): costs a few system calls, touches no
  // memory.
  orbit::render::tuneHeapForRendering();
  // A closed pipe (`orbit render -o - | head -c 1`) must be a write error with a message and
  // exit status 1, not a silent death by SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  // Likewise a file-size limit (`ulimit -f`) must make the write fail with EFBIG, reported like a
  // full disk, instead of killing the process halfway through a file.
  std::signal(SIGXFSZ, SIG_IGN);
  // SIGINT, SIGTERM and SIGHUP stop the work at the next frame boundary (base/interrupt.hpp).
  orbit::base::installInterruptHandlers();
  return orbit::cli::runCli(argc, argv);
}
