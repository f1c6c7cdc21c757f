#include "sequence/sequence_benchmark.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "base/user_error.h"
#include "renderer/embree_device.h"
#include "sequence/loaded_script.h"
#include "sequence/model_loading.h"
#include "sequence/render_sequence.h"

namespace hashire::sequence {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

// Writes the files of one parity's frames only, and keeps, for every frame handed to the writer after
// the first, the time since the hand-off before it (this frame's update and trace with the previous
// frame's write beside them), that trace's own time, and whether that write had files. The first
// frame's trace (no write beside it) and the last write (none beside it) fall outside: what is left
// is the steady state of a long sequence.
class ParityBench : public SequenceObserver {
 public:
  explicit ParityBench(int parity) : parity_(parity) {}
  bool writesFiles(int frame) const override { return frame % 2 == parity_; }
  void frameTraced(const TracedFrame& f) override {
    if (f.sincePreviousHandOff < 0.0) return;
    (f.previousWroteFiles ? with_ : without_) += f.sincePreviousHandOff;
    (f.previousWroteFiles ? withCount_ : withoutCount_) += 1;
    if (!f.previousWroteFiles) tracingWithout_ += f.traceSeconds;
  }
  void frameWritten(int frame, double cpuSeconds) override {
    if (writesFiles(frame)) writerCpu_ += cpuSeconds, ++written_;
  }
  double meanWith() const { return with_ / withCount_; }
  double meanWithout() const { return without_ / withoutCount_; }
  double meanTracingWithout() const { return tracingWithout_ / withoutCount_; }
  double writerCpuPerFrame() const { return writerCpu_ / written_; }

 private:
  int parity_;
  double with_ = 0.0, without_ = 0.0, tracingWithout_ = 0.0, writerCpu_ = 0.0;
  int withCount_ = 0, withoutCount_ = 0, written_ = 0;
};

}  // namespace

SequenceBenchResult benchSequence(const SequenceBenchArgs& a) {
  namespace fs = std::filesystem;
  const LoadedScript loaded = loadScript(a.script, kDefaultModelDir);
  SequenceJob job;
  job.runners = loaded.race.runners();
  job.scriptPath = a.script;
  job.frames = parseFrameRange(a.frames, loaded.race.frameCount() - 1);
  // Each pass needs a period after a frame with files and one after a frame without, whichever the
  // parity of its first frame.
  if (job.frames.count() < 4)
    throw UserError(SourceLocation{{}, 0, 0, "--frames"},
                    fmt::format("the bench compares neighbouring frames: give at least 4 (got '{}')", a.frames));
  job.shutterDeg = a.shutterDeg;
  job.settings.threads = a.threads;  // the bench settings: 1280x720, 16 spp, 1 bounce
  job.settings.seed = loaded.script().settings.seed;
  job.settingsHash = "bench";
  SequenceBenchResult result;
  result.threads = a.threads > 0 ? static_cast<unsigned>(a.threads) : std::thread::hardware_concurrency();
  std::vector<SequenceBenchVariant>& variants = result.variants;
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
      SequenceBenchVariant& v = variants[(k + static_cast<std::size_t>(r)) % variants.size()];
      job.output.exrCompression = v.codec;
      double overhead = 0.0, with = 0.0, without = 0.0, tracing = 0.0, cpu = 0.0;
      for (int parity = 0; parity < 2; ++parity) {
        ParityBench bench(parity);
        renderSequence(device, job, nullptr, &bench);
        overhead += 0.5 * (bench.meanWith() / bench.meanWithout() - 1.0);
        with += 0.5 * bench.meanWith(), without += 0.5 * bench.meanWithout(), tracing += 0.5 * bench.meanTracingWithout();
        cpu += 0.5 * bench.writerCpuPerFrame();
      }
      v.overheads.push_back(overhead), v.steadyWith.push_back(with), v.steadyWithout.push_back(without);
      v.tracing.push_back(tracing), v.writerCpu.push_back(cpu);
    }
  }
  fs::remove_all(folder);

  return result;
}

}  // namespace hashire::sequence
