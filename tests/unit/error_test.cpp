// The error policy (base/error.hpp): which failure gets which exit status, and
// what the first SIGINT does inside the process (base/interrupt.hpp): it is recorded, the work
// asks for it, and the output writer removes its temporary file instead of renaming it.

#include <gtest/gtest.h>

#include <csignal>
#include <stdexcept>
#include <string>

#include "base/error.hpp"
#include "base/interrupt.hpp"
#include "base/output_file.hpp"
#include "image_testing.hpp"

namespace error_test {

using orbit::exitStatusFor;
using namespace orbit::testing::images;

TEST(ExitStatus, BadInputIsTwoInterruptionIs128PlusTheSignalEverythingElseOne) {
  EXPECT_EQ(exitStatusFor(orbit::InputError("bad --size")), 2);
  EXPECT_EQ(exitStatusFor(orbit::Interrupted(SIGINT, "interrupted")), 130);
  EXPECT_EQ(exitStatusFor(orbit::Interrupted(SIGTERM, "interrupted")), 143);
  EXPECT_EQ(exitStatusFor(orbit::Interrupted(SIGHUP, "interrupted")), 129);
  // A broken invariant inside the program is not the user's input (issue 12).
  EXPECT_EQ(exitStatusFor(orbit::InternalError("a frame needs 3 object transforms, got 2")), 1);
  EXPECT_EQ(exitStatusFor(std::runtime_error("cannot write x.png: No space left on device")), 1);
  EXPECT_EQ(exitStatusFor(std::invalid_argument("stoul")), 1);  // only InputError is bad input
  EXPECT_EQ(std::string(orbit::InternalError("x").what()), "internal error: x");
}

TEST(Interrupt, TheFirstSignalIsRecordedAndNothingIsRenamedAfterIt) {
  TempDir dir;
  writeBytes(dir.file("frame.png"), bytesOf("the whole previous frame"));
  struct Restore {  // whatever assertion ends the test: the default handlers, nothing recorded
    ~Restore() {
      orbit::base::clearInterrupt();
      for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
    }
  } restore;
  orbit::base::installInterruptHandlers();
  ASSERT_EQ(orbit::base::interruptSignal(), 0);
  EXPECT_NO_THROW(orbit::base::throwIfInterrupted());
  std::raise(SIGINT);  // the process goes on: the handler only records it
  EXPECT_EQ(orbit::base::interruptSignal(), SIGINT);
  try {
    orbit::base::throwIfInterrupted("; 3 of 10 frames written");
    ADD_FAILURE() << "no Interrupted";
  } catch (const orbit::Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
    EXPECT_EQ(std::string(e.what()), "interrupted by SIGINT; 3 of 10 frames written");
  }
  EXPECT_THROW(base::writeOutput(dir.file("frame.png"), bytesOf("new")), orbit::Interrupted);
  EXPECT_EQ(readBytes(dir.file("frame.png")), bytesOf("the whole previous frame"));
  EXPECT_EQ(listDir(dir.path()), std::vector<std::string>{"frame.png"}) << "the temporary file was left";
  orbit::base::clearInterrupt();
  base::writeOutput(dir.file("frame.png"), bytesOf("new"));
  EXPECT_EQ(readBytes(dir.file("frame.png")), bytesOf("new"));
}

}  // namespace error_test
