#pragma once
// Our body as a BVH skeleton, so that Blender and other tools can take the generated motion. Bone
// lengths are fixed (BodyDimensions), and every joint lands exactly where markers() puts its point.
//
// The body model is two sagittal halves (skeleton.h): each side has its own trunk, neck and head
// angle, and while running the two differ by several degrees (the left side is half a stride later),
// so no single rigid trunk or head carries both sides' shoulders and head markers. The skeleton
// therefore keeps each half whole, both rooted at the waist:
//
//   Hips (root: the waist, 6 channels)
//   ├─ RightUpLeg ─ RightLeg ─ RightFoot ─┬─ RightHeel (at the ankle) ─ End Site (the heel)
//   │                                     └─ RightToeBase (the ball) ─ End Site (the toes' tip)
//   ├─ LeftUpLeg  ─ LeftLeg  ─ LeftFoot  …  (as the right)
//   ├─ RightSpine (at the waist) ─┬─ RightNeck (shoulder centre) ─ RightHead (chin level) ─ End Site (top)
//   │                             └─ RightArm (shoulder) ─ RightForeArm ─ RightHand (wrist) ─ End Site (fingertips)
//   └─ LeftSpine …                  (as the right)
//
// Standing and jumping, both sides take the same angles and the two spines, necks and heads
// coincide. The rest pose (all offsets) is markers() of the pose with every angle 0 — upright, arms
// and legs straight down, feet flat and forward — facing +X with the right side at +Z, in metres.
// Root channels: Xposition Yposition Zposition Zrotation Xrotation Yrotation; every other joint:
// Zrotation Xrotation Yrotation (ZXY, the rotation R = Rz·Rx·Ry). The upper body's sagittal angles
// are rotations about the body's lateral axis, each joint's local Z, so there only Z is non-zero. The
// legs are written from where they are in the world (inverse kinematics places them on footprints,
// out of the sagittal plane): any rotation, the knee's hinge kept as each leg segment's local Z. The
// heel and the ball are rigid on the foot (Heel's and ToeBase's rotations are always 0), as in
// hashire's capsule foot. Every joint has at most one End Site, and then no other child.

#include "motion/body/body_dimensions.h"
#include "motion/body/skeleton.h"
#include "motion/bvh/bvh.h"

namespace hashire::motion {

// Where the points markers() places are in the skeleton: indices into BvhBody::clip.joints.
struct BvhSideJoints {
  int hipJoint = -1, knee = -1, ankle = -1;                           // UpLeg, Leg, Foot
  int heelJoint = -1, heel = -1;                                      // Heel (at the ankle), its End Site (the heel point)
  int toe = -1, tip = -1;                                             // ToeBase (the ball), its End Site
  int spine = -1, shoulderCentre = -1, headJoint = -1, headTop = -1;  // Spine (at the waist), Neck, Head, its End Site
  int shoulder = -1, elbow = -1, wrist = -1, fingertips = -1;         // Arm, ForeArm, Hand, its End Site
};

struct BvhBody {
  BvhClip clip;  // the hierarchy; appendBvhFrame adds frames
  int waist = 0;
  BvhSideJoints right, left;
};

BvhBody bvhBody(const BodyDimensions& body);

// Appends one frame of `pose` to bvh.clip. Every Euler angle is unwrapped against the previous
// frame, so that a turn past ±180° stays a smooth curve in an animation editor.
void appendBvhFrame(BvhBody& bvh, const BodyPose& pose, const BodyDimensions& body);

}  // namespace hashire::motion
