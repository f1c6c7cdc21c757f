#pragma once
// Renders frames of a script's timeline to image files: what `render` does for one script and
// `sweep` for each variant, sharing one Embree device. Per frame: the timeline's poses over the
// shutter become capsules, the one TraceableScene is updated and committed (never re-created), the
// frame is traced into the film of the frame written before it, and a background thread writes it
// (with its metadata and optional burn-in) while the next one traces.

#include <atomic>
#include <string>
#include <vector>

#include "motion/timeline/timeline.h"
#include "renderer/burn_in.h"
#include "renderer/embree_device.h"
#include "renderer/image_output.h"
#include "renderer/render_settings.h"
#include "sequence/frame_claim.h"
#include "sequence/frame_selection.h"

namespace hashire::sequence {

enum class Progress { kQuiet, kLines, kTerminal };

struct SequenceJob {
  const motion::Timeline* timeline = nullptr;
  std::string scriptPath;                 // stamped on every frame
  std::vector<std::string> patterns;      // each frame is written to every one (EXR and/or PNG)
  FrameRange frames;
  double shutterDeg = 180.0;
  render::RenderSettings settings;        // seed from the script; frame set per frame
  render::OutputOptions output;
  std::string settingsHash;               // of the resolved settings (tools/resolved_settings.h)
  ExistingFrames existing = ExistingFrames::kOverwrite;
  bool placeholders = false;
  const render::BurnIn* burnIn = nullptr;  // the latest command at the top of the frame, when given
  std::string label;                      // progress prefix, e.g. "12 km/h" in a sweep
  Progress progress = Progress::kLines;
  int benchFileParity = -1;   // bench only: files for the frames of this parity (0 even, 1 odd) alone; -1: all
};

struct SequenceReport {
  int rendered = 0, skipped = 0, stale = 0;  // stale: complete frames of other settings, rendered again
  int lastWritten = -1;                      // the highest frame written, -1 if none
  bool interrupted = false;
  double seconds = 0.0, tracingSeconds = 0.0;
  // For `bench --sequence`: the CPU time of the writer thread itself (burn-in, packing, OpenEXR's
  // compression, files).
  double writeCpuSeconds = 0.0;
  // Also for the bench, one per frame handed to the writer after the first: the time since the hand-off
  // before it, which holds this frame's update and trace with the previous frame's write beside them
  // (each hand-off waits for the write before it), that trace's own time, and whether that write
  // had files. The first frame's trace (no write beside it) and the last write (none beside it) fall
  // outside: what is left is the steady state of a long sequence.
  struct Period {
    double seconds = 0.0, tracing = 0.0;
    bool withFiles = false;
  };
  std::vector<Period> periods;
  double rays = 0.0;
};

// Throws UserError when a file cannot be written (after the frames before it are complete). Stops
// early, with `interrupted`, when `cancel` is raised: the frame being traced is dropped and the one
// being written is finished.
SequenceReport renderSequence(const render::EmbreeDevice& device, const SequenceJob& job, const std::atomic<bool>* cancel);

// The burn-in's lines for time t: the command in force as typed, and the state, speed and heading.
std::vector<std::string> burnInLines(const motion::Timeline& timeline, double t);

}  // namespace hashire::sequence
