#include "tools/interruption.h"

#include <csignal>
#include <stdexcept>

#include "base/check.h"

namespace hashire::tools {

namespace {

// Process-wide, as signal dispositions are. Lock-free atomics are async-signal-safe.
std::atomic<bool> gRaised{false};
std::atomic<int> gSignal{0};
std::atomic<bool> gInstalled{false};
struct sigaction gPreviousInt {
}, gPreviousTerm{};

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void onSignal(int number) {
  if (gRaised.load()) {
    // Second signal: the user means it. Default action, re-raised.
    std::signal(number, SIG_DFL);
    std::raise(number);
    return;
  }
  gSignal.store(number);  // before the flag, so that whoever sees the flag sees the signal
  gRaised.store(true);
}

}  // namespace

InterruptionGuard::InterruptionGuard() {
  HASHIRE_CHECK(!gInstalled.exchange(true), "InterruptionGuard: one at a time");
  gRaised = false;
  gSignal = 0;
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write interrupted by the signal resumes instead of failing
  sigaction(SIGINT, &action, &gPreviousInt);
  sigaction(SIGTERM, &action, &gPreviousTerm);
}

InterruptionGuard::~InterruptionGuard() {
  sigaction(SIGINT, &gPreviousInt, nullptr);
  sigaction(SIGTERM, &gPreviousTerm, nullptr);
  gInstalled = false;
}

const std::atomic<bool>& InterruptionGuard::flag() const { return gRaised; }
int InterruptionGuard::signal() const { return gSignal.load(); }
const char* InterruptionGuard::signalName() const {
  switch (gSignal.load()) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    default: return "";
  }
}

}  // namespace hashire::tools
