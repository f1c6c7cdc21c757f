#pragma once
// What `hashire analyze` measures in a motion, the same code for captures and for generated motion
// (docs/analysis.md has every definition with its threshold):
// - a foot touches the ground while its lowest point is within kTouchMetres of the floor: the lowest
//   of its ankle, ball and toe-tip points, each measured from its own planted height (Floor); a
//   stance is a maximal run of such frames, and gives the contact and flight times;
// - a point is planted while it is within kContactMetres of its planted height; a stance's slide is,
//   for the ankle and the ball each, the largest horizontal distance the point moves from where it
//   was first planted while it stays planted;
// - the GMD foot-skating ratio as korrawe/guided-motion-diffusion computes it;
// - cadence, stride, contact and flight per step, the waist's vertical oscillation and its phase,
//   its horizontal speed within each stride, its vertical acceleration, the trunk's lean and the
//   largest change of any joint's rotation between two frames.

#include <optional>
#include <string>
#include <vector>

#include "motion/analysis/motion_frames.h"

namespace hashire::motion {

constexpr double kContactMetres = 0.01;
// Captured joints are not rigid on the floor: the ball of a running foot is 2–4 cm up while the toes
// still push (09_01), so a 1 cm rule would halve the contact time.
constexpr double kTouchMetres = 0.03;
// A capture's planted foot can rise past kTouchMetres for a frame or two (09_01): a lift shorter than
// this between two touches is bridged.
constexpr double kMinLiftSeconds = 0.025;
// Velocities and accelerations are central differences over this span (at least one frame each
// side): 120 Hz capture noise would swamp a one-frame second difference.
constexpr double kDifferenceSeconds = 0.025;
// Steps and strides longer than these are pauses (standing), not gait; a step shorter than
// kMinStepSeconds is two feet landing together (a jump), not a step.
constexpr double kMaxStepSeconds = 1.0, kMaxStrideSeconds = 2.0, kMinStepSeconds = 0.12;
// A capture's floor under each foot point: its lowest height within this time either side.
constexpr double kFloorWindowSeconds = 0.6;

struct StanceReport {
  int side = 0;                                           // 0 right, 1 left
  double start = 0.0, end = 0.0;                          // seconds: first and last frame in contact
  bool whole = false;                                     // neither end is cut by the clip's start or end
  bool planted = false;                                   // the ankle or the ball was planted at some point
  double ankleSlide = 0.0, ballSlide = 0.0, slide = 0.0;  // metres; slide = the larger
  glm::dvec3 ballAtTouch{0.0};                            // where the ball was when the stance began
};

struct StepReport {
  double start = 0.0, seconds = 0.0;             // from one foot's strike to the other's
  double flightSeconds = 0.0;                    // neither foot in contact
  double waistRange = 0.0;                       // highest minus lowest waist height (m)
  std::optional<double> waistFlightMinusStance;  // mean waist height in flight minus in contact (m)
  double highestAt = 0.0;                        // when the waist is highest, as a fraction of the step
};

struct StrideReport {
  int side = 0;
  double start = 0.0, seconds = 0.0, length = 0.0;         // strike to strike of one foot; ball to ball (m)
  double meanSpeed = 0.0, minSpeed = 0.0, maxSpeed = 0.0;  // waist, horizontal (m/s)
};

struct SeriesPoint {
  double time = 0.0;
  double waistHeight = 0.0, waistSpeed = 0.0, waistVerticalAcceleration = 0.0;  // m, m/s, m/s²
  double clearance[2] = {0.0, 0.0};                                             // each foot's lowest point above the floor (m)
  bool contact[2] = {false, false};
  double trunkForwardDeg = 0.0, trunkLateralDeg = 0.0;
};

struct MotionReport {
  std::string source;
  double fps = 0.0, duration = 0.0;
  int frames = 0;
  Floor floor;
  std::vector<StanceReport> stances;
  std::vector<StepReport> steps;
  std::vector<StrideReport> strides;
  // Over whole stances:
  double slideMean = 0.0, slideMax = 0.0;
  int unplantedStances = 0;           // touched the ground (a scuff) without planting ankle or ball
  double skatingRatio = 0.0;          // GMD's, 0..1
  std::optional<double> penetration;  // deepest point of a foot below the ground (m), exact floors only
  // Over steps and strides (0 when there are none):
  double cadence = 0.0;         // steps per minute
  double strideLength = 0.0;    // m
  double contactSeconds = 0.0;  // mean whole stance
  double flightSeconds = 0.0;   // mean per step
  int stepsWithFlight = 0;
  double waistRange = 0.0;                                                        // mean per step (m)
  std::optional<double> waistFlightMinusStance;                                   // mean over steps with a flight (m)
  double waistHighestAt = 0.0;                                                    // mean fraction of the step
  double waistSpeedDeviation = 0.0;                                               // largest |speed/mean − 1| within any stride
  double waistVerticalAccelerationMin = 0.0, waistVerticalAccelerationMax = 0.0;  // m/s², whole clip
  double trunkForwardMeanDeg = 0.0, trunkForwardMinDeg = 0.0, trunkForwardMaxDeg = 0.0, trunkLateralMaxDeg = 0.0;
  double largestJointChangeDeg = 0.0;  // per frame, at the clip's own rate
  std::string largestJointChangeJoint;
  double largestJointChangeTime = 0.0;
  std::vector<SeriesPoint> series;
};

MotionReport analyseMotion(const MotionFrames& motion);

// The korrawe/guided-motion-diffusion foot-skating ratio (data_loaders/humanml/utils/metrics.py,
// calculate_skating_ratio): the balls of the feet resampled at 20 fps, heights above the lowest ball
// height in the clip (HumanML3D's floor is its lowest joint); a frame skates when a foot is below
// 5 cm in it and the next, and moves faster than 0.5 m/s horizontally both in that frame and on
// average over a centred window of 5 frames (zero-padded); the ratio is of frames where either foot
// skates.
double gmdSkatingRatio(const MotionFrames& motion);

}  // namespace hashire::motion
