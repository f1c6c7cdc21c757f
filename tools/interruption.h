#pragma once
// SIGINT and SIGTERM during a long render: the first one raises a flag that the renderer polls per
// tile, so the sequence stops within moments, finishes writing the frames already traced, removes its
// placeholders and says how far it got; a second one kills at once (the default action), which is
// still safe because every file is written under a temporary name and renamed when complete.

#include <atomic>

namespace hashire::tools {

class InterruptionGuard {
 public:
  InterruptionGuard();   // installs the handlers (one guard at a time)
  ~InterruptionGuard();  // restores the previous ones
  InterruptionGuard(const InterruptionGuard&) = delete;
  InterruptionGuard& operator=(const InterruptionGuard&) = delete;

  const std::atomic<bool>& flag() const;
  bool raised() const { return flag().load(); }
  int signal() const;              // the signal received, or 0
  const char* signalName() const;  // "SIGINT", "SIGTERM" or ""
  // The conventional exit code of a process stopped by signal(): 128 + its number.
  int exitCode() const { return 128 + signal(); }
};

}  // namespace hashire::tools
