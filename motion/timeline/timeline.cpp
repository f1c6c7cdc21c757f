#include "motion/timeline/timeline.h"

#include <algorithm>
#include <cmath>
#include <deque>

#include <fmt/format.h>

namespace hashire::motion {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;

double radians(double deg) { return deg * kPi / 180.0; }
glm::dvec3 forwardOf(double heading) { return {std::cos(heading), 0.0, -std::sin(heading)}; }
double lerp(double a, double b, double w) { return a + (b - a) * w; }
Angles lerp(const Angles& a, const Angles& b, double w) {
  Angles out{};
  for (int i = 0; i < kAngleCount; ++i) out[i] = lerp(a[i], b[i], w);
  return out;
}
double approach(double value, double target, double maxStep) {
  return value + std::clamp(target - value, -maxStep, maxStep);
}

}  // namespace

Timeline::Timeline(const Script& script, const RunningModel& running, const JumpingModel& jumping)
    : script_(script), running_(running), jumping_(jumping), body_(BodyDimensions::fromHeight(script.settings.bodyHeight)) {
  stand_ = jumpingPose(jumping_, body_, std::clamp(script.settings.jumpDistance, jumping_.minDistance(), jumping_.maxDistance()), 0.0);
  targetSpeed_ = script.settings.speedKmh;
  if (targetSpeed_ < running_.minSpeed() || targetSpeed_ > running_.maxSpeed()) {
    const double clamped = std::clamp(targetSpeed_, running_.minSpeed(), running_.maxSpeed());
    warnings_.push_back({0, fmt::format("speed = {} km/h is outside the running model's valid range [{:.1f}, {:.1f}]; using {:.1f}",
                                        targetSpeed_, running_.minSpeed(), running_.maxSpeed(), clamped)});
    targetSpeed_ = clamped;
  }
  simulate();
}

void Timeline::apply(const ScriptEvent& event, MotionState& s, int index) {
  s.event = index;
  auto warn = [&](const std::string& m) { warnings_.push_back({event.line, m}); };
  auto clampSpeed = [&](double v) {
    const double c = std::clamp(v, running_.minSpeed(), running_.maxSpeed());
    if (c != v) warn(fmt::format("speed {:.1f} km/h is outside the running model's valid range [{:.1f}, {:.1f}]; using {:.1f}", v,
                                 running_.minSpeed(), running_.maxSpeed(), c));
    return c;
  };
  for (const Command& c : event.commands) {
    switch (c.kind) {
      case CommandKind::kRun:
        if (wantRunning_) warn("already running");
        wantRunning_ = true;
        if (s.runWeight == 0.0) s.speedKmh = targetSpeed_;
        break;
      case CommandKind::kStop:
        if (!wantRunning_ && s.runWeight == 0.0) warn("already standing");
        wantRunning_ = false;
        resumeAfterJump_ = false;
        break;
      case CommandKind::kTurn: targetHeading_ += radians(c.degrees); break;
      case CommandKind::kSpeed:
        if (!wantRunning_) warn(fmt::format("{} has no effect while standing", canonicalText(c)));
        else targetSpeed_ = clampSpeed(targetSpeed_ + c.deltaKmh);
        break;
      case CommandKind::kSetSpeed: targetSpeed_ = clampSpeed(c.speedKmh); break;
      case CommandKind::kJump: {
        double d = c.distanceM > 0.0 ? c.distanceM : script_.settings.jumpDistance;
        const double clamped = std::clamp(d, jumping_.minDistance(), jumping_.maxDistance());
        if (clamped != d)
          warn(fmt::format("jump distance {:.2f} m is outside the jumping model's valid range [{:.2f}, {:.2f}]; using {:.2f}", d,
                           jumping_.minDistance(), jumping_.maxDistance(), clamped));
        d = clamped;
        // From a run: stop first, jump from the stand, then run on at the same speed.
        if (wantRunning_) wantRunning_ = false, resumeAfterJump_ = true;
        pendingJump_ = d;
        break;
      }
    }
  }
}

