#include "base/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <iterator>

#include "base/error.hpp"

namespace orbit::base {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

constexpr int kSlots = 64;
constexpr std::size_t kSlotPath = 4096;
// A slot is free, being written (claimed, its name not yet whole) or ready; the handler reads
// only ready ones, so it never unlinks half a name.
enum SlotState : int { kFree = 0, kWriting = 1, kReady = 2 };
char slotPath[kSlots][kSlotPath];
std::atomic<int> slotState[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the handler may only touch lock-free atomics");

std::atomic<int> received{0};

extern "C" void onInterrupt(int sig) {
  int expected = 0;
  if (received.compare_exchange_strong(expected, sig)) return;  // the first: recorded, work stops soon
  for (int i = 0; i < kSlots; ++i)
    if (slotState[i].load() == kReady) ::unlink(slotPath[i]);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void installInterruptHandlers() {
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  for (int sig : kSignals) ::sigaction(sig, &action, nullptr);
}

int interruptSignal() { return received.load(); }

void clearInterrupt() { received.store(0); }

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "a signal";
  }
}

void throwIfInterrupted(const std::string& what) {
  if (const int sig = interruptSignal(); sig != 0)
    throw Interrupted(sig, std::string("interrupted by ") + signalName(sig) + what);
}

TemporaryFileRegistration::TemporaryFileRegistration(const std::string& path) {
  if (path.size() >= kSlotPath) return;
  for (int i = 0; i < kSlots && slot_ < 0; ++i) {
    int expected = kFree;
    if (!slotState[i].compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(slotPath[i], path.c_str(), path.size() + 1);
    slotState[i].store(kReady);  // the name is whole before the handler may read it
    slot_ = i;
  }
}

TemporaryFileRegistration::~TemporaryFileRegistration() {
  if (slot_ >= 0) slotState[slot_].store(kFree);
}

}  // namespace orbit::base
