#include "motion/fit/fit_jumping.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "base/user_error.h"
#include "motion/fit/least_squares.h"

namespace hashire::motion {

namespace {

// Linear interpolation of a per-frame quantity at clip time t.
template <typename F>
double sampleAt(const SagittalClip& clip, double t, F value) {
  const double x = std::clamp(t / clip.frameTime, 0.0, static_cast<double>(clip.frames.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(x), clip.frames.size() - 2);
  const double w = x - static_cast<double>(i);
  return (1.0 - w) * value(clip.frames[i]) + w * value(clip.frames[i + 1]);
}

// The clip times at which the phases begin and end: [start, crouch, take-off, landing, end].
std::array<double, kJumpPhaseCount + 1> keyTimes(const JumpEvents& e, double pre, double post) {
  return {e.crouch - pre, e.crouch, e.takeOff, e.landing, e.landing + post};
}

// τ → clip time under the piecewise-linear warp.
double clipTime(const std::array<double, kJumpPhaseCount + 1>& keys, double tau) {
  const int k = std::min(static_cast<int>(tau), kJumpPhaseCount - 1);
  return keys[k] + (tau - k) * (keys[k + 1] - keys[k]);
}

std::vector<double> tauGrid() {
  std::vector<double> tau;
  for (int phase = 0; phase < kJumpPhaseCount; ++phase)
    for (int i = 0; i < kSamplesPerJumpPhase; ++i) tau.push_back(phase + static_cast<double>(i) / kSamplesPerJumpPhase);
  tau.push_back(kJumpPhaseCount);
  return tau;
}

}  // namespace

JumpEvents findJumpEvents(const SagittalClip& clip) {
  const auto fail = [&](const std::string& m) { throw UserError(SourceLocation{clip.source, 0, 0, {}}, m); };
  const auto& f = clip.frames;
  double rLow = 1e30, lLow = 1e30, rAnkleLow = 1e30, lAnkleLow = 1e30;
  for (const auto& s : f) {
    rLow = std::min(rLow, s.rightToeHeight), lLow = std::min(lLow, s.leftToeHeight);
    rAnkleLow = std::min(rAnkleLow, s.rightAnkleHeight), lAnkleLow = std::min(lAnkleLow, s.leftAnkleHeight);
  }
  auto airborne = [&](const SagittalFrame& s) { return s.rightToeHeight > rLow + kAirborneClearance && s.leftToeHeight > lLow + kAirborneClearance; };
  // The longest run of frames with both feet off the ground is the flight.
  std::size_t bestStart = 0, bestLength = 0;
  for (std::size_t i = 0; i < f.size();) {
    if (!airborne(f[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < f.size() && airborne(f[j])) ++j;
    if (j - i > bestLength) bestStart = i, bestLength = j - i;
    i = j;
  }
  if (bestLength < 3) fail("no flight phase found (both feet are never off the ground for three frames)");
  if (bestStart == 0 || bestStart + bestLength >= f.size())
    fail("the flight phase touches the start or end of the clip: take-off or landing is not captured");
  JumpEvents e;
  e.takeOff = 0.5 * (f[bestStart - 1].time + f[bestStart].time);
  e.landing = 0.5 * (f[bestStart + bestLength - 1].time + f[bestStart + bestLength].time);
  // The crouch: the root's lowest point in the second before take-off.
  std::size_t crouch = bestStart - 1;
  for (std::size_t i = bestStart; i-- > 0 && f[i].time > e.takeOff - 1.0;)
    if (f[i].rootHeight < f[crouch].rootHeight) crouch = i;
  e.crouch = f[crouch].time;

  // Ground contacts of the ankles around the flight: within 1 cm of their lowest height.
  auto grounded = [&](const SagittalFrame& s) { return s.rightAnkleHeight < rAnkleLow + 0.01 && s.leftAnkleHeight < lAnkleLow + 0.01; };
  std::size_t before = bestStart, after = bestStart + bestLength;
  while (before > 0 && !grounded(f[before])) --before;
  while (after + 1 < f.size() && !grounded(f[after])) ++after;
  if (!grounded(f[before]) || !grounded(f[after])) fail("the feet are not on the ground before take-off and after landing");
  // The heels' (ankles') mean displacement between those two contacts.
  auto ankles = [](const SagittalFrame& s) { return 0.5 * (s.rightAnkleForward + s.leftAnkleForward); };
  e.distance = ankles(f[after]) - ankles(f[before]);
  if (!(e.distance > 0.0)) fail(fmt::format("the jump goes backwards ({:.2f} m)", e.distance));
  return e;
}

JumpClipFit analyseJump(const SagittalClip& clip) {
  JumpClipFit fit;
  fit.source = clip.source;
  fit.events = findJumpEvents(clip);
  fit.availablePre = fit.events.crouch;
  fit.availablePost = clip.frames.back().time - fit.events.landing;
  return fit;
}

JumpingModelParameters fitJumping(std::vector<JumpClipFit>& clips, const std::vector<SagittalClip>& sources, double slopeShrink) {
  if (clips.size() < 2) throw UserError("the jumping model needs at least two jumping clips");
  JumpingModelParameters p;
  double pre = kMaxCountermovementSeconds, post = kMaxRecoverySeconds;
  for (const auto& c : clips) pre = std::min(pre, c.availablePre), post = std::min(post, c.availablePost);
  p.tau = tauGrid();

  std::vector<double> d;
  for (const auto& c : clips) d.push_back(c.events.distance);
  for (int k = 0; k < kJumpPhaseCount; ++k) {
    std::vector<double> seconds;
    for (const auto& c : clips) {
      const auto keys = keyTimes(c.events, pre, post);
      seconds.push_back(keys[k + 1] - keys[k]);
    }
    p.phaseSeconds[k] = fitLine(d, seconds);
  }

  for (std::size_t c = 0; c < clips.size(); ++c) {
    auto& clip = clips[c];
    const SagittalClip& src = sources[c];
    clip.angles.assign(kAngleCount, {});
    clip.rootForward.clear();
    clip.rootHeight.clear();
    const auto keys = keyTimes(clip.events, pre, post);
    const double x0 = sampleAt(src, keys[0], [](const SagittalFrame& s) { return s.rootForward; });
    for (double tau : p.tau) {
      const double t = clipTime(keys, tau);
      for (int i = 0; i < kAngleCount; ++i) clip.angles[i].push_back(sampleAt(src, t, [i](const SagittalFrame& s) { return s.angles[i]; }));
      clip.rootForward.push_back(sampleAt(src, t, [](const SagittalFrame& s) { return s.rootForward; }) - x0);
      clip.rootHeight.push_back(sampleAt(src, t, [](const SagittalFrame& s) { return s.rootHeight; }) / src.legLength);
    }
  }
  for (std::size_t k = 0; k < p.tau.size(); ++k) {
    std::vector<double> y(clips.size());
    for (int i = 0; i < kAngleCount; ++i) {
      for (std::size_t c = 0; c < clips.size(); ++c) y[c] = clips[c].angles[i][k];
      const Linear full = fitLine(d, y);
      double dm = 0.0;
      for (double x : d) dm += x / static_cast<double>(d.size());
      p.angles[i].push_back({full.slope * slopeShrink, full(dm) - full.slope * slopeShrink * dm});
    }
    for (std::size_t c = 0; c < clips.size(); ++c) y[c] = clips[c].rootForward[k];
    p.rootForward.push_back(fitLine(d, y));
    for (std::size_t c = 0; c < clips.size(); ++c) y[c] = clips[c].rootHeight[k];
    p.rootHeight.push_back(fitLine(d, y));
  }
  // Valid distances: from half the shortest to 1.4× the longest capture, and only where every phase
  // lasts at least 0.1 s.
  const auto [dmin, dmax] = std::minmax_element(d.begin(), d.end());
  p.minDistance = 0.5 * *dmin;
  p.maxDistance = 1.4 * *dmax;
  for (const auto& phase : p.phaseSeconds) {
    if (phase.slope > 0) p.minDistance = std::max(p.minDistance, (0.1 - phase.intercept) / phase.slope);
    if (phase.slope < 0) p.maxDistance = std::min(p.maxDistance, (0.1 - phase.intercept) / phase.slope);
  }
  return p;
}

Angles rmse(const JumpingModelParameters& model, const JumpClipFit& clip) {
  Angles sum{};
  const auto& tau = model.tau;
  for (std::size_t k = 0; k < tau.size(); ++k) {
    const JumpPose pose = evaluateAtTau(model, clip.events.distance, tau[k]);
    for (int i = 0; i < kAngleCount; ++i) sum[i] += std::pow(pose.angles[i] - clip.angles[i][k], 2);
  }
  for (auto& x : sum) x = std::sqrt(x / static_cast<double>(tau.size()));
  return sum;
}

}  // namespace hashire::motion
