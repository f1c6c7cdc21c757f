#pragma once
// Whole-body poses from the fitted models, for a body of given dimensions, at the origin facing +X
// (the timeline moves and turns them). Heights stored in leg lengths become metres for this body,
// and the body is lifted where a foot would go through the ground.

#include <array>

#include "motion/body/skeleton.h"
#include "motion/models/jumping_model.h"
#include "motion/models/running_model.h"

namespace hashire::motion {

// Running at `speedKmh`, stride phase `phase` (radians from the right foot strike); the left side is
// half a stride later. root.x is 0: the caller integrates the distance.
BodyPose runningPose(const RunningModel& model, const BodyDimensions& body, double speedKmh, double phase);

// Jumping `distance` metres, `seconds` after the jump began; root.x is the model's forward travel.
// Both sides take the same angles.
BodyPose jumpingPose(const JumpingModel& model, const BodyDimensions& body, double distance, double seconds);

// Lifts the root so that no foot is below the ground; returns the lift (m, ≥ 0).
double placeOnGround(BodyPose& pose, const BodyDimensions& body);

}  // namespace hashire::motion

namespace hashire::motion {

// The waist's height (m) while running at speed v (km/h) and stride phase, one foot on the ground for
// `stanceFraction` of the stride: a spring–mass bounce from the contact and flight times
// (running_bounce.h), highest mid-flight and falling at g, about a mean that puts the model's foot on
// the ground as it touches down at phase 0.
double runningWaistHeight(const RunningModel& model, const BodyDimensions& body, double v, double stanceFraction, double phase);

}  // namespace hashire::motion
