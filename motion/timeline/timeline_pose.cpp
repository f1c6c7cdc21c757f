// The body at an instant: the models' pose for the simulated state (timeline.cpp), then the legs on
// their footprints by inverse kinematics, the waist lowered wherever a planted foot would be out of
// the leg's reach.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "motion/body/running_bounce.h"
#include "motion/timeline/timeline.h"

namespace hashire::motion {

namespace {

using std::numbers::pi;
// How long after lift-off the swing takes to hand the foot's pitch back to the model.
constexpr double kPitchHandBackSeconds = 0.12;
constexpr double kLiftHandBack = 0.5;    // of the swing
constexpr double kClearanceRise = 0.12;  // of the swing
constexpr double kOpenSwingSeconds = 0.45;

double lerp(double a, double b, double w) { return a + (b - a) * w; }
Angles lerp(const Angles& a, const Angles& b, double w) {
  Angles out{};
  for (int i = 0; i < kAngleCount; ++i) out[i] = lerp(a[i], b[i], w);
  return out;
}
double smootherstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (x * (6.0 * x - 15.0) + 10.0);
}
double angleLerp(double a, double b, double w) {
  double d = std::fmod(b - a, 2.0 * pi);
  if (d > pi) d -= 2.0 * pi;
  if (d < -pi) d += 2.0 * pi;
  return a + d * w;
}

}  // namespace

// The waist's height `tj` seconds into a standing jump of `d` metres: the captured height (shifted
// as the standing pose was to stand on the ground, and blended from and back to standing), except in
// the air, where it follows the parabola gravity gives between its take-off and landing heights. Its
// speed is matched to the parabola's over kJumpTakeOffMatchSeconds before take-off and
// kJumpLandingMatchSeconds after landing.
double Timeline::jumpHeight(double d, double tj) const {
  const double length = jumping_.durationSeconds(d);
  const double lift = stand_.root.y - jumping_.pose(d, 0.0).rootHeight * body_.legLength();
  auto captured = [&](double t) {
    const double w = std::clamp(std::min(t, length - t) / kJumpBlendSeconds, 0.0, 1.0);
    return lerp(stand_.root.y, jumping_.pose(d, t).rootHeight * body_.legLength() + lift, w);
  };
  auto slope = [&](double t) { return (captured(t + 1e-3) - captured(t - 1e-3)) / 2e-3; };
  const double takeOff = jumping_.takeOffSeconds(d), air = jumping_.phaseSeconds(kFlight, d), landing = takeOff + air;
  const double y0 = captured(takeOff), y1 = captured(landing);
  const double v0 = (y1 - y0) / air + 0.5 * kGravity * air;  // up at take-off
  if (tj >= takeOff && tj <= landing) {
    const double t = tj - takeOff;
    return y0 + v0 * t - 0.5 * kGravity * t * t;
  }
  // c(0) = 0 and c'(0) = Δv at the take-off (or landing) end; c and c' are 0 a span T away.
  auto match = [&](double u, double dv, double T) { return dv * T * u * (1.0 - u) * (1.0 - u); };
  if (tj < takeOff && tj > takeOff - kJumpTakeOffMatchSeconds)
    return captured(tj) - match((takeOff - tj) / kJumpTakeOffMatchSeconds, v0 - slope(takeOff - 2e-3), kJumpTakeOffMatchSeconds);
  if (tj > landing && tj < landing + kJumpLandingMatchSeconds)
    return captured(tj) + match((tj - landing) / kJumpLandingMatchSeconds, (v0 - kGravity * air) - slope(landing + 2e-3), kJumpLandingMatchSeconds);
  return captured(tj);
}

