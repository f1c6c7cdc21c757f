#include "motion/timeline/timeline.h"

#include "motion/body/running_bounce.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "base/user_error.h"

namespace hashire::motion {

namespace {

using std::numbers::pi;
constexpr double kTwoPi = 2.0 * pi;

double radians(double deg) { return deg * pi / 180.0; }
double lerp(double a, double b, double w) { return a + (b - a) * w; }
double approach(double value, double target, double maxStep) { return value + std::clamp(target - value, -maxStep, maxStep); }
double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}
double smootherstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}
double sideLateral(int side) { return side == 0 ? 1.0 : -1.0; }
glm::dvec3 rightOf(double heading) { return {std::sin(heading), 0.0, std::cos(heading)}; }

// The minimum-jerk path from p0 (velocity v0, acceleration a0) to rest at p1 after T seconds:
// position, velocity and acceleration at time t from its start.
struct Quintic {
  glm::dvec3 c[6];
  double T = 1.0;
  Quintic(glm::dvec3 p0, glm::dvec3 v0, glm::dvec3 a0, glm::dvec3 p1, double seconds) : T(seconds) {
    c[0] = p0, c[1] = v0 * T, c[2] = a0 * (T * T / 2.0);
    const glm::dvec3 d = p1 - c[0] - c[1] - c[2], e = -c[1] - 2.0 * c[2], f = -2.0 * c[2];
    c[3] = 10.0 * d - 4.0 * e + 0.5 * f;
    c[4] = -15.0 * d + 7.0 * e - f;
    c[5] = 6.0 * d - 3.0 * e + 0.5 * f;
  }
  glm::dvec3 position(double t) const {
    const double u = std::clamp(t / T, 0.0, 1.0);
    return c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * (c[4] + u * c[5]))));
  }
  glm::dvec3 velocity(double t) const {
    const double u = std::clamp(t / T, 0.0, 1.0);
    return (c[1] + u * (2.0 * c[2] + u * (3.0 * c[3] + u * (4.0 * c[4] + u * 5.0 * c[5])))) / T;
  }
  glm::dvec3 acceleration(double t) const {
    const double u = std::clamp(t / T, 0.0, 1.0);
    return (2.0 * c[2] + u * (6.0 * c[3] + u * (12.0 * c[4] + u * 20.0 * c[5]))) / (T * T);
  }
};

}  // namespace

const char* englishName(Activity a) {
  switch (a) {
    case Activity::kStanding: return "standing";
    case Activity::kRunning: return "running";
    case Activity::kTurning: return "turning";
    case Activity::kStopping: return "stopping";
    case Activity::kJumping: return "jumping";
  }
  return "?";
}

const char* japaneseName(Activity a) {
  switch (a) {
    case Activity::kStanding: return "停止中";
    case Activity::kRunning: return "走行中";
    case Activity::kTurning: return "旋回中";
    case Activity::kStopping: return "減速中";
    case Activity::kJumping: return "跳躍中";
  }
  return "?";
}

Timeline::Timeline(Script script, RunningModel running, JumpingModel jumping)
    : script_(std::move(script)),
      running_(std::move(running)),
      jumping_(std::move(jumping)),
      body_(BodyDimensions::fromHeight(script_.settings.bodyHeight)) {
  buildFromStart();
}

void Timeline::buildFromStart() {
  begin();
  simulate(nullptr);
  measureSteps(0);
  planRootDrop(0);
  planFlights(0, 0);
}

void Timeline::begin() {
  stand_ = jumpingPose(jumping_, body_, std::clamp(script_.settings.jumpDistance, jumping_.minDistance(), jumping_.maxDistance()), 0.0);
  carry_.targetSpeed = script_.settings.speedKmh;
  carry_.targetHeading = script_.settings.startHeadingDeg * std::numbers::pi / 180.0;
  if (carry_.targetSpeed < running_.minSpeed() || carry_.targetSpeed > running_.maxSpeed()) {
    const double clamped = std::clamp(carry_.targetSpeed, running_.minSpeed(), running_.maxSpeed());
    const auto line = script_.settingLines.find("speed");
    warnings_.push_back({line != script_.settingLines.end() ? line->second : 0,
                         fmt::format("speed = {} km/h is outside the running model's valid range [{}, {}]; using {}", carry_.targetSpeed,
                                     running_.minSpeed(), running_.maxSpeed(), clamped)});
    carry_.targetSpeed = clamped;
  }
}

