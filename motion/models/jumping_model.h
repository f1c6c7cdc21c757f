#pragma once
// The jumping model: the paper's eq. (3)–(6). Jumps are not periodic, so each angle is linear in
// the jump distance d at each instant of a normalised jump time τ: θi(d, τ) = αi(τ)·d + βi(τ),
// fitted by least squares over clips (eq. 4–5) and evaluated at any d (eq. 6). Time is warped
// piecewise-linearly so that the jump's events coincide across clips; phase k spans τ ∈ [k, k+1]:
// 0 the countermovement down to the lowest crouch, 1 the push-off to take-off, 2 the flight, 3 the
// landing and recovery. Each phase lasts a duration linear in d. The root follows the same law.
// Both sides move together (the capture has the right side only).

#include <vector>

#include "motion/angles.h"
#include "motion/models/running_model.h"  // Linear

namespace hashire::motion {

enum JumpPhase { kCountermovement = 0, kPushOff, kFlight, kLanding, kJumpPhaseCount };

struct JumpingModelParameters {
  std::array<Linear, kJumpPhaseCount> phaseSeconds{};   // duration of each phase, in d (metres)
  std::vector<double> tau;                              // sample positions in [0, kJumpPhaseCount], increasing
  std::array<std::vector<Linear>, kAngleCount> angles;  // [angle][sample]: α·d + β, degrees
  std::vector<Linear> rootForward;                      // [sample]: metres along the jump from the root's start
  std::vector<Linear> rootHeight;                       // [sample]: above the ground, in leg lengths (hip to ankle)
  double minDistance = 0.0, maxDistance = 0.0;          // valid d (metres)
};

struct JumpPose {
  Angles angles{};
  double rootForward = 0.0;  // metres
  double rootHeight = 0.0;   // leg lengths
};

// The laws at normalised time τ (no durations involved): what the model says about a clip's
// resampled curves whatever the phases' lengths.
JumpPose evaluateAtTau(const JumpingModelParameters& p, double d, double tau);

class JumpingModel {
 public:
  explicit JumpingModel(JumpingModelParameters p);  // throws std::invalid_argument if inconsistent

  const JumpingModelParameters& parameters() const { return p_; }
  double phaseSeconds(int phase, double d) const { return p_.phaseSeconds[phase](d); }
  double durationSeconds(double d) const;
  // Seconds from the start of the jump to take-off.
  double takeOffSeconds(double d) const { return phaseSeconds(kCountermovement, d) + phaseSeconds(kPushOff, d); }
  // The normalised time of `seconds` since the jump began, clamped to [0, kJumpPhaseCount].
  double tauAt(double d, double seconds) const;
  JumpPose pose(double d, double seconds) const;
  JumpPose poseAtTau(double d, double tau) const;
  double minDistance() const { return p_.minDistance; }
  double maxDistance() const { return p_.maxDistance; }

 private:
  JumpingModelParameters p_;
};

}  // namespace hashire::motion
