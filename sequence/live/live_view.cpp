#include "sequence/live/live_view.h"

#include <thread>

#include "renderer/image_output.h"
#include "renderer/render_frame.h"
#include "renderer/traceable_scene.h"
#include "sequence/frame_scene.h"
#include "sequence/render_sequence.h"

namespace hashire::sequence {

void LatestFrame::publish(LiveFrame frame) {
  {
    std::lock_guard lock(mutex_);
    newest_ = std::make_shared<const LiveFrame>(std::move(frame));
  }
  published_.notify_all();
}

std::shared_ptr<const LiveFrame> LatestFrame::newest() const {
  std::lock_guard lock(mutex_);
  return newest_;
}

std::shared_ptr<const LiveFrame> LatestFrame::waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const {
  std::unique_lock lock(mutex_);
  published_.wait_for(lock, timeout, [&] { return closed_ || (newest_ && newest_->number > seen); });
  return !closed_ && newest_ && newest_->number > seen ? newest_ : nullptr;
}

void LatestFrame::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  published_.notify_all();
}

bool LatestFrame::closed() const {
  std::lock_guard lock(mutex_);
  return closed_;
}

namespace {

// Two scenes give the same picture (a still runner): the same capsules, spheres and camera.
bool samePicture(const SceneDescription& a, const SceneDescription& b) {
  if (a.capsules.size() != b.capsules.size() || a.spheres.size() != b.spheres.size()) return false;
  for (std::size_t i = 0; i < a.capsules.size(); ++i)
    if (a.capsules[i].a != b.capsules[i].a || a.capsules[i].b != b.capsules[i].b || a.capsules[i].radius != b.capsules[i].radius) return false;
  for (std::size_t i = 0; i < a.spheres.size(); ++i)
    if (a.spheres[i].center != b.spheres[i].center || a.spheres[i].radius != b.spheres[i].radius) return false;
  return a.camera.target == b.camera.target && a.camera.azimuth_deg == b.camera.azimuth_deg && a.camera.elevation_deg == b.camera.elevation_deg &&
         a.camera.view_height == b.camera.view_height;
}

constexpr auto kMinFrameTime = std::chrono::milliseconds(25);  // 40 fps at most: more only heats the room

}  // namespace

void runLiveView(const render::EmbreeDevice& device, LiveSession& session, const LiveLook& look, LatestFrame& out, const std::atomic<bool>& stop) {
  std::shared_ptr<const motion::Timeline> timeline = session.timeline();
  auto camera = std::make_unique<FrameCamera>(*timeline, static_cast<double>(look.width) / look.height);
  SceneDescription scene = frameScene(*timeline, *camera, session.now());
  render::TraceableScene traceable(device, scene);
  render::RenderSettings settings;
  settings.width = look.width, settings.height = look.height, settings.spp = look.movingSpp, settings.bounces = look.bounces;
  settings.seed = timeline->script().settings.seed;
  render::Film sum(look.width, look.height), spare;
  int passes = 0;
  SceneDescription shown;
  std::size_t shownCommands = 0;
  std::uint64_t number = 0;
  while (!stop.load()) {
    const auto started = std::chrono::steady_clock::now();
    LiveStatus status = session.status();
    std::size_t seen = 0;  // the commands this frame shows: those of the timeline it is drawn from
    if (auto now = session.timeline(&seen); now != timeline) {
      timeline = std::move(now);
      camera = std::make_unique<FrameCamera>(*timeline, static_cast<double>(look.width) / look.height);
    }
    status.commands = seen;
    scene = frameScene(*timeline, *camera, status.time);
    // Still: the same picture from the same timeline (a command typed while paused is a new frame,
    // so that its frame reports it, even before the clock moves on to show it).
    const bool still = passes > 0 && samePicture(scene, shown) && seen == shownCommands;
    if (still && passes * look.movingSpp >= look.stillSpp) {  // refined as far as it goes: wait for a change
      std::this_thread::sleep_for(kMinFrameTime);
      continue;
    }
    if (!still) passes = 0;
    traceable.update(scene);
    settings.frame = static_cast<std::uint32_t>(passes);  // each pass new samples
    render::FrameResult result = render::renderFrame(traceable, scene, settings, &stop, std::move(spare));
    if (result.cancelled) break;
    // The film shown is the mean of the passes over this picture.
    const float weight = 1.0f / static_cast<float>(passes + 1);
    for (int y = 0; y < look.height; ++y)
      for (int x = 0; x < look.width; ++x) {
        float* s = sum.pixel(x, y);
        const float* p = result.film.pixel(x, y);
        for (int c = 0; c < 3; ++c) s[render::Film::kR + c] += (p[render::Film::kR + c] - s[render::Film::kR + c]) * weight;
      }
    ++passes;
    shown = scene;
    shownCommands = seen;
    spare = std::move(result.film);
    const motion::MotionState s = timeline->stateAt(status.time);
    LiveFrame frame;
    frame.number = ++number;
    frame.jpeg = render::encodeJpeg(sum, look.exposureEv, look.jpegQuality);
    frame.status = status;
    frame.state = motion::englishName(s.state);
    frame.speedKmh = s.speedKmh;
    frame.headingDeg = compassDegrees(s.heading);
    frame.spp = passes * look.movingSpp;
    out.publish(std::move(frame));
    std::this_thread::sleep_until(started + kMinFrameTime);
  }
  out.close();
}

}  // namespace hashire::sequence
