#pragma once
// The live view: frames of a LiveSession rendered as fast as the machine allows, at the session's
// time now, each published as a JPEG for however many viewers. A viewer always gets the newest frame
// (a slow one skips frames, it never falls behind), and a still runner (standing, or paused) is
// refined frame by frame instead of flickering with fresh noise.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "renderer/embree_device.h"
#include "sequence/live/live_session.h"

namespace hashire::sequence {

struct LiveLook {
  int width = 640, height = 360;
  int movingSpp = 1;  // samples per pixel of a frame while the runner moves
  int stillSpp = 64;  // what a still view is refined to, movingSpp at a time
  int bounces = 1;
  int jpegQuality = 85;
  float exposureEv = 0.0f;
};

struct LiveFrame {
  std::uint64_t number = 0;  // 1, 2, …: frames in the order rendered
  std::vector<unsigned char> jpeg;
  LiveStatus status;  // the session at the frame's time
  std::string state;  // what the runner does then: running, turning, …
  double speedKmh = 0.0, headingDeg = 0.0;
  int spp = 0;  // samples per pixel so far (more than movingSpp when still)
};

// The newest frame. Readers wait for one newer than the one they have.
class LatestFrame {
 public:
  void publish(LiveFrame frame);
  std::shared_ptr<const LiveFrame> newest() const;
  // The newest frame if its number is above `seen`, else waits up to `timeout` for one (nullptr when
  // none came or the view closed).
  std::shared_ptr<const LiveFrame> waitNewer(std::uint64_t seen, std::chrono::milliseconds timeout) const;
  void close();
  bool closed() const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable published_;
  std::shared_ptr<const LiveFrame> newest_;
  bool closed_ = false;
};

// Renders until `stop` is raised, then closes `out`.
void runLiveView(const render::EmbreeDevice& device, LiveSession& session, const LiveLook& look, LatestFrame& out, const std::atomic<bool>& stop);

}  // namespace hashire::sequence
