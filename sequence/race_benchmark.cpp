#include "sequence/race_benchmark.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/race/race.h"
#include "renderer/embree_device.h"
#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "sequence/frame_scene.h"

namespace hashire::sequence {

namespace {

constexpr int kAbreast = 8;
constexpr double kLaneMetres = 1.22, kRowMetres = 2.5;
constexpr double kInstant = 3.0;  // every runner in their stride
constexpr int kMaxRunners = 256;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Embree reports each allocation and release to the device's monitor: the sum is what it holds.
bool countBytes(void* user, ssize_t bytes, bool /*post*/) {
  static_cast<std::atomic<long long>*>(user)->fetch_add(bytes);
  return true;  // never refuse
}

}  // namespace

std::string crowdScript(int runners, int framedRunners) {
  // The camera frames the largest crowd's grid, so that every count is seen through the same view.
  const int rows = (framedRunners + kAbreast - 1) / kAbreast;
  const double width = kLaneMetres * (std::min(framedRunners, kAbreast) - 1), depth = kRowMetres * (rows - 1);
  const double ahead = 2.5 * kInstant;  // about where they are 3 s in (they start from standing)
  std::string text = fmt::format("fps = 24\nduration = {}\ncamera = fixed\ncamera_target = {}, {}\ncamera_view_height = {}\n", kInstant + 1.0,
                                 ahead - 0.5 * depth, 0.5 * width, std::max(4.0, 0.45 * (width + depth) + 3.0));
  for (int k = 0; k < runners; ++k) {
    const int lane = k % kAbreast, row = k / kAbreast;
    text += fmt::format("runner r{}:\nstart = {}, {}\nspeed = {}\n0 走れ\n", k, -kRowMetres * row, kLaneMetres * lane, 10.0 + (k * 7 % 13) * 0.5);
  }
  return text;
}

std::vector<RaceBenchRow> benchRace(const RaceBenchArgs& args) {
  for (int n : args.counts)
    if (n < 1 || n > kMaxRunners)
      throw UserError(SourceLocation{{}, 0, 0, "--race"}, fmt::format("runner counts are 1 to {} (got {})", kMaxRunners, n));
  const int framed = *std::max_element(args.counts.begin(), args.counts.end());
  const motion::RunningModel running = loadRunningModel(args.modelsDir, "default");
  const motion::JumpingModel jumping = loadJumpingModel(args.modelsDir);
  std::vector<motion::Race> races;
  for (int n : args.counts) races.emplace_back(motion::parseScript(crowdScript(n, framed), fmt::format("crowd of {}", n)), running, jumping);
  render::RenderSettings settings;  // the bench's: 1280x720, 16 spp
  settings.bounces = 1;
  settings.threads = args.threads;
  const render::EmbreeDevice device;
  std::atomic<long long> bytes{0};
  rtcSetDeviceMemoryMonitorFunction(device.handle(), countBytes, &bytes);
  std::vector<RaceBenchRow> rows(args.counts.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    rows[i].runners = args.counts[i], rows[i].describeSeconds = rows[i].updateSeconds = rows[i].traceSeconds = 1e30;
  for (int r = 0; r < args.repeat; ++r)
    for (std::size_t i = 0; i < races.size(); ++i) {
      RaceBenchRow& row = rows[i];
      const FrameCamera camera(races[i].runners(), static_cast<double>(settings.width) / settings.height);
      auto start = std::chrono::steady_clock::now();
      const SceneDescription scene = frameScene(races[i].runners(), camera, kInstant);
      row.describeSeconds = std::min(row.describeSeconds, secondsSince(start));
      // A scene built at another instant, then updated to this one: what every frame of a film does.
      const long long before = bytes.load();
      render::TraceableScene traceable(device, frameScene(races[i].runners(), camera, kInstant - 1.0 / 24.0));
      start = std::chrono::steady_clock::now();
      traceable.update(scene);
      row.updateSeconds = std::min(row.updateSeconds, secondsSince(start));
      row.embreeBytes = static_cast<double>(bytes.load() - before);
      const render::FrameResult frame = render::renderFrame(traceable, scene, settings);
      if (frame.seconds < row.traceSeconds) {
        row.traceSeconds = frame.seconds, row.rays = frame.rays;
        double bodies = 0.0;  // pixels whose id is a body's (0 is the ground)
        for (int y = 0; y < frame.film.height(); ++y)
          for (int x = 0; x < frame.film.width(); ++x) bodies += frame.film.pixel(x, y)[render::Film::kId] > 0.0f ? 1.0 : 0.0;
        row.coverage = bodies / (static_cast<double>(frame.film.width()) * frame.film.height());
      }
    }
  return rows;
}

}  // namespace hashire::sequence