double Timeline::initialDuration(const Script& script) {
  if (script.settings.duration) return *script.settings.duration;
  return script.events.empty() ? 3.0 : script.events.back().time + 3.0;
}

int Timeline::frameCount() const { return static_cast<int>(std::floor(duration_ * script_.settings.fps + 1e-9)) + 1; }

double Timeline::modelSpeed(double speedKmh) const { return std::clamp(speedKmh, running_.minSpeed(), running_.maxSpeed()); }

double Timeline::stanceFraction(double speedKmh) const {
  // Below the model's slowest run the stance lengthens towards a walk's (a start's first steps).
  const double slowest = running_.minSpeed();
  if (speedKmh >= slowest) return running_.stanceFraction(speedKmh);
  return lerp(kWalkingStanceFraction, running_.stanceFraction(slowest), std::max(0.0, speedKmh) / slowest);
}

void Timeline::apply(const ScriptEvent& event, MotionState& s, int index) {
  s.event = index;
  auto warn = [&](const std::string& m) { warnings_.push_back({event.line, m}); };
  auto clampSpeed = [&](double v) {
    const double c = std::clamp(v, running_.minSpeed(), running_.maxSpeed());
    if (c != v)
      warn(
          fmt::format("speed {} km/h is outside the running model's valid range [{}, {}]; using {}", v, running_.minSpeed(), running_.maxSpeed(), c));
    return c;
  };
  for (const Command& c : event.commands) {
    switch (c.kind) {
      case CommandKind::kRun:
        if (carry_.wantRunning) warn("already running");
        carry_.wantRunning = true;
        carry_.brakingMs2 = kMaxBrakingMs2;
        break;
      case CommandKind::kStop:
        if (!carry_.wantRunning && !s.stepping) warn("already standing");
        carry_.wantRunning = false;
        carry_.resumeAfterJump = false;
        carry_.brakingMs2 = c.manner == Manner::kGentle ? kGentleBrakingMs2 : kMaxBrakingMs2;
        break;
      case CommandKind::kTurn:
        if (!carry_.wantRunning && !s.stepping)
          warn(fmt::format("{} while standing turns at the next 走れ (the feet turn with the steps)", canonicalText(c)));
        carry_.targetHeading += radians(c.degrees);
        break;
      case CommandKind::kSpeed:
        if (!carry_.wantRunning)
          warn(fmt::format("{} has no effect while standing", canonicalText(c)));
        else
          carry_.targetSpeed = clampSpeed(carry_.targetSpeed + c.deltaKmh);
        break;
      case CommandKind::kSetSpeed: carry_.targetSpeed = clampSpeed(c.speedKmh); break;
      case CommandKind::kJump: {
        double d = c.distanceM > 0.0 ? c.distanceM : script_.settings.jumpDistance;
        if (carry_.wantRunning && s.stepping && !carry_.glide.active && s.speedKmh >= running_.minSpeed()) {
          // Out of a run: a leap from the next foot that lands (its distance is checked then, against
          // what a flight at that speed can cover).
          // A gentle or forceful leap asks for the shortest or longest flight: beginLeap clamps to it.
          carry_.pendingLeap = c.manner == Manner::kGentle ? 1e-3 : c.manner == Manner::kForceful ? 1e3 : d;
          carry_.pendingLeapLine = event.line;
          carry_.pendingLeapManner = c.manner;
          break;
        }
        if (c.manner == Manner::kGentle) d = jumping_.minDistance();
        if (c.manner == Manner::kForceful) d = jumping_.maxDistance();
        const double clamped = std::clamp(d, jumping_.minDistance(), jumping_.maxDistance());
        if (clamped != d)
          warn(fmt::format("jump distance {} m is outside the jumping model's valid range [{}, {}]; using {}", d, jumping_.minDistance(),
                           jumping_.maxDistance(), clamped));
        d = clamped;
        // Not running (yet, or any more): a standing jump, then running on if it was wanted.
        if (carry_.wantRunning) carry_.wantRunning = false, carry_.resumeAfterJump = true;
        carry_.pendingJump = d;
        break;
      }
    }
  }
}

Footprint Timeline::modelFootprint(const MotionState& s, int side, double yaw) const {
  const BodyPose model = modelPose(s);
  const Angles& a = side == 0 ? model.right : model.left;
  const LegPose leg = legFromAngles(a, pelvisFrame(model), body_, side);
  Footprint print{leg.ankle - rockerOffset(yaw, a[kFoot], body_), yaw};
  print.ground.y = 0.0;
  return print;
}

