#include "tools/progress_printer.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace hashire::tools {

ProgressPrinter::Mode ProgressPrinter::modeFor(bool quiet) { return quiet ? Mode::kQuiet : ::isatty(STDOUT_FILENO) ? Mode::kTerminal : Mode::kLines; }

void ProgressPrinter::frameTraced(const sequence::TracedFrame& f) {
  if (mode_ == Mode::kQuiet) return;
  const double eta = f.done > 0 ? f.elapsed / f.done * (f.count - f.done) : 0.0;
  const std::string prefix = label_.empty() ? "" : label_ + ": ";
  const double mrays = f.traceSeconds > 0.0 ? f.rays * 1e-6 / f.traceSeconds : 0.0;
  const std::string line =
      fmt::format("{}frame {} ({}/{})  {:.1f} s elapsed, ETA {:.0f} s, {:.1f} Mrays/s", prefix, f.frame, f.done, f.count, f.elapsed, eta, mrays);
  if (mode_ == Mode::kTerminal)
    fmt::print("\r{}\x1b[K", line);
  else
    fmt::print("{}\n", line);
  std::fflush(stdout);
  printed_ = true;
}

void ProgressPrinter::finished() {
  if (mode_ == Mode::kTerminal && printed_) fmt::print("\n");
}

}  // namespace hashire::tools