void Timeline::simulate() {
  const auto& events = script_.events;
  const double dt = 1.0 / kStepsPerSecond;
  const bool fixedEnd = script_.settings.duration.has_value();
  duration_ = fixedEnd ? *script_.settings.duration : (events.empty() ? 3.0 : events.back().time + 3.0);
  MotionState s;
  std::deque<int> waiting;  // events that arrived during a jump
  std::size_t next = 0;
  // Step 0 applies the commands at t = 0 without moving anything; each later step integrates dt.
  for (int i = 0;; ++i) {
    const double t = i * dt;
    const double step = i == 0 ? 0.0 : dt;
    if (t > duration_ + 1e-9) {
      // Without a fixed end, a jump or stop under way at the end is allowed to finish.
      if (fixedEnd || (s.jump < 0 && pendingJump_ < 0 && waiting.empty() && next >= events.size())) break;
      duration_ = t;
    }
    s.time = t;
    // While a jump is under way (or being prepared), commands wait for the landing, in order.
    auto busy = [&] { return s.jump >= 0 || pendingJump_ > 0.0; };
    while (!waiting.empty() && !busy()) {
      apply(events[static_cast<std::size_t>(waiting.front())], s, waiting.front());
      waiting.pop_front();
    }
    while (next < events.size() && events[next].time <= t + 1e-9) {
      if (busy() || !waiting.empty()) waiting.push_back(static_cast<int>(next));
      else apply(events[next], s, static_cast<int>(next));
      ++next;
    }

    if (s.jump >= 0) {
      const JumpInstance& j = jumps_[static_cast<std::size_t>(s.jump)];
      const double tj = t - j.start, length = jumping_.durationSeconds(j.distance);
      const JumpPose pose = jumping_.pose(j.distance, std::min(tj, length));
      s.position = j.from + forwardOf(j.heading) * pose.rootForward;
      s.state = "jumping";
      if (tj >= length) {
        s.jump = -1;
        if (resumeAfterJump_) wantRunning_ = true, resumeAfterJump_ = false, s.speedKmh = targetSpeed_;
      }
    }
    if (s.jump < 0) {
      s.runWeight = approach(s.runWeight, wantRunning_ ? 1.0 : 0.0, step / kBlendSeconds);
      if (pendingJump_ > 0.0 && s.runWeight == 0.0) {
        jumps_.push_back({t, pendingJump_, s.position, s.heading});
        s.jump = static_cast<int>(jumps_.size()) - 1;
        pendingJump_ = -1.0;
        s.state = "jumping";
      }
    }
    if (s.jump < 0) {
      if (s.runWeight > 0.0) {
        s.speedKmh = approach(s.speedKmh, targetSpeed_, kAccelerationKmhPerS * step);
        s.phase += running_.omega(s.speedKmh) * step;
      }
      const double remaining = targetHeading_ - s.heading;
      const double maxRate = radians(kMaxYawDegPerS);
      // The yaw rate itself changes at a bounded rate: the body cannot start a turn at full rate, and
      // the lean into the turn (∝ speed × yaw rate) would otherwise jump 25° between two frames.
      const double wanted = std::clamp(kTurnResponsePerS * remaining, -maxRate, maxRate);
      s.yawRate = approach(s.yawRate, wanted, radians(kMaxYawAccelerationDegPerS2) * step);
      if (std::abs(remaining) < 1e-6) s.yawRate = 0.0, s.heading = targetHeading_;
      s.heading += s.yawRate * step;
      s.position += forwardOf(s.heading) * (s.speedKmh / 3.6 * s.runWeight * step);
      if (s.runWeight == 0.0) s.state = "standing";
      else if (!wantRunning_) s.state = "stopping";
      else s.state = std::abs(s.yawRate) > radians(1.0) ? "turning" : "running";
    } else {
      s.yawRate = 0.0;
    }
    steps_.push_back(s);
  }
}

MotionState Timeline::stateAt(double t) const {
  const double x = std::clamp(t, 0.0, duration_) * kStepsPerSecond;
  const std::size_t i = std::min(static_cast<std::size_t>(x), steps_.size() - 1);
  const std::size_t j = std::min(i + 1, steps_.size() - 1);
  const double w = std::clamp(x - static_cast<double>(i), 0.0, 1.0);
  MotionState s = steps_[i];
  const MotionState& b = steps_[j];
  s.time = std::clamp(t, 0.0, duration_);
  s.speedKmh = lerp(s.speedKmh, b.speedKmh, w);
  s.runWeight = lerp(s.runWeight, b.runWeight, w);
  s.phase = lerp(s.phase, b.phase, w);
  s.heading = lerp(s.heading, b.heading, w);
  s.yawRate = lerp(s.yawRate, b.yawRate, w);
  s.position = s.position + (b.position - s.position) * w;
  return s;
}

BodyPose Timeline::poseAt(double t) const { return poseOf(stateAt(t)); }

BodyPose Timeline::poseOf(const MotionState& s) const {
  const BodyPose& stand = stand_;
  BodyPose pose;
  double forward = 0.0, height = stand.root.y;
  glm::dvec3 base = s.position;
  double heading = s.heading;
  if (s.jump >= 0) {
    const JumpInstance& j = jumps_[static_cast<std::size_t>(s.jump)];
    const double tj = s.time - j.start, length = jumping_.durationSeconds(j.distance);
    const BodyPose jp = jumpingPose(jumping_, body_, j.distance, tj);
    const double w = std::clamp(std::min(tj, length - tj) / kJumpBlendSeconds, 0.0, 1.0);
    pose.right = lerp(stand.right, jp.right, w);
    pose.left = lerp(stand.left, jp.left, w);
    height = lerp(stand.root.y, jp.root.y, w);
    base = j.from;
    heading = j.heading;
    forward = jp.root.x;
  } else if (s.runWeight > 0.0) {
    const double v = std::clamp(s.speedKmh, running_.minSpeed(), running_.maxSpeed());
    const BodyPose run = RunningStride(running_, body_, v).pose(s.phase);
    pose.right = lerp(stand.right, run.right, s.runWeight);
    pose.left = lerp(stand.left, run.left, s.runWeight);
    height = lerp(stand.root.y, run.root.y, s.runWeight);
    forward = run.root.x * s.runWeight;
    // Lean into the turn: the angle whose tangent is the centripetal over gravitational acceleration.
    const double lean = std::atan(s.speedKmh / 3.6 * s.yawRate / kGravity) * s.runWeight;
    pose.lean = std::clamp(lean, -radians(kMaxLeanDeg), radians(kMaxLeanDeg));
  } else {
    pose.right = stand.right;
    pose.left = stand.left;
  }
  pose.heading = heading;
  pose.root = base + forwardOf(heading) * forward + glm::dvec3(0.0, height, 0.0);
  placeOnGround(pose, body_);
  return pose;
}

}  // namespace hashire::motion