// A leap's waist: the take-off contact from the run's landing speed to the launch, ending
// kLeapTakeOffRiseMetres higher; the parabola down to the run's touch-down height; the landing
// contact back to the run's take-off speed, ending as high as a contact that only pushes can.
double Timeline::leapHeight(const LeapInstance& l, double t, double touchDown) const {
  const double tau = t - l.takeOff, rise = kLeapTakeOffRiseMetres;
  if (tau < l.contact) return touchDown + contactHeight(tau, l.contact, l.vIn, l.vOut, rise);
  if (tau < l.contact + l.flight) {
    const double a = tau - l.contact;
    return touchDown + rise + l.vOut * a - 0.5 * kGravity * a * a;
  }
  const double landed = tau - l.contact - l.flight;
  if (landed <= l.landingContact) return touchDown + contactHeight(landed, l.landingContact, l.vLand, l.vIn, l.landingRise);
  const double a = landed - l.landingContact;  // the foot still down: carried on as it took off
  return touchDown + l.landingRise + l.vIn * a - 0.5 * kGravity * a * a;
}

BodyPose Timeline::modelPose(const MotionState& s) const {
  const BodyPose& stand = stand_;
  BodyPose pose;
  double forward = 0.0, height = stand.root.y;
  glm::dvec3 base = s.position;
  double heading = s.heading;
  if (s.jump >= 0) {
    const JumpInstance& j = jumps_[static_cast<std::size_t>(s.jump)];
    const double tj = s.time - j.start, length = jumping_.durationSeconds(j.distance);
    const JumpPose jp = jumping_.pose(j.distance, tj);
    const double w = std::clamp(std::min(tj, length - tj) / kJumpBlendSeconds, 0.0, 1.0);
    pose.right = lerp(stand.right, jp.angles, w);
    pose.left = lerp(stand.left, jp.angles, w);
    height = jumpHeight(j.distance, tj);
    base = j.from;
    heading = j.heading;
    forward = jp.rootForward;
  } else if (s.runWeight > 0.0) {
    const double v = modelSpeed(s.speedKmh);
    const double w = s.runWeight;
    // Slower than the model runs (a start's first steps, a stop's last), the stance lengthens towards
    // a walk's: each side's stride is warped so that the model's stance lasts as long as the feet's,
    // its foot lifting as the planted one does.
    const double duty = stanceFraction(s.speedKmh), modelDuty = running_.stanceFraction(v);
    auto legPhase = [&](double phase) {
      const double turns = std::floor(phase / (2.0 * pi)), u = phase / (2.0 * pi) - turns;
      const double warped = u < duty ? u * modelDuty / duty : modelDuty + (u - duty) * (1.0 - modelDuty) / (1.0 - duty);
      return 2.0 * pi * (turns + warped);
    };
    pose.right = lerp(stand.right, running_.angles(v, legPhase(s.phase)), w);
    pose.left = lerp(stand.left, running_.angles(v, legPhase(s.phase + pi)), w);
    // A spring–mass bounce from the stance and flight times (running_bounce.h): highest mid-flight,
    // falling at g; its mean puts the model's foot on the ground as it touches down.
    const double run = s.leap >= 0 ? leapHeight(leaps_[static_cast<std::size_t>(s.leap)], s.time, runningWaistHeight(running_, body_, v, duty, 0.0))
                                   : runningWaistHeight(running_, body_, v, duty, s.phase);
    height = lerp(stand.root.y, run, w);
    // The captured surge about steady travel: braking in each stance, pushing off after.
    forward = running_.rootSurge(v, s.phase) * body_.legLength() * w;
  } else {
    pose.right = stand.right;
    pose.left = stand.left;
  }
  // Speeding up and braking lean the trunk by tan φ = a/g; the neck and head keep their own angles
  // from the vertical, so the gaze stays level.
  const double trunkLean = std::atan(s.forwardAcceleration / kGravity) * 180.0 / pi;
  pose.right[kTrunk] += trunkLean;
  pose.left[kTrunk] += trunkLean;
  pose.heading = heading;
  pose.lean = s.lean;
  pose.root = base + headingForward(heading) * forward + glm::dvec3(0.0, height, 0.0);
  return pose;
}

