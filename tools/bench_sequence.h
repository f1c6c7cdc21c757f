#pragma once
// `hashire bench --sequence SCRIPT`: the per-frame cost outside tracing (timeline, capsules, Embree
// update and commit, image writing) at the bench settings, in one process. Each repeat runs the same
// frames twice, interleaved so that load on the shared machine hits both alike: once tracing only
// (no files), once writing EXR (and PNG with --png) to a temporary folder. The overhead is the full
// pass's wall time over the trace-only pass's pure tracing time, minus one.

#include <string>

namespace hashire::tools {

struct SequenceBenchArgs {
  std::string script, frames = "100-109";
  int repeat = 3, threads = 0;
  bool png = false, json = false;
  double shutterDeg = 180.0;
};

int benchSequence(const SequenceBenchArgs& args);

}  // namespace hashire::tools
