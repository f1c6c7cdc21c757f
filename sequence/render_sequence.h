#pragma once
// Renders frames of a script's timeline to image files: what `render` does for one script and
// `sweep` for each variant, sharing one Embree device. Per frame: the timeline's poses over the
// shutter become capsules, the one TraceableScene is updated and committed (never re-created), the
// frame is traced into the film of the frame written before it, and a background thread writes it
// (with its metadata and optional burn-in) while the next one traces. What happens is reported to an
// observer (progress for a terminal, the benchmark's timings, live frames), so the job itself holds
// only what decides the film.

#include <atomic>
#include <span>
#include <string>
#include <vector>

#include "motion/timeline/timeline.h"
#include "renderer/burn_in.h"
#include "renderer/embree_device.h"
#include "renderer/image_output.h"
#include "renderer/render_settings.h"
#include "sequence/frame_claim.h"
#include "sequence/frame_selection.h"
#include "sequence/loaded_script.h"
#include "sequence/resolved_settings.h"

namespace hashire::sequence {

// One frame traced and handed to the writer.
struct TracedFrame {
  int frame = 0;
  int done = 0, count = 0;  // frames done so far (skipped ones included) of the job's
  double elapsed = 0.0;     // seconds since the job began
  double traceSeconds = 0.0;
  double rays = 0.0;
  // Since the previous frame's hand-off (< 0 for the first): this frame's update and trace, with the
  // previous frame's write beside them; and whether that write had files.
  double sincePreviousHandOff = -1.0;
  bool previousWroteFiles = false;
};

// Told what a sequence does as it does it. Every call but frameWritten comes from the frame loop's
// thread; frameWritten comes from the writer's, one frame at a time.
class SequenceObserver {
 public:
  virtual ~SequenceObserver() = default;
  // Whether frame f's files are written (the benchmark writes every other frame's); default all.
  virtual bool writesFiles(int /*frame*/) const { return true; }
  virtual void frameTraced(const TracedFrame& /*frame*/) {}
  // Frame f's files are complete; writing them took `cpuSeconds` of the writer thread.
  virtual void frameWritten(int /*frame*/, double /*cpuSeconds*/) {}
  virtual void finished() {}
};

struct SequenceJob {
  std::span<const motion::Timeline> runners;  // one, or a race's (docs/races.md)
  std::string scriptPath;                     // stamped on every frame
  std::vector<std::string> patterns;          // each frame is written to every one (EXR and/or PNG)
  FrameRange frames;
  double shutterDeg = 180.0;
  render::RenderSettings settings;  // seed from the script; frame set per frame
  render::OutputOptions output;
  std::string settingsHash;  // of the resolved settings (sequence/resolved_settings.h)
  ExistingFrames existing = ExistingFrames::kOverwrite;
  bool placeholders = false;
  const render::BurnIn* burnIn = nullptr;  // the latest command at the top of the frame, when given
  std::string settingsJson;                // the resolved settings (written beside the frames by writeSidecar)
};

// A job for frames of a loaded script with a look: seeded from the script, stamped with the resolved
// settings' hash. The script must outlive the job.
SequenceJob filmJob(const LoadedScript& script, std::vector<std::string> patterns, FrameRange frames, const FilmLook& look, ExistingFrames existing,
                    const render::BurnIn* burnIn = nullptr);
// Writes the job's resolved settings beside its first pattern (run.####.exr → run.settings.json).
void writeSidecar(const SequenceJob& job);

struct SequenceReport {
  int rendered = 0, skipped = 0, stale = 0;  // stale: complete frames of other settings, rendered again
  int lastWritten = -1;                      // the highest frame written, -1 if none
  bool interrupted = false;
  double seconds = 0.0, tracingSeconds = 0.0;
  double rays = 0.0;
};

// Throws UserError when a file cannot be written (after the frames before it are complete). Stops
// early, with `interrupted`, when `cancel` is raised: the frame being traced is dropped and the one
// being written is finished.
SequenceReport renderSequence(const render::EmbreeDevice& device, const SequenceJob& job, const std::atomic<bool>* cancel,
                              SequenceObserver* observer = nullptr);

// The heading as the burn-in and the EXR metadata (hashire:heading_deg) both show it: degrees in
// [0, 360), counter-clockwise from the start direction seen from above.
double compassDegrees(double radians);

// The burn-in's lines for time t: the command in force as typed, and the state, speed and heading;
// in a race one line of them for each runner, by name.
std::vector<std::string> burnInLines(std::span<const motion::Timeline> runners, double t);
inline std::vector<std::string> burnInLines(const motion::Timeline& timeline, double t) { return burnInLines(std::span(&timeline, 1), t); }

}  // namespace hashire::sequence