LegPose Timeline::plantedFoot(const Footstep& step, const BodyPose& model, double* pitchUsed) const {
  const Angles& a = step.side == 0 ? model.right : model.left;
  double pitch = a[kFoot];
  LegPose foot = footOnPrint(step.print, pitch, body_);
  const glm::dvec3 hip = hipJoint(pelvisFrame(model), body_, step.side);
  // Pushing off behind the hip, a leg that cannot reach lifts its heel further (the ankle turns up
  // and forward about the ball), down to kDeepestPushOffDeg; what is still out of reach the waist
  // comes down for (planRootDrop).
  const bool behind = glm::dot(foot.ankle - hip, headingForward(step.print.yaw)) < 0.0;
  if (behind && pitch > kDeepestPushOffDeg && dropToReach(hip, foot.ankle, body_) > 0.0) {
    double lo = kDeepestPushOffDeg, hi = std::min(pitch, 0.0);  // reachable at lo (if at all), not at hi
    if (dropToReach(hip, footOnPrint(step.print, hi, body_).ankle, body_) > 0.0) {
      for (int i = 0; i < 30; ++i) {
        const double mid = 0.5 * (lo + hi);
        (dropToReach(hip, footOnPrint(step.print, mid, body_).ankle, body_) > 0.0 ? hi : lo) = mid;
      }
      pitch = lo;
    } else {
      pitch = hi;
    }
    foot = footOnPrint(step.print, pitch, body_);
  }
  if (pitchUsed) *pitchUsed = pitch;
  return foot;
}

// Between two footsteps the foot follows the model's swing, corrected from where it lifted off to
// where it will land (a minimum-jerk blend of the two corrections), turning from one footprint's yaw
// to the next's, and kept clear of the ground.
LegPose Timeline::swingingFoot(int side, double t, const BodyPose& model, const PelvisFrame& pelvis) const {
  const Angles& a = side == 0 ? model.right : model.left;
  const LegPose free = legFromAngles(a, pelvis, body_, side);
  const Footstep* before = nullptr;
  const Footstep* after = nullptr;
  for (const Footstep& f : footsteps_) {
    if (f.side != side) continue;
    if (f.up <= t) before = &f;
    if (f.down > t) {
      after = &f;
      break;
    }
  }
  glm::dvec3 correction(0.0);
  double yaw = model.heading, u = 0.5;
  if (before && after) {
    u = (t - before->up) / (after->down - before->up);
    const double w = smootherstep(u);
    // The lift-off correction is handed back within the first kLiftHandBack of the swing, so that
    // the foot swings through as the model swings it (forward, towards the landing), whatever was
    // needed to hold it where it stood.
    correction = before->liftCorrection * (1.0 - smootherstep(u / kLiftHandBack)) + after->landCorrection * w;
    yaw = angleLerp(before->print.yaw, after->print.yaw, w);
  } else if (before) {
    // No landing planned (the motion ends in the air): the correction fades out, and the swing is
    // taken to last as long as a run's (its clearance rising as any swing's).
    const double w = smootherstep((t - before->up) / 0.3);
    correction = before->liftCorrection * (1.0 - w);
    yaw = angleLerp(before->print.yaw, model.heading, w);
    u = std::min(0.5, (t - before->up) / kOpenSwingSeconds);
  }
  double pitch = a[kFoot];
  if (before) pitch += before->liftPitchCorrection * (1.0 - smootherstep((t - before->up) / kPitchHandBackSeconds));
  LegPose foot = footAt(free.ankle + correction, yaw, pitch, body_);
  // Clearance: the sole's lowest point at least kSwingClearanceMetres·q(2 − q) above the ground,
  // q = min(1, x / kClearanceRise), x the fraction of the swing from its nearer end: a running foot
  // leaves and meets the ground briskly (about 2.5 m/s, as the captures' toes do), not skimming it,
  // and without a jolt. A foot that steps from standing or into it (a start's first step, a stop's
  // last) was at rest, so it rises and comes down from rest (a smootherstep over the half swing, no
  // higher than half the step is long), blended by the posture weight at that end.
  const FootMarkers m = footMarkers(foot, body_);
  const double lowest = std::min(m.heel.y, m.toe.y) - body_.footRadius;
  const double x = std::min(std::clamp(u, 0.0, 1.0), 1.0 - std::clamp(u, 0.0, 1.0));
  const double q = std::min(1.0, x / kClearanceRise);
  const Footstep* nearer = u < 0.5 ? before : after;
  const MotionState end = stateAt(nearer ? (u < 0.5 ? nearer->up : nearer->down) : t);
  const double running = end.jump >= 0 ? 1.0 : end.runWeight;  // a jump's feet leave and land moving
  double gentle = kSwingClearanceMetres;
  if (before && after) {
    glm::dvec3 step = after->print.ground - before->print.ground;
    step.y = 0.0;
    gentle = std::min(gentle, 0.5 * glm::length(step));
  }
  const double wanted = lerp(gentle * smootherstep(2.0 * x), kSwingClearanceMetres * q * (2.0 - q), running);
  if (lowest < wanted) foot.ankle.y += wanted - lowest;
  return foot;
}

