#pragma once
// Fitting the jumping model: per clip, take-off and landing from the feet, the jump distance, and the
// angles resampled on the normalised jump time; across clips, eq. (4)–(5): at each sample, a least-
// squares line in d.

#include <string>
#include <vector>

#include "motion/capture/sagittal.h"
#include "motion/models/jumping_model.h"

namespace hashire::motion {

// A foot is airborne when its toe is this far above its lowest height in the clip.
constexpr double kAirborneClearance = 0.025;  // metres
constexpr int kSamplesPerJumpPhase = 32;
// The countermovement and recovery phases have no event at their outer ends; they are given these
// durations (shortened to what every clip has captured).
constexpr double kMaxCountermovementSeconds = 1.0, kMaxRecoverySeconds = 1.0;

struct JumpEvents {
  double crouch = 0.0;                  // seconds (clip time): the root's lowest point before take-off
  double takeOff = 0.0, landing = 0.0;  // both toes leave the ground / the first toe returns
  double distance = 0.0;                // metres: ankles' displacement between their last ground contact before
                                        // take-off and their first after landing, along the direction of travel
};

// Throws UserError naming the clip when no flight phase (both feet off the ground) is found.
JumpEvents findJumpEvents(const SagittalClip& clip);

struct JumpClipFit {
  std::string source;
  JumpEvents events;
  double availablePre = 0.0, availablePost = 0.0;  // seconds of capture before the crouch / after landing
  // Filled by fitJumping on the common τ grid:
  std::vector<std::vector<double>> angles;  // [angle][sample]
  std::vector<double> rootForward, rootHeight;
};

JumpClipFit analyseJump(const SagittalClip& clip);

// Resamples every clip on a common grid (durations: the shortest capture before take-off and after
// landing, capped), then fits the laws. Needs at least two clips of different distances.
// `slopeShrink` scales the angles' slopes in d about the clips' mean distance (1: eq. 4–5 as the
// paper has them); the phase durations and the root keep theirs, which physics sets.
JumpingModelParameters fitJumping(std::vector<JumpClipFit>& clips, const std::vector<SagittalClip>& sources, double slopeShrink = 1.0);

// Per-angle RMSE (degrees) of a model at a clip's distance against its resampled angles.
Angles rmse(const JumpingModelParameters& model, const JumpClipFit& clip);

}  // namespace hashire::motion
