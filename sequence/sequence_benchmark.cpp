#include "sequence/sequence_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "motion/timeline/timeline.h"
#include "renderer/embree_device.h"
#include "sequence/model_loading.h"
#include "sequence/render_sequence.h"

namespace hashire::sequence {

namespace {
// The middle value (the mean of the two middle ones for an even count).
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Means {
  double withFiles = 0.0, without = 0.0, tracingWithout = 0.0;
};

// The mean period after a frame with files and after one without, and the mean trace of the latter.
Means periodMeans(const SequenceReport& r) {
  Means m;
  int with = 0, without = 0;
  for (const auto& p : r.periods) {
    if (p.withFiles) {
      m.withFiles += p.seconds, ++with;
    } else {
      m.without += p.seconds, m.tracingWithout += p.tracing, ++without;
    }
  }
  m.withFiles /= with, m.without /= without, m.tracingWithout /= without;
  return m;
}

// One writing configuration over the repeats.
struct Variant {
  std::string codec;
  std::vector<double> overheads, steadyWith, steadyWithout, tracing, writerCpu;
};
}  // namespace

int benchSequence(const SequenceBenchArgs& a) {
  namespace fs = std::filesystem;
  const motion::Script script = motion::loadScript(a.script);
  const motion::RunningModel running = loadRunningModel(kDefaultModelDir, script.settings.model);
  const motion::JumpingModel jumping = loadJumpingModel(kDefaultModelDir);
  const motion::Timeline timeline(script, running, jumping);
  const int frameCount = static_cast<int>(std::floor(timeline.duration() * script.settings.fps + 1e-9)) + 1;

  SequenceJob job;
  job.timeline = &timeline;
  job.scriptPath = a.script;
  job.frames = parseFrameRange(a.frames, frameCount - 1);
  // Each pass needs a period after a frame with files and one after a frame without, whichever the
  // parity of its first frame.
  if (job.frames.count() < 4)
    throw UserError(SourceLocation{{}, 0, 0, "--frames"}, fmt::format("the bench compares neighbouring frames: give at least 4 (got '{}')", a.frames));
  job.shutterDeg = a.shutterDeg;
  job.settings.threads = a.threads;  // the bench settings: 1280x720, 16 spp, 1 bounce
  job.settings.seed = script.settings.seed;
  job.settingsHash = "bench";
  job.progress = Progress::kQuiet;
  std::vector<Variant> variants;
  for (const std::string& codec : a.exrCodecs.empty() ? std::vector<std::string>{job.output.exrCompression} : a.exrCodecs) {
    render::OutputOptions o;
    o.exrCompression = codec;
    render::validate(o);
    variants.emplace_back().codec = codec;
  }

  const fs::path folder = fs::temp_directory_path() / fmt::format("hashire-bench-{}", ::getpid());
  fs::create_directories(folder);
  job.patterns.push_back((folder / "f.####.exr").string());
  if (a.png) job.patterns.push_back((folder / "f.####.png").string());
  const render::EmbreeDevice device;
  for (int r = 0; r < a.repeat; ++r) {
    for (std::size_t k = 0; k < variants.size(); ++k) {
      // Rotated each repeat, so that a load drifting across a repeat lands on every variant in turn.
      Variant& v = variants[(k + static_cast<std::size_t>(r)) % variants.size()];
      job.output.exrCompression = v.codec;
      double overhead = 0.0, with = 0.0, without = 0.0, tracing = 0.0, cpu = 0.0;
      for (int parity = 0; parity < 2; ++parity) {
        job.benchFileParity = parity;
        const SequenceReport report = renderSequence(device, job, nullptr);
        const Means m = periodMeans(report);
        overhead += 0.5 * (m.withFiles / m.without - 1.0);
        with += 0.5 * m.withFiles, without += 0.5 * m.without, tracing += 0.5 * m.tracingWithout;
        int withFiles = 0;
        for (int f = job.frames.first; f <= job.frames.last; ++f) withFiles += f % 2 == parity;
        cpu += 0.5 * report.writeCpuSeconds / withFiles;
      }
      v.overheads.push_back(overhead), v.steadyWith.push_back(with), v.steadyWithout.push_back(without);
      v.tracing.push_back(tracing), v.writerCpu.push_back(cpu);
    }
  }
  fs::remove_all(folder);

  const unsigned threads = a.threads > 0 ? static_cast<unsigned>(a.threads) : std::thread::hardware_concurrency();
  if (a.json) {
    nlohmann::ordered_json out = {{"script", a.script}, {"frames", a.frames}, {"shutter_deg", a.shutterDeg}, {"png", a.png},
                                  {"threads", threads}, {"repeat", a.repeat}, {"writing", nlohmann::ordered_json::array()}};
    for (const Variant& v : variants)
      out["writing"].push_back({{"exr_compression", v.codec},
                                {"median_overhead", median(v.overheads)},
                                {"overhead_per_repeat", v.overheads},
                                {"median_tracing_s", median(v.tracing)},
                                {"median_frame_without_files_s", median(v.steadyWithout)},
                                {"median_frame_with_files_s", median(v.steadyWith)},
                                {"median_writer_cpu_s", median(v.writerCpu)}});
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --sequence: {} frames {}, 1280x720, 16 spp, 1 bounce, shutter {}°, {} threads, {} repeats\n", a.script, a.frames,
             a.shutterDeg, threads, a.repeat);
  fmt::print("  a frame in the steady state, after a frame with files against one without, medians over the repeats:\n");
  for (const Variant& v : variants) {
    const auto [lowest, highest] = std::minmax_element(v.overheads.begin(), v.overheads.end());
    const double tracing = median(v.tracing), without = median(v.steadyWithout);
    fmt::print("    {}{}: tracing {:.3f} s, frame without files {:.3f} s ({:+.1f} %: timeline, capsules, Embree update), with files {:.3f} s\n",
               v.codec, a.png ? " EXR and PNG" : " EXR", tracing, without, 100.0 * (without / tracing - 1.0),
               median(v.steadyWith));
    fmt::print("      overhead of writing: median {:+.1f} % (repeats from {:+.1f} to {:+.1f} %); the writer's own work {:.3f} CPU-s a frame\n",
               100.0 * median(v.overheads), 100.0 * *lowest, 100.0 * *highest, median(v.writerCpu));
  }
  return 0;
}

}  // namespace hashire::sequence
