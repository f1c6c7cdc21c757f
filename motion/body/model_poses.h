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

// One stride of the running model at a fixed speed for one body, with the root's forward motion
// shaped so that the stance foot stays planted: while a foot's ball is on the ground, the root moves
// exactly as much as the foot moves back relative to it; the flight phases make up the rest, so the
// mean speed is still `speedKmh`. The shaping is a zero-mean offset added to ∫v dt.
class RunningStride {
 public:
  static constexpr int kSamples = 256;
  RunningStride(const RunningModel& model, const BodyDimensions& body, double speedKmh);
  // The pose at stride phase `phase` (radians from the right foot strike); root.x is the offset.
  BodyPose pose(double phase) const;
  double forwardOffset(double phase) const;  // metres, zero mean over the stride

 private:
  const RunningModel& model_;
  const BodyDimensions& body_;
  double speed_;
  std::array<double, kSamples + 1> offset_{};
};

// How far the stance foot slides while running: over one stride at `speedKmh`, sampled at 480 Hz,
// each interval in which a foot's ball (the toe marker's underside) is within 1 cm of the ground is a
// stance; its sliding is how far that point travels horizontally meanwhile (m). A planted foot that
// rolls onto its ball does not move that point; a model whose legs do not match its speed does.
struct StanceSliding {
  int stances = 0;
  double meanMetres = 0.0, maxMetres = 0.0;
};
// `footLock` false measures the raw model (root at constant speed), true the RunningStride.
StanceSliding stanceSliding(const RunningModel& model, const BodyDimensions& body, double speedKmh, bool footLock = true);

}  // namespace hashire::motion
