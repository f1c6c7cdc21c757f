#pragma once
// Turns a command script into motion: a state machine (standing, running, turning, stopping,
// jumping) simulated at kStepsPerSecond, from which a pose can be taken at any time (the renderer
// samples shutter open and close). Rules (docs/commands.md):
// - speed moves towards its target at kAccelerationKmhPerS; the stride phase is ∫ω(v)dt, so the pose
//   stays continuous when v changes;
// - standing ↔ running blends over kBlendSeconds; a jump blends in and out of standing over
//   kJumpBlendSeconds; a jump asked for while running first stops, then jumps, then runs on;
// - heading turns towards its target at most kMaxYawDegPerS (a 999° turn takes a while and traces a
//   curve), the body leaning into the turn;
// - commands that arrive during a jump wait until it has landed; speeds and distances are clamped
//   to the models' valid ranges with a warning; no-ops (減速 while standing) are warnings.
// Conventions: heading 0 = +X, counter-clockwise seen from above; the body's right is +Z at heading 0.

#include <string>
#include <vector>

#include "motion/body/model_poses.h"
#include "motion/script/script.h"

namespace hashire::motion {

constexpr double kStepsPerSecond = 240.0;
constexpr double kAccelerationKmhPerS = 6.0;
constexpr double kBlendSeconds = 0.6;
constexpr double kJumpBlendSeconds = 0.3;
constexpr double kMaxYawDegPerS = 120.0;
constexpr double kTurnResponsePerS = 3.0;  // yaw rate = this × remaining angle, up to the maximum
// Above kTurnResponsePerS × kMaxYawDegPerS, so that the rate can always slow down as fast as the
// remaining angle asks it to (no overshoot).
constexpr double kMaxYawAccelerationDegPerS2 = 480.0;
constexpr double kMaxLeanDeg = 25.0;

struct TimelineWarning {
  int line = 0;
  std::string message;
};

// The simulation's state at one instant.
struct MotionState {
  double time = 0.0;
  std::string state = "standing";  // standing, running, turning, stopping, jumping
  double speedKmh = 0.0;           // current running speed (0 while standing or jumping)
  double runWeight = 0.0;          // 0 standing … 1 running
  double phase = 0.0;              // stride phase, radians since the first stride
  double heading = 0.0;            // radians
  double yawRate = 0.0;            // radians per second
  glm::dvec3 position{0.0};        // the waist's ground point (y = 0)
  int jump = -1;                   // index into jumps() while jumping
  int event = -1;                  // the script event most recently applied
};

struct JumpInstance {
  double start = 0.0, distance = 1.0;
  glm::dvec3 from{0.0};
  double heading = 0.0;
};

class Timeline {
 public:
  Timeline(const Script& script, const RunningModel& running, const JumpingModel& jumping);

  double duration() const { return duration_; }
  const std::vector<TimelineWarning>& warnings() const { return warnings_; }
  const Script& script() const { return script_; }
  const BodyDimensions& body() const { return body_; }

  // The state at time t (clamped to [0, duration]), interpolated between simulation steps.
  MotionState stateAt(double t) const;
  // The whole body at time t, in the world.
  BodyPose poseAt(double t) const;

 private:
  void simulate();
  void apply(const ScriptEvent& event, MotionState& s, int index);
  BodyPose poseOf(const MotionState& s) const;

  const Script& script_;
  const RunningModel& running_;
  const JumpingModel& jumping_;
  BodyDimensions body_;
  BodyPose stand_;  // the jumping model's first instant (the capture's quiet stance)
  double duration_ = 0.0;
  std::vector<MotionState> steps_;
  std::vector<JumpInstance> jumps_;
  std::vector<TimelineWarning> warnings_;
  // Targets the commands set.
  double targetSpeed_ = 0.0, targetHeading_ = 0.0;
  bool wantRunning_ = false, resumeAfterJump_ = false;
  double pendingJump_ = -1.0;  // distance of a jump waiting for the stop blend to finish
};

}  // namespace hashire::motion
