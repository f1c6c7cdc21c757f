#pragma once
// What a biomechanics teacher reads off a gait: cadence, stride and step length, flight and contact
// times, and the range of every segment angle, for steady running at one speed and for one jump. The
// figures are `hashire analyze`'s (motion_analysis.h) on the motion the renderer draws: a script
// that runs at the speed (its start left out) or jumps the distance, so that a sweep's table
// describes the film it sits beside.

#include <array>

#include "motion/angles.h"
#include "motion/body/skeleton.h"
#include "motion/models/jumping_model.h"
#include "motion/models/running_model.h"

namespace hashire::motion {

struct RunningMetrics {
  double speedKmh = 0.0;
  double cadenceStepsPerMinute = 0.0;
  double strideLengthM = 0.0, stepLengthM = 0.0;
  double strideSeconds = 0.0;
  double flightSecondsPerStride = 0.0;           // both flights of the cycle together
  double contactSecondsPerStep = 0.0;            // one foot's stance
  std::array<AngleRange, kAngleCount> ranges{};  // right side, as drawn (legs on their footprints)
};

struct JumpMetrics {
  double distanceM = 0.0;
  double durationSeconds = 0.0;  // the model's whole jump, crouch to recovery
  double flightSeconds = 0.0;    // both feet off the ground
  double peakWaistRiseM = 0.0;   // above the standing waist height
  std::array<AngleRange, kAngleCount> ranges{};
};

// Steady running: the script `speed = v, 0 走れ`, measured from kSteadyAfterSeconds.
constexpr double kSteadyAfterSeconds = 2.5;
RunningMetrics runningMetrics(const RunningModel& running, const JumpingModel& jumping, double bodyHeight, double speedKmh);
JumpMetrics jumpMetrics(const RunningModel& running, const JumpingModel& jumping, double bodyHeight, double distance);

// The eight sagittal angles of one side of a drawn body, measured as for a capture: each segment
// against the vertical (or the foot's sole against the horizontal) in the plane of `forward`.
Angles drawnAngles(const SideMarkers& side, const LegPose& leg, const BodyDimensions& body, const PelvisFrame& pelvis);

}  // namespace hashire::motion
