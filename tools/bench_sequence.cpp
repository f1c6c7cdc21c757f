#include "tools/bench_sequence.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "tools/model_loading.h"
#include "tools/sequence_render.h"

namespace hashire::tools {

namespace {
double processCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

int benchSequence(const SequenceBenchArgs& a) {
  namespace fs = std::filesystem;
  const motion::Script script = motion::loadScript(a.script);
  const motion::RunningModel running = loadRunningModel(kDefaultModelDir, script.settings.model);
  const motion::JumpingModel jumping = loadJumpingModel(kDefaultModelDir);
  const motion::Timeline timeline(script, running, jumping);
  const int frameCount = static_cast<int>(std::floor(timeline.duration() * script.settings.fps + 1e-9)) + 1;
  const fs::path folder = fs::temp_directory_path() / fmt::format("hashire-bench-{}", ::getpid());
  fs::create_directories(folder);

  SequenceJob job;
  job.timeline = &timeline;
  job.scriptPath = a.script;
  job.frames = parseFrameRange(a.frames, frameCount - 1);
  job.shutterDeg = a.shutterDeg;
  job.settings.threads = a.threads;  // the bench settings: 1280x720, 16 spp, 1 bounce
  job.settings.seed = script.settings.seed;
  job.settingsHash = "bench";
  job.progress = Progress::kQuiet;
  const std::vector<std::string> files = a.png ? std::vector<std::string>{(folder / "f.####.exr").string(), (folder / "f.####.png").string()}
                                               : std::vector<std::string>{(folder / "f.####.exr").string()};
  const render::EmbreeDevice device;
  SequenceReport traceOnly, full;
  double fullCpu = 0.0;  // every thread of the process over the writing pass (OpenEXR compresses on its own pool)
  traceOnly.tracingSeconds = traceOnly.seconds = full.seconds = 1e30;
  for (int r = 0; r < a.repeat; ++r) {
    job.patterns.clear();
    const SequenceReport t = renderSequence(device, job, nullptr);
    if (t.tracingSeconds < traceOnly.tracingSeconds) traceOnly.tracingSeconds = t.tracingSeconds;
    if (t.seconds < traceOnly.seconds) traceOnly.seconds = t.seconds;
    if (r == 0 || t.tracingCpuSeconds < traceOnly.tracingCpuSeconds) traceOnly.tracingCpuSeconds = t.tracingCpuSeconds;
    if (r == 0 || t.updateSeconds < traceOnly.updateSeconds) traceOnly.updateSeconds = t.updateSeconds;
    job.patterns = files;
    const double cpuBefore = processCpuSeconds();
    const SequenceReport f = renderSequence(device, job, nullptr);
    const double cpu = processCpuSeconds() - cpuBefore;
    if (r == 0 || cpu < fullCpu) fullCpu = cpu;
    if (f.seconds < full.seconds) full.seconds = f.seconds;
    if (r == 0 || f.writeCpuSeconds < full.writeCpuSeconds) full.writeCpuSeconds = f.writeCpuSeconds;
  }
  fs::remove_all(folder);

  const int n = job.frames.count();
  const double tracing = traceOnly.tracingSeconds / n, updating = traceOnly.seconds / n, written = full.seconds / n;
  const unsigned threads = a.threads > 0 ? static_cast<unsigned>(a.threads) : std::thread::hardware_concurrency();
  const double overheadNoFiles = updating / tracing - 1.0, overhead = written / tracing - 1.0;
  // The same in CPU time, which load from other processes barely moves: the work done outside
  // tracing over the work of tracing.
  const double tracingCpu = traceOnly.tracingCpuSeconds / n, updateWall = traceOnly.updateSeconds / n;
  const double writeCpu = fullCpu / n - tracingCpu;  // all the writing pass's CPU beyond tracing
  const double cpuOverhead = writeCpu / tracingCpu;
  if (a.json) {
    const nlohmann::ordered_json out = {{"script", a.script},           {"frames", a.frames},
                                        {"shutter_deg", a.shutterDeg},  {"png", a.png},
                                        {"threads", threads},           {"repeat", a.repeat},
                                        {"tracing_s_per_frame", tracing}, {"trace_only_wall_s_per_frame", updating},
                                        {"full_wall_s_per_frame", written}, {"overhead_without_files", overheadNoFiles},
                                        {"overhead", overhead},
                                        {"tracing_cpu_s_per_frame", tracingCpu}, {"update_s_per_frame", updateWall},
                                        {"write_cpu_s_per_frame", writeCpu}, {"cpu_overhead", cpuOverhead}};
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --sequence: {} frames {}, 1280x720, 16 spp, 1 bounce, shutter {}°, {} threads, best of {}\n", a.script, a.frames,
             a.shutterDeg, threads, a.repeat);
  fmt::print("  tracing (renderFrame) only          {:7.3f} s per frame\n", tracing);
  fmt::print("  + timeline, capsules, Embree update {:7.3f} s per frame  ({:+.1f} %)\n", updating, 100.0 * overheadNoFiles);
  fmt::print("  + writing {:<25} {:7.3f} s per frame  ({:+.1f} %)\n", a.png ? "EXR and PNG" : "EXR", written, 100.0 * overhead);
  fmt::print("  overhead outside tracing: {:.1f} % of the tracing time\n", 100.0 * overhead);
  fmt::print("  in CPU time (all threads): tracing {:.3f} s; the writing pass {:.3f} s more per frame: {:.1f} % of the tracing work\n",
             tracingCpu, writeCpu, 100.0 * cpuOverhead);
  return 0;
}

}  // namespace hashire::tools