Footstep& Timeline::plant(const MotionState& s, int side, const Footprint* given) {
  const BodyPose model = modelPose(s);
  const PelvisFrame pelvis = pelvisFrame(model);
  const Angles& a = side == 0 ? model.right : model.left;
  const LegPose leg = legFromAngles(a, pelvis, body_, side);
  Footstep step;
  step.side = side;
  step.down = s.time;
  if (given) {
    step.print = *given;
  } else {
    // Where the model puts the foot now, turned to the heading it will have half-way through the
    // stance (a footprint along the curve of a turn).
    const double stance = stanceFraction(s.speedKmh) * running_.strideSeconds(modelSpeed(s.speedKmh));
    step.print = modelFootprint(s, side, s.heading + 0.5 * s.yawRate * stance);
  }
  step.landCorrection = footOnPrint(step.print, a[kFoot], body_).ankle - leg.ankle;
  footsteps_.push_back(step);
  carry_.openStep[side] = static_cast<int>(footsteps_.size()) - 1;
  return footsteps_.back();
}

void Timeline::lift(const MotionState& s, Footstep& step) {
  const BodyPose model = modelPose(s);
  const Angles& a = step.side == 0 ? model.right : model.left;
  const LegPose leg = legFromAngles(a, pelvisFrame(model), body_, step.side);
  step.up = s.time;
  double pitch = a[kFoot];
  step.liftCorrection = plantedFoot(step, model, &pitch).ankle - leg.ankle;
  step.liftPitchCorrection = pitch - a[kFoot];
  carry_.openStep[step.side] = -1;
}

// The feet follow the stride phase: each touches down as the phase enters its stance (right at 0,
// left at π) and lifts when the stance fraction of the stride has passed. A stop's last two
// footsteps stay.
void Timeline::stepGait(MotionState& s) {
  const double duty = stanceFraction(s.speedKmh);
  for (int side = 0; side < 2; ++side) {
    double u = (s.phase - side * pi) / kTwoPi;
    u -= std::floor(u);
    const bool stance = u < duty;
    const int open = carry_.openStep[side];
    const bool final = carry_.glide.active && (open == carry_.glide.planted || carry_.glide.gathered);
    if (open >= 0 && !final && (!stance || outOfReach(footsteps_[static_cast<std::size_t>(open)], modelPose(s)))) {
      lift(s, footsteps_[static_cast<std::size_t>(open)]);
      if (stance) carry_.liftedEarly[side] = true;  // not planted again until its next stance
    }
    if (!stance) carry_.liftedEarly[side] = false;
    if (carry_.openStep[side] >= 0 || !stance || carry_.liftedEarly[side]) continue;
    if (carry_.glide.active) {
      // The other foot lands beside the one that planted first, and the steps end.
      const Footstep& first = footsteps_[static_cast<std::size_t>(carry_.glide.planted)];
      const Footprint beside{carry_.glide.to + rightOf(first.print.yaw) * (sideLateral(side) * body_.hipHalfWidth), first.print.yaw};
      plant(s, side, &beside);
      carry_.glide.gathered = true;
      s.stepping = false;
      continue;
    }
    if (!carry_.wantRunning && s.speedKmh / 3.6 <= kGatherSpeedMs) {
      // The stop's last steps: this foot lands where the model puts it (as every touch-down does, so
      // that the leg reaches it as the model's would), and the waist glides from its speed now to
      // rest level with it, over at least the time the other foot needs to land beside it.
      const double v0 = s.speedKmh / 3.6;
      const glm::dvec3 forward = headingForward(s.heading);
      double toOther = (s.phase - (1 - side) * pi) / kTwoPi;
      toOther = (std::ceil(toOther) - toOther) * kTwoPi / running_.omega(modelSpeed(s.speedKmh));
      const Footprint print = modelFootprint(s, side, s.heading);
      carry_.glide.active = true;
      carry_.glide.start = s.time;
      carry_.glide.seconds = std::max(v0 / carry_.brakingMs2, toOther + 0.25);
      carry_.glide.from = s.position;
      carry_.glide.velocity = forward * v0;
      carry_.glide.acceleration = forward * s.forwardAcceleration;
      carry_.glide.to = s.position + forward * glm::dot(print.ground - s.position, forward);
      carry_.glide.fromWeight = s.runWeight;
      carry_.glide.gathered = false;
      // The feet stop turning with the last steps: what is left of a turn is kept for the next 走れ,
      // as a turn given while standing is (it used to be dropped, and the frozen yaw rate then
      // turned the next start a few degrees the other way).
      s.yawRate = 0.0;
      plant(s, side, &print);
      carry_.glide.planted = carry_.openStep[side];
      continue;
    }
    plant(s, side);
    if (carry_.pendingLeap > 0.0 && s.leap < 0) beginLeap(s, side);
  }
  // A leap ends when its landing stance is over and the landing foot has lifted off, so that its
  // waist curve hands over to the run's in the air, where planFlights joins them.
  if (s.leap >= 0) {
    const LeapInstance& l = leaps_[static_cast<std::size_t>(s.leap)];
    const int landing = 1 - l.side;
    if (s.time > l.takeOff + l.contact + l.flight + l.landingContact - 1e-9)
      for (auto f = footsteps_.rbegin(); f != footsteps_.rend(); ++f)
        if (f->side == landing) {
          if (f->down > l.takeOff && f->up <= s.time) s.leap = -1;
          break;
        }
  }
}

