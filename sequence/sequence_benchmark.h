#pragma once
// `hashire bench --sequence SCRIPT`: the per-frame cost outside tracing (timeline, capsules, Embree
// update and commit, image writing) at the bench settings, in one process.
//
// What is measured is the steady state of a sequence: the time from one frame's hand-off to the
// writer to the next, which holds one frame's update and trace with the previous frame's write beside
// them (sequence/render_sequence.h). The last write, which nothing overlaps, is left out: at 6 frames it
// alone would add 1.5 % that a 145-frame render does not pay per frame.
//
// The shared machine's speed drifts by ±10 % over seconds to minutes, more than the effect, so the
// frames with and without files are compared within one pass, a frame apart: each pass writes the
// files of every other frame only, and the overhead is the mean period after a frame with files over
// the mean period after one without, minus one. Two passes, writing the even and then the odd frames,
// make one measurement, so that each frame is traced both ways and a difference between neighbouring
// frames' own costs cancels. Each repeat measures every EXR codec asked for; the median over the
// repeats is the result, and the spread shows how far one repeat can be trusted.

#include <string>
#include <vector>

namespace hashire::sequence {

struct SequenceBenchArgs {
  std::string script, frames = "100-109";
  int repeat = 3, threads = 0;
  bool png = false;
  double shutterDeg = 180.0;
  std::vector<std::string> exrCodecs;  // empty: the default codec (render::OutputOptions)
};

// One writing configuration, one value per repeat.
struct SequenceBenchVariant {
  std::string codec;
  // The overhead of writing (a period after a frame with files over one without, minus one); those
  // periods (s); the trace of a frame without files (s); the writer thread's CPU time per file (s).
  std::vector<double> overheads, steadyWith, steadyWithout, tracing, writerCpu;
};

struct SequenceBenchResult {
  unsigned threads = 0;
  std::vector<SequenceBenchVariant> variants;
};

// Throws UserError for a bad script, frame range (fewer than 4 frames) or codec.
SequenceBenchResult benchSequence(const SequenceBenchArgs& args);

// The middle value (the mean of the two middle ones for an even count).
double median(std::vector<double> values);

}  // namespace hashire::sequence
