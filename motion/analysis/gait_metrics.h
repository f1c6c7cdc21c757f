#pragma once
// What a biomechanics teacher reads off a gait: cadence, stride and step length, flight and contact
// times, and the range of every segment angle, for steady running at one speed and for one jump. The
// figures come from the same poses the renderer draws (RunningStride with its planted feet, the
// jumping model), so a sweep's table describes the film it sits beside.
// Definitions: a stride is one full gait cycle (two steps, right strike to right strike); a foot is
// on the ground while the lowest point of its capsule (heel or ball) is within 1 cm of it; flight is
// when neither foot is.

#include <array>

#include "motion/angles.h"
#include "motion/body/body_dimensions.h"
#include "motion/models/jumping_model.h"
#include "motion/models/running_model.h"

namespace hashire::motion {

struct AngleRange {
  double min = 0.0, max = 0.0;  // degrees, over the cycle or the jump (right side)
};

struct RunningMetrics {
  double speedKmh = 0.0;
  double cadenceStepsPerMinute = 0.0;
  double strideLengthM = 0.0, stepLengthM = 0.0;
  double strideSeconds = 0.0;
  double flightSecondsPerStride = 0.0;  // both flights of the cycle together
  double contactSecondsPerStep = 0.0;   // one foot's stance
  std::array<AngleRange, kAngleCount> ranges{};
};

struct JumpMetrics {
  double distanceM = 0.0;
  double durationSeconds = 0.0;  // the model's whole jump, crouch to recovery
  double flightSeconds = 0.0;    // both feet off the ground
  double peakWaistRiseM = 0.0;   // above the standing waist height
  std::array<AngleRange, kAngleCount> ranges{};
};

RunningMetrics runningMetrics(const RunningModel& model, const BodyDimensions& body, double speedKmh);
JumpMetrics jumpMetrics(const JumpingModel& model, const BodyDimensions& body, double distance);

}  // namespace hashire::motion