// The take-off: the stance that has just begun launches the waist so that it stays in the air for
// the distance asked (at the run's speed), within what a leap can fly; the take-off and landing
// stances lengthen until the legs' thrust stays within kMaxLegThrustMs2.
void Timeline::beginLeap(MotionState& s, int side) {
  const double v = std::max(s.speedKmh / 3.6, 0.5), vm = modelSpeed(s.speedKmh);
  LeapInstance l;
  l.side = side;
  l.takeOff = s.time;
  l.phase = s.phase;
  l.speedKmh = s.speedKmh;
  l.stanceFraction = stanceFraction(s.speedKmh);
  const double stride = running_.strideSeconds(vm), step = 0.5 * stride;
  l.runContact = std::min(l.stanceFraction * stride, step);
  const double runFlight = step - l.runContact;
  l.vIn = 0.5 * kGravity * runFlight;
  // The longest flight the legs can launch and catch within kMaxLegThrustMs2, their stances at most
  // kMaxLeapStanceFactor × the run's, and covering at most kMaxLeapStanceTravel × the ground a stance
  // covers at the model's fastest (where it already ends at the leg's full reach): the runner may
  // crouch into a leap, but a faster one cannot stand much longer.
  const double fastest = running_.maxSpeed();
  const double reachTravel = fastest / 3.6 * running_.stanceFraction(fastest) * running_.strideSeconds(fastest);
  const double shortest = std::max(kMinLeapFlightFactor * runFlight, 0.15);
  const double longestStance = std::clamp(kMaxLeapStanceTravel * reachTravel / v, l.runContact, kMaxLeapStanceFactor * l.runContact);
  auto launch = [&](double flight) {
    l.flight = flight;
    // The parabola from take-off, kLeapTakeOffRiseMetres up, to the run's touch-down height.
    l.vOut = 0.5 * kGravity * l.flight - kLeapTakeOffRiseMetres / l.flight;
    l.vLand = kGravity * l.flight - l.vOut;
    l.contact = l.landingContact = l.runContact;
    while (peakContactAcceleration(l.contact, l.vIn, l.vOut, kLeapTakeOffRiseMetres) > kMaxLegThrustMs2 && l.contact < longestStance)
      l.contact += 0.005;
    while (peakContactAcceleration(l.landingContact, l.vLand, l.vIn) > kMaxLegThrustMs2 && l.landingContact < longestStance)
      l.landingContact += 0.005;
    return l.contact < longestStance && l.landingContact < longestStance;
  };
  double longest = kMaxLeapFlightSeconds;
  while (longest > shortest && !launch(longest)) longest -= 0.005;
  longest = std::max(longest, shortest);
  launch(std::clamp(carry_.pendingLeap / v, shortest, longest));
  // Landing fast and leaving at the run's speed, the waist may not end its landing stance at the
  // height it landed: the ground cannot pull (the next flight, planFlights, takes it back to the run).
  l.landingRise = nearestPushingRise(l.landingContact, l.vLand, l.vIn, 0.0);
  if (carry_.pendingLeapManner == Manner::kPlain && std::abs(l.flight * v - carry_.pendingLeap) > 1e-6)
    warnings_.push_back({carry_.pendingLeapLine, fmt::format("a running jump of {:.2f} m at {:.1f} km/h is outside what its flight can cover "
                                                             "[{:.2f}, {:.2f}]; using {:.2f}",
                                                             carry_.pendingLeap, s.speedKmh, shortest * v, longest * v, l.flight * v)});
  leaps_.push_back(l);
  s.leap = static_cast<int>(leaps_.size()) - 1;
  carry_.pendingLeap = -1.0;
}

