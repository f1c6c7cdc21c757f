// hashire bench: the reference frame against the Embree floor, in one process (see BENCHMARKS.md).
// Each configuration is run `--repeat` times, interleaved so that load from the shared machine hits
// them alike, and the best time of each is kept.

#include <algorithm>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "geometry/scene_json.h"
#include "renderer/bare_trace.h"
#include "renderer/embree_device.h"
#include "renderer/packet/packet_scene.h"
#include "renderer/quality_benchmark.h"
#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "sequence/race_benchmark.h"
#include "sequence/sequence_benchmark.h"
#include "sequence/timeline_benchmark.h"
#include "tools/subcommands.h"

namespace hashire::tools {

using namespace hashire::sequence;

namespace {

struct Args {
  std::string scene = HASHIRE_SOURCE_DIR "/scenes/bench/pose.json";
  bool json = false;
  int repeat = 3;
  int threads = 0;
  SequenceBenchArgs sequence;
  TimelineBenchArgs timeline;
  RaceBenchArgs race{.counts = {}};
  bool quality = false;
  render::QualityBenchArgs qualityArgs;
};

struct Measurement {
  std::string name;
  double seconds = 1e30;
  render::RayCounts rays;
  double mrays() const { return render::millions(rays.total()) / seconds; }
};

// bench --sequence: the writing overhead per codec, as text or one JSON object.
int printSequenceBench(const SequenceBenchArgs& a, bool json) {
  const SequenceBenchResult result = benchSequence(a);
  if (json) {
    nlohmann::ordered_json out = {{"script", a.script},
                                  {"frames", a.frames},
                                  {"shutter_deg", a.shutterDeg},
                                  {"png", a.png},
                                  {"threads", result.threads},
                                  {"repeat", a.repeat},
                                  {"writing", nlohmann::ordered_json::array()}};
    for (const SequenceBenchVariant& v : result.variants)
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
  fmt::print("bench --sequence: {} frames {}, 1280x720, 16 spp, 1 bounce, shutter {}°, {} threads, {} repeats\n", a.script, a.frames, a.shutterDeg,
             result.threads, a.repeat);
  fmt::print("  a frame in the steady state, after a frame with files against one without, medians over the repeats:\n");
  for (const SequenceBenchVariant& v : result.variants) {
    const auto [lowest, highest] = std::minmax_element(v.overheads.begin(), v.overheads.end());
    const double tracing = median(v.tracing), without = median(v.steadyWithout);
    fmt::print("    {}{}: tracing {:.3f} s, frame without files {:.3f} s ({:+.1f} %: timeline, capsules, Embree update), with files {:.3f} s\n",
               v.codec, a.png ? " EXR and PNG" : " EXR", tracing, without, 100.0 * (without / tracing - 1.0), median(v.steadyWith));
    fmt::print("      overhead of writing: median {:+.1f} % (repeats from {:+.1f} to {:+.1f} %); the writer's own work {:.3f} CPU-s a frame\n",
               100.0 * median(v.overheads), 100.0 * *lowest, 100.0 * *highest, median(v.writerCpu));
  }
  return 0;
}

// bench --timeline: a command late in a long session, built from the start and resumed.
int printTimelineBench(const TimelineBenchArgs& a, bool json) {
  const TimelineBenchResult r = benchTimeline(a);
  if (json) {
    const nlohmann::ordered_json out = {
        {"script", a.script},          {"command", a.command},   {"at_s", r.at},      {"duration_s", r.duration}, {"resumed_from_s", r.resumedFrom},
        {"from_start_s", r.fromStart}, {"resumed_s", r.resumed}, {"repeat", a.repeat}};
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --timeline: {} with {} at {} s (a timeline of {:.1f} s), best of {}\n", a.script, a.command, r.at, r.duration, a.repeat);
  fmt::print("  from the start {:.4f} s; resumed from {:.0f} s {:.4f} s ({:.1f} times faster)\n", r.fromStart, r.resumedFrom, r.resumed,
             r.fromStart / r.resumed);
  return 0;
}

// bench --race: a frame's cost against the number of runners in it.
int printRaceBench(const RaceBenchArgs& a, bool json) {
  const std::vector<RaceBenchRow> rows = benchRace(a);
  const unsigned threads = a.threads > 0 ? static_cast<unsigned>(a.threads) : std::thread::hardware_concurrency();
  if (json) {
    nlohmann::ordered_json out = {{"width", 1280}, {"height", 720}, {"spp", 16}, {"bounces", 1}, {"threads", threads}, {"repeat", a.repeat}};
    for (const auto& r : rows)
      out["runs"].push_back({{"runners", r.runners},
                             {"describe_s", r.describeSeconds},
                             {"update_s", r.updateSeconds},
                             {"trace_s", r.traceSeconds},
                             {"rays", r.rays.total()},
                             {"body_pixels", r.coverage},
                             {"embree_bytes", r.embreeBytes}});
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --race: crowds in lanes 8 abreast through one fixed view, 1280x720, 16 spp, 1 bounce, {} threads, best of {}\n", threads,
             a.repeat);
  fmt::print("  {:>7} {:>10} {:>9} {:>8} {:>9} {:>11} {:>10} {:>10}\n", "runners", "describe", "update", "trace", "M rays", "body pixels", "Embree",
             "trace/1st");
  for (const auto& r : rows)
    fmt::print("  {:>7} {:>8.4f} s {:>7.4f} s {:>6.3f} s {:>9.2f} {:>10.1f} % {:>7.2f} MB {:>9.2f}x\n", r.runners, r.describeSeconds, r.updateSeconds,
               r.traceSeconds, render::millions(r.rays.total()), 100.0 * r.coverage, r.embreeBytes / 1e6, r.traceSeconds / rows.front().traceSeconds);
  return 0;
}

std::string secondsOrNot(const std::optional<double>& s) { return s ? fmt::format("{:.2f} s", *s) : std::string("not reached"); }

// bench --quality: time to a relative MSE, fixed against adaptive sampling (renderer/quality_benchmark.h).
int printQualityBench(const Args& args) {
  render::QualityBenchArgs q = args.qualityArgs;
  q.threads = args.threads, q.repeat = args.repeat;
  // Every setting is checked before the reference's minutes are spent.
  render::RenderSettings check;
  check.width = q.width, check.height = q.height, check.bounces = q.bounces;
  for (int spp : q.fixedSpp) {
    check.spp = spp;
    render::validate(check);
  }
  check.spp = std::max(q.referenceSpp, q.adaptiveSpp);
  render::validate(check);
  for (double t : q.thresholds) {
    check.noiseThreshold = t;
    render::validate(check);
  }
  const SceneDescription scene = loadScene(args.scene);
  const render::EmbreeDevice device;
  const render::TraceableScene traceable(device, scene);
  const render::QualityBenchResult r = render::benchQuality(traceable, scene, q);
  const unsigned threads = args.threads > 0 ? static_cast<unsigned>(args.threads) : std::thread::hardware_concurrency();
  if (args.json) {
    nlohmann::ordered_json out = {{"scene", args.scene},
                                  {"width", q.width},
                                  {"height", q.height},
                                  {"bounces", q.bounces},
                                  {"threads", threads},
                                  {"repeat", q.repeat},
                                  {"reference_spp", q.referenceSpp},
                                  {"reference_seconds", r.referenceSeconds},
                                  {"targets_rel_mse", q.targets},
                                  {"series", nlohmann::ordered_json::array()}};
    for (const auto& series : r.series) {
      nlohmann::ordered_json js = {
          {"name", series.name}, {"points", nlohmann::ordered_json::array()}, {"seconds_to_target", nlohmann::ordered_json::array()}};
      for (const auto& p : series.points)
        js["points"].push_back(
            {{"spp", p.spp}, {"noise_threshold", p.threshold}, {"seconds", p.seconds}, {"rel_mse", p.relMse}, {"mean_spp", p.meanSpp}});
      for (const auto& t : series.timeToTarget) js["seconds_to_target"].push_back(t ? nlohmann::ordered_json(*t) : nlohmann::ordered_json(nullptr));
      for (const auto& t : series.cpuTimeToTarget)
        js["cpu_seconds_to_target"].push_back(t ? nlohmann::ordered_json(*t) : nlohmann::ordered_json(nullptr));
      out["series"].push_back(js);
    }
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench --quality: {}\n  {}x{}, {} bounce, {} threads, best of {}; reference {} spp (seed 1): {:.1f} s\n", args.scene, q.width, q.height,
             q.bounces, threads, q.repeat, q.referenceSpp, r.referenceSeconds);
  for (const auto& series : r.series) {
    fmt::print("  {}:\n", series.name);
    for (const auto& p : series.points) {
      const std::string what = p.threshold > 0.0 ? fmt::format("threshold {:<5g} (max {} spp)", p.threshold, p.spp) : fmt::format("{:4} spp", p.spp);
      fmt::print("    {:<30} {:8.3f} s {:8.3f} CPU-s  relMSE {:.3e}  {:7.2f} samples/pixel\n", what, p.seconds, p.cpuSeconds, p.relMse, p.meanSpp);
    }
  }
  fmt::print("  time to reach a relMSE (interpolated log-log), wall / CPU:\n    {:<12}", "target");
  for (const auto& series : r.series) fmt::print(" {:>32}", series.name);
  fmt::print("\n");
  for (std::size_t t = 0; t < q.targets.size(); ++t) {
    fmt::print("    {:<12.1e}", q.targets[t]);
    for (const auto& series : r.series)
      fmt::print(" {:>32}", fmt::format("{} / {}", secondsOrNot(series.timeToTarget[t]), secondsOrNot(series.cpuTimeToTarget[t])));
    fmt::print("\n");
  }
  return 0;
}

int run(const Args& args) {
  if (!args.race.counts.empty()) {
    RaceBenchArgs r = args.race;
    r.repeat = args.repeat, r.threads = args.threads;
    return printRaceBench(r, args.json);
  }
  if (args.quality) return printQualityBench(args);
  if (!args.timeline.script.empty()) {
    TimelineBenchArgs t = args.timeline;
    t.repeat = args.repeat;
    return printTimelineBench(t, args.json);
  }
  if (!args.sequence.script.empty()) {
    SequenceBenchArgs s = args.sequence;
    s.repeat = args.repeat, s.threads = args.threads;
    return printSequenceBench(s, args.json);
  }
  const SceneDescription scene = loadScene(args.scene);
  render::RenderSettings settings;  // the bench settings: 1280x720, 16 spp, 1 bounce
  settings.threads = args.threads;
  settings.bounces = 1;
  const render::EmbreeDevice device;

  // What each shortcut buys: the ground as Embree geometry, the ground analytic, then box culling.
  const render::TraceableScene embreeGround(device, scene, {.analyticGround = false, .cullByBounds = false});
  const render::TraceableScene analyticGround(device, scene, {.analyticGround = true, .cullByBounds = false});
  const render::TraceableScene full(device, scene, {.analyticGround = true, .cullByBounds = true});
  // The floor is the bare one (hashed random numbers); beside it, the same with the renderer's
  // sampler, whose difference is the sampler's share.
  // The frame uses the widest packets the CPU runs; what packets buy is measured beside it.
  const bool avx2 = render::packetsSupported(render::Packets::kAvx2);
  std::vector<Measurement> m = {{"floor (hashed random numbers)", 1e30, {}},
                                {"floor, the renderer's sampler", 1e30, {}},
                                {avx2 ? "frame (AVX2 packets)" : "frame (SSE2 packets)", 1e30, {}},
                                {"frame, ground as Embree quad (no packets)", 1e30, {}},
                                {"frame, no box culling (no packets)", 1e30, {}},
                                {"frame, SSE2 packets", 1e30, {}},
                                {"frame, no packets", 1e30, {}}};
  struct Variant {
    const render::TraceableScene* scene;
    render::Packets packets;
  };
  const Variant variants[] = {{&full, render::Packets::kFastest},
                              {&embreeGround, render::Packets::kFastest},
                              {&analyticGround, render::Packets::kFastest},
                              {&full, render::Packets::kSse2},
                              {&full, render::Packets::kOff}};
  auto keep = [](Measurement& into, double seconds, const render::RayCounts& rays) {
    if (seconds < into.seconds) into.seconds = seconds, into.rays = rays;
  };
  for (int r = 0; r < args.repeat; ++r) {
    for (int f = 0; f < 2; ++f) {
      const auto floor = render::traceFloor(device, scene, settings, f == 0 ? render::FloorRandom::kHash : render::FloorRandom::kRendererSampler);
      keep(m[f], floor.seconds, floor.rays);
    }
    for (std::size_t v = 0; v < std::size(variants); ++v) {
      render::RenderSettings s = settings;
      s.packets = variants[v].packets;
      const auto frame = render::renderFrame(*variants[v].scene, scene, s);
      keep(m[2 + v], frame.seconds, frame.rays);
    }
  }
  const double ratio = m[2].seconds / m[0].seconds, samplerSeconds = m[1].seconds - m[0].seconds;
  const unsigned threads = args.threads > 0 ? static_cast<unsigned>(args.threads) : std::thread::hardware_concurrency();
  if (args.json) {
    nlohmann::json out = {{"scene", args.scene},   {"width", settings.width},         {"height", settings.height},
                          {"spp", settings.spp},   {"bounces", settings.bounces},     {"threads", threads},
                          {"repeat", args.repeat}, {"ratio_frame_over_floor", ratio}, {"sampler_seconds", samplerSeconds}};
    for (const auto& x : m)
      out["runs"].push_back({{"name", x.name},
                             {"seconds", x.seconds},
                             {"camera_rays", x.rays.camera},
                             {"shadow_rays", x.rays.shadow},
                             {"bounce_rays", x.rays.bounce},
                             {"mrays_per_s", x.mrays()}});
    fmt::print("{}\n", out.dump(1));
    return 0;
  }
  fmt::print("bench: {}\n  {}x{}, {} spp, {} bounce, {} threads, best of {}\n", args.scene, settings.width, settings.height, settings.spp,
             settings.bounces, threads, args.repeat);
  for (const auto& x : m)
    fmt::print("  {:<42} {:7.3f} s  {:6.2f} M rays (camera {:.2f}, shadow {:.2f}, bounce {:.2f})  {:6.1f} Mrays/s\n", x.name, x.seconds,
               render::millions(x.rays.total()), render::millions(x.rays.camera), render::millions(x.rays.shadow), render::millions(x.rays.bounce),
               x.mrays());
  fmt::print("  ratio frame/floor: {:.3f}; the renderer's sampler costs the floor {:+.3f} s\n", ratio, samplerSeconds);
  return 0;
}

}  // namespace

Runner addBench(CLI::App& app) {
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("bench", "time the reference frame against the bare Embree floor");
  cmd->add_option("--scene", args->scene, "geometry JSON to render")->capture_default_str();
  cmd->add_flag("--json", args->json, "print one JSON object instead of a table");
  cmd->add_option("--repeat", args->repeat, "runs of each configuration; the best is kept")->capture_default_str()->check(CLI::Range(1, 100));
  cmd->add_option("--threads", args->threads, "worker threads, 0 = all cores")->capture_default_str()->check(CLI::Range(0, 1024));
  cmd->add_option("--sequence", args->sequence.script, "instead: the per-frame overhead of rendering this script (sequence/sequence_benchmark.h)");
  cmd->add_option("--timeline", args->timeline.script,
                  "instead: a command entered after this script, its timeline built from the start and resumed (sequence/timeline_benchmark.h)");
  cmd->add_option("--race", args->race.counts, "instead: a frame of crowds of these many runners, e.g. 1,4,16,64 (sequence/race_benchmark.h)")
      ->delimiter(',');
  cmd->add_flag("--quality", args->quality,
                "instead: time to a relative MSE against a reference of many samples, fixed and adaptive sampling (renderer/quality_benchmark.h)");
  cmd->add_option("--width", args->qualityArgs.width, "with --quality: image width")->capture_default_str();
  cmd->add_option("--height", args->qualityArgs.height, "with --quality: image height")->capture_default_str();
  cmd->add_option("--reference-spp", args->qualityArgs.referenceSpp, "with --quality: the reference's samples per pixel")->capture_default_str();
  cmd->add_option("--fixed-spp", args->qualityArgs.fixedSpp, "with --quality: the fixed sample counts, in increasing order")->delimiter(',');
  cmd->add_option("--noise-thresholds", args->qualityArgs.thresholds, "with --quality: the adaptive thresholds, loosest first")->delimiter(',');
  cmd->add_option("--adaptive-spp", args->qualityArgs.adaptiveSpp, "with --quality: the most samples an adaptive pixel takes")->capture_default_str();
  cmd->add_option("--target-rel-mse", args->qualityArgs.targets, "with --quality: the relative MSEs to report the time to")->delimiter(',');
  cmd->add_option("--command", args->timeline.command, "with --timeline: the command")->capture_default_str();
  cmd->add_option("--at", args->timeline.at, "with --timeline: its time (s; default a second after the script's last command)");
  cmd->add_option("--models", args->timeline.modelsDir, "with --timeline: folder of fitted model files")->capture_default_str();
  cmd->add_option("--frames", args->sequence.frames, "with --sequence: the frames, A-B")->capture_default_str();
  cmd->add_option("--shutter", args->sequence.shutterDeg, "with --sequence: shutter angle in degrees")->capture_default_str();
  cmd->add_flag("--png", args->sequence.png, "with --sequence: write PNG beside EXR");
  cmd->add_option("--exr-compression", args->sequence.exrCodecs,
                  "with --sequence: the EXR codecs to compare, one writing pass each (default: the render default)")
      ->delimiter(',');
  return [cmd, args] { return cmd->parsed() ? run(*args) : -1; };
}

}  // namespace hashire::tools
