#include "tools/bench_sequence.h"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "tools/model_loading.h"
#include "tools/sequence_render.h"

namespace hashire::tools {

namespace {
// The middle value (the mean of the two middle ones for an even count).
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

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
  // Load from other processes moves both passes by several per cent between runs; a pass and its
  // neighbour share most of it, so each repeat's own ratio is kept too, and their median reported.
  // The order alternates, so that a drifting load favours neither pass.
  std::vector<double> pairOverheads, pairCpuOverheads;
  for (int r = 0; r < a.repeat; ++r) {
    SequenceReport t, f;
    double cpu = 0.0;
    auto tracePass = [&] {
      job.patterns.clear();
      t = renderSequence(device, job, nullptr);
    };
    auto writePass = [&] {
      job.patterns = files;
      const double cpuBefore = processCpuSeconds();
      f = renderSequence(device, job, nullptr);
      cpu = processCpuSeconds() - cpuBefore;
    };
    if (r % 2 == 0) {
      tracePass();
      writePass();
    } else {
      writePass();
      tracePass();
    }
    pairOverheads.push_back(f.seconds / t.tracingSeconds - 1.0);
    pairCpuOverheads.push_back((cpu - t.tracingCpuSeconds) / t.tracingCpuSeconds);
    if (t.tracingSeconds < traceOnly.tracingSeconds) traceOnly.tracingSeconds = t.tracingSeconds;
    if (t.seconds < traceOnly.seconds) traceOnly.seconds = t.seconds;
    if (r == 0 || t.tracingCpuSeconds < traceOnly.tracingCpuSeconds) traceOnly.tracingCpuSeconds = t.tracingCpuSeconds;
    if (r == 0 || t.updateSeconds < traceOnly.updateSeconds) traceOnly.updateSeconds = t.updateSeconds;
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
  const double medianOverhead = median(pairOverheads), medianCpuOverhead = median(pairCpuOverheads);
  const auto [lowest, highest] = std::minmax_element(pairOverheads.begin(), pairOverheads.end());
  if (a.json) {
    const nlohmann::ordered_json out = {{"script", a.script},           {"frames", a.frames},
                                        {"shutter_deg", a.shutterDeg},  {"png", a.png},
                                        {"threads", threads},           {"repeat", a.repeat},
                                        {"tracing_s_per_frame", tracing}, {"trace_only_wall_s_per_frame", updating},
                                        {"full_wall_s_per_frame", written}, {"overhead_without_files", overheadNoFiles},
                                        {"overhead", overhead},
                                        {"tracing_cpu_s_per_frame", tracingCpu}, {"update_s_per_frame", updateWall},
                                        {"write_cpu_s_per_frame", writeCpu}, {"cpu_overhead", cpuOverhead},
                                        {"writer_thread_cpu_s_per_frame", full.writeCpuSeconds / n},
                                        {"pair_overheads", pairOverheads}, {"median_pair_overhead", medianOverhead},
                                        {"median_pair_cpu_overhead", medianCpuOverhead}};
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --sequence: {} frames {}, 1280x720, 16 spp, 1 bounce, shutter {}°, {} threads, best of {}\n", a.script, a.frames,
             a.shutterDeg, threads, a.repeat);
  fmt::print("  tracing (renderFrame) only          {:7.3f} s per frame\n", tracing);
  fmt::print("  + timeline, capsules, Embree update {:7.3f} s per frame  ({:+.1f} %)\n", updating, 100.0 * overheadNoFiles);
  fmt::print("  + writing {:<25} {:7.3f} s per frame  ({:+.1f} %)\n", a.png ? "EXR and PNG" : "EXR", written, 100.0 * overhead);
  fmt::print("  overhead outside tracing: {:.1f} % of the tracing time (best of each pass)\n", 100.0 * overhead);
  fmt::print("  per repeat, against its neighbouring pass: median {:.1f} % (from {:.1f} to {:.1f} %), in CPU time {:.1f} %\n",
             100.0 * medianOverhead, 100.0 * *lowest, 100.0 * *highest, 100.0 * medianCpuOverhead);
  fmt::print("  in CPU time (all threads): tracing {:.3f} s; the writing pass {:.3f} s more per frame: {:.1f} % of the tracing work\n",
             tracingCpu, writeCpu, 100.0 * cpuOverhead);
  fmt::print("  the writer thread itself (burn-in, packing, encoding, files): {:.3f} CPU-s per frame\n", full.writeCpuSeconds / n);
  return 0;
}

}  // namespace hashire::tools