bool Timeline::outOfReach(const Footstep& step, const BodyPose& model) const {
  double pitch = 0.0;
  const LegPose foot = plantedFoot(step, model, &pitch);
  // A little short of the reach the waist would come down for, so that it need not.
  return pitch <= kDeepestPushOffDeg + 1e-9 &&
         dropToReach(hipJoint(pelvisFrame(model), body_, step.side), foot.ankle, body_, kLiftReachFraction) > 0.0;
}

namespace {

// A per-simulation-step series at time t, interpolated.
double sampleAt(const SharedSeries<double>& series, double t, double duration) {
  if (series.empty()) return 0.0;
  const double x = std::clamp(t, 0.0, duration) * kStepsPerSecond;
  const std::size_t i = std::min(static_cast<std::size_t>(x), series.size() - 1);
  const std::size_t j = std::min(i + 1, series.size() - 1);
  return lerp(series[i], series[j], std::clamp(x - static_cast<double>(i), 0.0, 1.0));
}

}  // namespace

double Timeline::rootDropAt(double t) const { return sampleAt(rootDrop_, t, duration_); }

BodyPose Timeline::poseAt(double t) const {
  const MotionState s = stateAt(t);
  const BodyPose model = modelPose(s);
  const PelvisFrame modelPelvis = pelvisFrame(model);
  BodyPose pose = model;
  // The waist as carried: every flight ballistic (planFlights), lowered where a foot needs it.
  pose.root.y += sampleAt(flightCorrection_, s.time, duration_) - rootDropAt(s.time);
  const PelvisFrame pelvis = pelvisFrame(pose);
  std::array<LegPose, 2> legs;
  for (int side = 0; side < 2; ++side) {
    const Footstep* planted = nullptr;
    for (const Footstep& f : footsteps_)
      if (f.side == side && f.down <= s.time && s.time <= f.up) planted = &f;
    LegPose foot = planted ? plantedFoot(*planted, model) : swingingFoot(side, s.time, model, modelPelvis);
    if (!planted) softReach(hipJoint(pelvis, body_, side), body_, foot);
    // The knee points between where the foot and the body face. The foot's facing is its heading
    // (up × its lateral axis, which stays horizontal), whatever its pitch.
    const glm::dvec3 facing = glm::normalize(glm::cross(glm::dvec3(0.0, 1.0, 0.0), glm::cross(foot.footForward, foot.footUp)));
    const glm::dvec3 pole = facing + pelvis.forward;
    solveLeg(hipJoint(pelvis, body_, side), pole, body_, foot);
    legs[static_cast<std::size_t>(side)] = foot;
  }
  pose.legs = legs;
  return pose;
}

}  // namespace hashire::motion