// The stride phase's rate during a leap: the stances slowed to their lengthened durations, the
// flight to carry the swinging leg from one stance to the next in the leap's time.
double Timeline::leapPhaseRate(const MotionState& s, double runRate) const {
  if (s.leap < 0) return runRate;
  const LeapInstance& l = leaps_[static_cast<std::size_t>(s.leap)];
  const double t = s.time - l.takeOff;
  if (t < l.contact) return runRate * l.runContact / l.contact;
  if (t < l.contact + l.flight) return (pi - kTwoPi * l.stanceFraction) / l.flight;
  return runRate * l.runContact / l.landingContact;
}

void Timeline::beginJump(MotionState& s) {
  jumps_.push_back({s.time, carry_.pendingJump, s.position, s.heading});
  s.jump = static_cast<int>(jumps_.size()) - 1;
  carry_.pendingJump = -1.0;
  s.state = Activity::kJumping;
}

// A jump from standing: the fitted jump moves the root; both feet leave their footprints at take-off
// and plant where the model lands them.
void Timeline::stepJump(MotionState& s) {
  const JumpInstance& j = jumps_[static_cast<std::size_t>(s.jump)];
  const double tj = s.time - j.start, length = jumping_.durationSeconds(j.distance);
  const JumpPose pose = jumping_.pose(j.distance, std::min(tj, length));
  s.position = j.from + headingForward(j.heading) * pose.rootForward;
  s.state = Activity::kJumping;
  s.speedKmh = 0.0, s.runWeight = 0.0, s.yawRate = 0.0, s.lean = 0.0, s.forwardAcceleration = 0.0;
  const double takeOff = jumping_.takeOffSeconds(j.distance), landing = takeOff + jumping_.phaseSeconds(kFlight, j.distance);
  if (tj >= takeOff && tj < landing)
    for (int side = 0; side < 2; ++side)
      if (carry_.openStep[side] >= 0) lift(s, footsteps_[static_cast<std::size_t>(carry_.openStep[side])]);
  if (tj >= landing)
    for (int side = 0; side < 2; ++side)
      if (carry_.openStep[side] < 0) {
        const Footprint print = modelFootprint(s, side, j.heading);  // where the model lands it, facing the jump
        plant(s, side, &print);
      }
  if (tj >= length) {
    s.jump = -1;
    if (carry_.resumeAfterJump) carry_.wantRunning = true, carry_.resumeAfterJump = false;
  }
}

