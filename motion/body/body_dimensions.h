#pragma once
// Segment lengths and limb radii from body height, after the anthropometric table in D. A. Winter,
// "Biomechanics and Motor Control of Human Movement" (4th ed., fig. 4.1): joint heights as fractions
// of the standing height H — shoulder 0.818, hip 0.530, knee 0.285, ankle 0.039, chin 0.870 — and
// segment lengths upper arm 0.186, forearm 0.146, hand 0.108, foot 0.152. Widths between joint
// centres and the radii of the capsules are ours, chosen to match ../shared/bench/pose.json at
// H = 1.70 m (docs/motion.md lists every value).

namespace hashire::motion {

struct BodyDimensions {
  double height = 1.70;  // metres
  // Sagittal chain lengths (m).
  double trunk = 0, neck = 0, head = 0, upperArm = 0, forearm = 0, hand = 0, thigh = 0, shank = 0;
  double ankleHeight = 0;  // ankle joint above the sole when standing
  double ankleToToe = 0, heelBehindAnkle = 0;
  // Lateral offsets of joint centres from the midline (m).
  double shoulderHalfWidth = 0, hipHalfWidth = 0;
  // Capsule radii (m).
  double trunkRadius = 0, neckRadius = 0, headRadius = 0, upperArmRadius = 0, forearmRadius = 0, handRadius = 0, thighRadius = 0, shankRadius = 0,
         footRadius = 0, pelvisRadius = 0, shoulderRadius = 0;

  double legLength() const { return thigh + shank; }  // hip to ankle
  // Throws UserError unless 0.5 m ≤ height ≤ 2.5 m.
  static BodyDimensions fromHeight(double height);
};

}  // namespace hashire::motion
