#pragma once
// A sequence's progress on stdout: one line per frame, or one line rewritten in place on a terminal.

#include <string>

#include "sequence/render_sequence.h"

namespace hashire::tools {

class ProgressPrinter : public sequence::SequenceObserver {
 public:
  enum class Mode { kQuiet, kLines, kTerminal };
  // kTerminal when stdout is one, else kLines; kQuiet when `quiet`.
  static Mode modeFor(bool quiet);
  ProgressPrinter(Mode mode, std::string label) : mode_(mode), label_(std::move(label)) {}
  void frameTraced(const sequence::TracedFrame& frame) override;
  void finished() override;

 private:
  Mode mode_;
  std::string label_;  // e.g. "12.0 km/h" in a sweep
  bool printed_ = false;
};

}  // namespace hashire::tools
