#include "sequence/render_sequence.h"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "sequence/frame_metadata.h"
#include "sequence/frame_pattern.h"
#include "sequence/frame_scene.h"

namespace hashire::sequence {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double cpuSeconds(clockid_t clock) {
  timespec t{};
  ::clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

double compassDegrees(double radians) {
  double degrees = std::fmod(radians * 180.0 / std::numbers::pi, 360.0);
  if (degrees < 0.0) degrees += 360.0;
  return degrees >= 360.0 ? 0.0 : degrees;
}

namespace {

// What runner r is doing at t, as the metadata and the burn-in name it.
struct RunnerNow {
  motion::MotionState state;
  std::string command;  // the command in force, as typed
};
RunnerNow runnerNow(const motion::Timeline& r, double t) {
  const motion::MotionState s = r.stateAt(t);
  const auto& events = r.script().events;
  return {s, s.event >= 0 ? events[static_cast<std::size_t>(s.event)].input : ""};
}

render::ImageMetadata frameMetadata(const SequenceJob& job, const render::RenderSettings& settings, const SceneDescription& scene,
                                    const render::OrthographicCamera& camera, int f, double t) {
  render::ImageMetadata meta = describeRender(settings, scene, camera, job.scriptPath);
  meta.strings.push_back({kSettingsHashAttribute, job.settingsHash});
  meta.ints.push_back({"hashire:frame_number", f});
  meta.floats.push_back({"hashire:shutter_deg", static_cast<float>(job.shutterDeg)});
  meta.floats.push_back({"hashire:time_s", static_cast<float>(t)});
  const bool race = job.runners.size() > 1 || !job.runners.front().script().runner.empty();
  for (const auto& r : job.runners) {
    const RunnerNow now = runnerNow(r, t);
    // One runner's are hashire:state…; a race's hashire:runner:NAME:state… for each.
    const std::string prefix = race ? "hashire:runner:" + r.script().runner + ":" : "hashire:";
    meta.strings.push_back({prefix + "state", motion::englishName(now.state.state)});
    meta.strings.push_back({prefix + "command", now.command});
    meta.floats.push_back({prefix + "speed_kmh", static_cast<float>(now.state.speedKmh)});
    meta.floats.push_back({prefix + "heading_deg", static_cast<float>(compassDegrees(now.state.heading))});
  }
  return meta;
}

// A traced frame waiting to be written, with everything its files need.
struct PendingWrite {
  int frame = 0;
  std::vector<std::string> paths;
  render::Film film;
  render::ImageMetadata metadata;
  std::vector<std::string> burnIn;  // lines; empty: none
  Placeholder claim;                // released once the files are in place
};

}  // namespace

namespace {
// The heading as the burn-in prints it, whole degrees: 359.6° is 0°, never 360°.
double shownDegrees(double radians) { return std::fmod(std::round(compassDegrees(radians)), 360.0); }
}  // namespace

std::vector<std::string> burnInLines(std::span<const motion::Timeline> runners, double t) {
  if (runners.size() == 1 && runners.front().script().runner.empty()) {
    const RunnerNow now = runnerNow(runners.front(), t);
    return {fmt::format("コマンド: {}", now.command),
            fmt::format("{}  {:.1f} km/h  方位 {:.0f}°", motion::japaneseName(now.state.state), now.state.speedKmh, shownDegrees(now.state.heading))};
  }
  // A line a runner, as many as leave most of the frame to the picture (four lines are a third of
  // its height); a crowd's rest is counted.
  constexpr std::size_t kMostLines = 4;
  std::vector<std::string> lines;
  for (const auto& r : runners) {
    if (lines.size() == kMostLines - 1 && runners.size() > kMostLines) {
      lines.push_back(fmt::format("… and {} more runners", runners.size() - lines.size()));
      break;
    }
    const RunnerNow now = runnerNow(r, t);
    lines.push_back(fmt::format("{}  {}  {:.1f} km/h  方位 {:.0f}°  {}", r.script().runner, motion::japaneseName(now.state.state), now.state.speedKmh,
                                shownDegrees(now.state.heading), now.command));
  }
  return lines;
}

SequenceJob filmJob(const LoadedScript& script, std::vector<std::string> patterns, FrameRange frames, const FilmLook& look, ExistingFrames existing,
                    const render::BurnIn* burnIn) {
  SequenceJob job;
  job.runners = script.race.runners();
  job.scriptPath = script.path;
  job.patterns = std::move(patterns);
  job.frames = frames;
  job.shutterDeg = look.shutterDeg;
  job.settings = look.render;
  job.settings.seed = script.script().settings.seed;
  job.output = look.output;
  job.existing = existing;
  job.burnIn = burnIn;
  job.settingsJson = toJson(resolveSettings(script, look));  // the seed is the script's, in its settings
  job.settingsHash = settingsHash(job.settingsJson);
  return job;
}

void writeSidecar(const SequenceJob& job) { writeFileAtomically(sequenceSidecar(job.patterns.front(), ".settings.json"), job.settingsJson); }

SequenceReport renderSequence(const render::EmbreeDevice& device, const SequenceJob& job, const std::atomic<bool>* cancel,
                              SequenceObserver* observer) {
  SequenceObserver silent;
  SequenceObserver& watch = observer ? *observer : silent;
  const std::span<const motion::Timeline> runners = job.runners;
  const double fps = runners.front().script().settings.fps;
  const double shutterSeconds = job.shutterDeg / 360.0 / fps;
  SequenceReport report;
  // The writer runs beside the tracing threads (below), so it compresses on its own thread. EXR needs
  // no image library; a display format loads it at the first write, beside the next frame's tracing.
  render::encodeImagesOnTheWritingThread();
  const auto start = Clock::now();
  render::RenderSettings settings = job.settings;
  // A race's camera keeps its runners below the burn-in's box.
  const double burnInRows = job.burnIn ? job.burnIn->boxHeight(job.settings.height, static_cast<int>(burnInLines(runners, 0.0).size())) : 0.0;
  const FrameCamera camera(runners, static_cast<double>(job.settings.width) / job.settings.height, burnInRows / job.settings.height);
  std::vector<SceneDescription> instants = shutterScenes(runners, camera, job.frames.first / fps, shutterSeconds);
  render::TraceableScene traceable(device, instants);
  // Frame f is written while frame f+1 traces: writing is single-threaded and would leave a core
  // idle. At most one write is in flight; its errors surface when the next frame has traced, or
  // after the loop. The two films take turns, the one just written becoming the next one traced
  // into, so no frame allocates (and page-faults in) a film of its own.
  std::optional<PendingWrite> pending;  // the frame being written; untouched until `writing` is done
  std::future<void> writing;
  render::Film spare;
  auto write = [&job, &report, &pending, &watch] {
    const double writeCpuBefore = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
    if (!pending->burnIn.empty()) job.burnIn->draw(pending->film, pending->burnIn);
    for (const auto& path : pending->paths) render::writeImage(pending->film, path, job.output, pending->metadata);
    report.lastWritten = pending->frame;
    ++report.rendered;
    watch.frameWritten(pending->frame, cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - writeCpuBefore);
  };
  double lastHandOff = -1.0;
  int done = 0;
  for (int f = job.frames.first; f <= job.frames.last; ++f, ++done) {
    if (cancel && cancel->load()) break;
    std::vector<std::string> paths;
    if (watch.writesFiles(f))
      for (const auto& p : job.patterns) paths.push_back(expandFramePattern(p, f));
    bool stale = false;
    if (!paths.empty() && frameIsDone(paths, job.existing, job.settingsHash, stale)) {
      ++report.skipped;
      continue;
    }
    report.stale += stale ? 1 : 0;
    Placeholder placeholder;
    if (job.placeholders && !paths.empty() && !placeholder.claim(paths.front()) && job.existing == ExistingFrames::kKeep) {
      ++report.skipped;  // another process claimed it between the check and now
      continue;
    }
    const double t = f / fps;
    instants = shutterScenes(runners, camera, t, shutterSeconds);
    traceable.update(instants);
    settings.frame = static_cast<std::uint32_t>(f);
    const SceneDescription& scene = instants[instants.size() / 2];
    render::FrameResult result = render::renderFrame(traceable, scene, settings, cancel, std::move(spare));
    if (writing.valid()) writing.get();
    const bool wroteFiles = pending && !pending->paths.empty();
    if (pending) {
      spare = std::move(pending->film);
      pending.reset();
    }
    if (result.cancelled) break;  // the placeholder goes with it
    report.tracingSeconds += result.seconds;
    report.rays += static_cast<double>(result.rays.total());
    const double handOff = secondsSince(start);
    TracedFrame traced;
    traced.frame = f, traced.done = done + 1, traced.count = job.frames.count(), traced.elapsed = handOff;
    traced.traceSeconds = result.seconds, traced.rays = static_cast<double>(result.rays.total());
    traced.sincePreviousHandOff = lastHandOff >= 0.0 ? handOff - lastHandOff : -1.0;
    traced.previousWroteFiles = wroteFiles;
    lastHandOff = handOff;
    pending.emplace(PendingWrite{f, std::move(paths), std::move(result.film), frameMetadata(job, settings, scene, result.camera, f, t),
                                 job.burnIn ? burnInLines(runners, t) : std::vector<std::string>{}, std::move(placeholder)});
    writing = std::async(std::launch::async, write);
    watch.frameTraced(traced);
  }
  if (writing.valid()) writing.get();  // the last frame, or the one in flight when interrupted
  report.interrupted = cancel && cancel->load();
  report.seconds = secondsSince(start);
  watch.finished();
  return report;
}

}  // namespace hashire::sequence
