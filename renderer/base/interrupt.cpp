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
char slotPath[kSlots][kSlotPath];
std::atomic<bool> slotUsed[kSlots];

std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler may only touch lock-free atomics");

extern "C" void onInterrupt(int sig) {
  int expected = 0;
  if (received.compare_exchange_strong(expected, sig)) return;  // the first: recorded, work stops soon
  for (int i = 0; i < kSlots; ++i)
    if (slotUsed[i].load()) ::unlink(slotPath[i]);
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
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

void throwIfInterrupted(const std::string& what) {
  if (const int sig = interruptSignal(); sig != 0)
    throw Interrupted(sig, std::string("interrupted by ") + signalName(sig) + what);
}

TemporaryFileRegistration::TemporaryFileRegistration(const std::string& path) {
  if (path.size() >= kSlotPath) return;
  // Claim a slot first, then fill it: a stale name the handler might catch in between belongs
  // to a temporary file that is already gone (names are never reused).
  for (int i = 0; i < kSlots && slot_ < 0; ++i) {
    bool expected = false;
    if (!slotUsed[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(slotPath[i], path.c_str(), path.size() + 1);
    slot_ = i;
  }
}

TemporaryFileRegistration::~TemporaryFileRegistration() {
  if (slot_ >= 0) slotUsed[slot_].store(false);
}

}  // namespace orbit::base