void Timeline::simulate(const Checkpoint* from) {
  const auto& events = script_.events;
  const double dt = 1.0 / kStepsPerSecond;
  const bool fixedEnd = script_.settings.duration.has_value();
  duration_ = initialDuration(script_);
  MotionState s;
  std::deque<int> waiting;  // events that arrived while busy
  std::size_t next = 0;
  int first = 0;
  if (from) {
    s = from->state;
    carry_ = from->carry;
    waiting.assign(from->waiting.begin(), from->waiting.end());
    next = from->nextEvent;
    first = from->step;
  } else {
    // Standing at the start, where the script puts the runner: both feet flat where the standing
    // pose has them.
    s.position = {script_.settings.start[0], 0.0, script_.settings.start[1]};
    s.heading = carry_.targetHeading;
    for (int side = 0; side < 2; ++side) {
      const Footprint print = modelFootprint(s, side, s.heading);
      plant(s, side, &print);
    }
  }
  // Step 0 applies the commands at t = 0 without moving anything; each later step integrates dt.
  for (int i = first;; ++i) {
    if (i % kCheckpointSteps == 0) checkpoints_.push_back(checkpoint(i, s, next, waiting));
    const double t = i * dt;
    const double step = i == 0 ? 0.0 : dt;
    if (t > duration_ + 1e-9) {
      // Without a fixed end, a jump or stop under way at the end is allowed to finish.
      const bool settled = s.jump < 0 && carry_.pendingJump < 0 && s.leap < 0 && carry_.pendingLeap < 0 && !carry_.glide.active &&
                           !(s.stepping && !carry_.wantRunning);
      if (fixedEnd && (s.jump >= 0 || s.leap >= 0 || carry_.pendingJump > 0.0 || carry_.pendingLeap > 0.0)) {
        // The film ends in the middle of a jump: say so, on the jump's line, with when it would land.
        double ends = t;
        if (s.jump >= 0)
          ends = jumps_[static_cast<std::size_t>(s.jump)].start + jumping_.durationSeconds(jumps_[static_cast<std::size_t>(s.jump)].distance);
        if (s.leap >= 0) {
          const LeapInstance& l = leaps_[static_cast<std::size_t>(s.leap)];
          ends = l.takeOff + l.contact + l.flight + l.landingContact;
        }
        const int line = s.event >= 0 ? events[static_cast<std::size_t>(s.event)].line : 0;
        warnings_.push_back({line, ends > t ? fmt::format("the jump is cut by duration = {} s (it lands and recovers by {:.2f} s)", duration_, ends)
                                            : fmt::format("the jump is cut by duration = {} s (it has not begun)", duration_)});
      }
      if (fixedEnd || (settled && waiting.empty() && next >= events.size())) break;
      // A safety net: a motion that never settles (no model file the loader accepts does that) must
      // not simulate for ever.
      if (t > duration_ + 1e-9 && t > kMaxUnsettledSeconds + (events.empty() ? 0.0 : events.back().time))
        throw UserError(SourceLocation{script_.file, events.empty() ? 0 : events.back().line, 0, {}},
                        fmt::format("the motion has not come to rest {} s after the last command: give a duration", kMaxUnsettledSeconds));
      duration_ = t;
    }
    s.time = t;
    // During a jump (or while stopping for one) and a stop's last steps, commands wait, in order.
    auto busy = [&] { return s.jump >= 0 || carry_.pendingJump > 0.0 || carry_.glide.active || s.leap >= 0 || carry_.pendingLeap > 0.0; };
    while (!waiting.empty() && !busy()) {
      const ScriptEvent& e = events[static_cast<std::size_t>(waiting.front())];
      // Later than asked, as a clamped jump is otherwise than asked: say so, and when.
      if (t > e.time + kReportedWaitSeconds) {
        const char* what = carry_.waitingFor == Wait::kJump   ? "the jump to land"
                           : carry_.waitingFor == Wait::kLeap ? "the running jump to land"
                                                              : "the stop's last steps";
        warnings_.push_back({e.line, fmt::format("waited for {}: takes effect at {:.2f} s", what, t)});
      }
      apply(e, s, waiting.front());
      waiting.pop_front();
    }
    while (next < events.size() && events[next].time <= t + 1e-9) {
      if (busy() || !waiting.empty())
        waiting.push_back(static_cast<int>(next));
      else
        apply(events[next], s, static_cast<int>(next));
      ++next;
    }
    if (!waiting.empty())
      carry_.waitingFor = s.jump >= 0 || carry_.pendingJump > 0.0 ? Wait::kJump : s.leap >= 0 || carry_.pendingLeap > 0.0 ? Wait::kLeap : Wait::kStop;

    if (s.jump < 0 && carry_.pendingJump > 0.0 && !s.stepping && !carry_.glide.active) beginJump(s);
    if (s.jump >= 0) {
      stepJump(s);
      steps_.push_back(s);
      continue;
    }

    const double v = s.speedKmh / 3.6;
    const glm::dvec3 forward = headingForward(s.heading);
    if (carry_.glide.active) {
      const double tg = t - carry_.glide.start;
      const Quintic path(carry_.glide.from, carry_.glide.velocity, carry_.glide.acceleration, carry_.glide.to, carry_.glide.seconds);
      s.position = path.position(tg);
      s.speedKmh = glm::length(path.velocity(tg)) * 3.6;
      s.forwardAcceleration = glm::dot(path.acceleration(tg), forward);
      s.runWeight = carry_.glide.fromWeight * (1.0 - smoothstep(tg / carry_.glide.seconds));
      if (s.stepping) s.phase += running_.omega(modelSpeed(s.speedKmh)) * step;
      if (tg >= carry_.glide.seconds && !s.stepping) {
        carry_.glide = Glide{};
        s.speedKmh = 0.0, s.forwardAcceleration = 0.0, s.runWeight = 0.0;
      }
    } else {
      if (!s.stepping && carry_.wantRunning) {
        // A start: the left foot steps off first, as its stance ends, while the right stays planted
        // until the left has landed (104_06 does the same).
        s.stepping = true;
        s.phase = kTwoPi * stanceFraction(s.speedKmh) - pi;
        carry_.startedAt = t;
      }
      // Speed: towards the target with bounded acceleration and jerk. Stopping brakes to just below
      // the speed at which the last steps are planted.
      // With jerk J, bringing an acceleration a back to 0 changes the speed by a²/2J: so the
      // acceleration stays at its limit while more than that is left to go, and tapers after.
      const double target = s.leap >= 0 ? v : carry_.wantRunning ? carry_.targetSpeed / 3.6 : (s.stepping ? 0.9 * kGatherSpeedMs : 0.0);
      const double error = target - v;
      const double wanted =
          std::copysign(std::min(error > 0.0 ? kMaxAccelerationMs2 : carry_.brakingMs2, std::sqrt(2.0 * kMaxJerkMs3 * std::abs(error))), error);
      double& acceleration = s.forwardAcceleration;  // the controller's state is the state's
      acceleration = approach(acceleration, wanted, kMaxJerkMs3 * step);
      double nv = v + acceleration * step;
      if (nv < 0.0) nv = 0.0, acceleration = 0.0;
      s.speedKmh = nv * 3.6;
      if (s.stepping) {
        s.phase += leapPhaseRate(s, running_.omega(modelSpeed(s.speedKmh))) * step;
        s.runWeight = smootherstep((t - carry_.startedAt) / kStartBlendSeconds);
      }
      s.position += forward * (nv * step);
    }

    // Heading: only while stepping (a standing turn waits for the feet to step).
    {
      const double vms = s.speedKmh / 3.6;
      const double maxRate = std::min(radians(kMaxYawDegPerS), kMaxLateralAccelerationMs2 / std::max(vms, 0.1));
      // The lean, tan⁻¹(v·ψ̇/g), changes at about v·ψ̈/g: bounding ψ̈ bounds the roll rate.
      const double maxYawAcceleration = radians(kMaxRollDegPerS) * kGravity / std::max(vms, 0.5);
      // Turning waits while the feet do not step, through a stop's last steps and in a leap.
      const double toGo = carry_.targetHeading - s.heading;
      const double remaining = s.stepping && !carry_.glide.active && s.leap < 0 ? toGo : 0.0;
      // A turn slows its yaw at no more than kTurnEasingRadPerS2, so that it ends gently and a small
      // turn never reaches the rate (and lean) of a large one.
      const double magnitude = std::min(maxRate, std::sqrt(2.0 * std::min(kTurnEasingRadPerS2, maxYawAcceleration) * std::abs(remaining)));
      s.yawRate = approach(s.yawRate, std::copysign(magnitude, remaining), maxYawAcceleration * step);
      if (s.stepping && std::abs(toGo) < 1e-6 && std::abs(s.yawRate) < 1e-3) s.yawRate = 0.0, s.heading = carry_.targetHeading;
      s.heading += s.yawRate * step;
      const double lean = std::atan(vms * s.yawRate / kGravity) * s.runWeight;
      s.lean = approach(s.lean, lean, radians(kMaxRollDegPerS) * step);
    }
    if (s.stepping) stepGait(s);

    if (s.leap >= 0)
      s.state = Activity::kJumping;
    else if (carry_.glide.active || (s.stepping && !carry_.wantRunning))
      s.state = Activity::kStopping;
    else if (!s.stepping)
      s.state = Activity::kStanding;
    else
      s.state = std::abs(s.yawRate) > radians(1.0) ? Activity::kTurning : Activity::kRunning;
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
  if (b.phase >= s.phase) s.phase = lerp(s.phase, b.phase, w);  // a start resets the phase: no blend across it
  s.heading = lerp(s.heading, b.heading, w);
  s.yawRate = lerp(s.yawRate, b.yawRate, w);
  s.lean = lerp(s.lean, b.lean, w);
  s.forwardAcceleration = lerp(s.forwardAcceleration, b.forwardAcceleration, w);
  s.position = s.position + (b.position - s.position) * w;
  return s;
}

}  // namespace hashire::motion
