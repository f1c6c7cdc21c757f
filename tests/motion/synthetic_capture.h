#pragma once
// BVH text for a planar runner whose eight sagittal angles follow known functions of time: a CMU-named
// skeleton travelling along +X, every chain joint rotating about Z only, so that each segment's world
// direction is exactly the angle asked for. Used to prove that analysis and fitting recover what
// generated the motion.

#include <functional>
#include <string>

#include <fmt/format.h>

#include "motion/angles.h"

namespace hashire::testing {

struct SyntheticRun {
  std::function<motion::Angles(double t)> right, left;  // degrees
  double speedMs = 3.0;
  std::function<double(double t)> waistHeight = [](double) { return 0.9; };
  std::function<double(double t)> forward;  // root x (m); default speedMs·t
  double seconds = 2.5, fps = 120.0;
};

inline std::string synthesiseBvh(const SyntheticRun& run) {
  using namespace hashire::motion;
  // Lengths (m) and half widths; arbitrary but human-like.
  const double thigh = 0.42, shank = 0.42, foot = 0.15, trunk = 0.5, neck = 0.09, head = 0.22, upper = 0.3, fore = 0.25;
  std::string h = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n";
  auto leg = [&](const char* side, double z) {
    h += fmt::format(
        " JOINT {0}UpLeg\n {{\n  OFFSET 0 0 {1}\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "  JOINT {0}Leg\n  {{\n   OFFSET 0 {2} 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "   JOINT {0}Foot\n   {{\n    OFFSET 0 {3} 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "    JOINT {0}ToeBase\n    {{\n     OFFSET {4} 0 0\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "     End Site\n     {{\n      OFFSET 0.05 0 0\n     }}\n    }}\n   }}\n  }}\n }}\n",
        side, z, -thigh, -shank, foot);
  };
  leg("Right", 0.09);
  leg("Left", -0.09);
  h += fmt::format(
      " JOINT Spine\n {{\n  OFFSET 0 0 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "  JOINT Spine1\n  {{\n   OFFSET 0 {} 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "   JOINT Head\n   {{\n    OFFSET 0 {} 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
      "    End Site\n    {{\n     OFFSET 0 {} 0\n    }}\n   }}\n",
      trunk, neck, head);
  auto arm = [&](const char* side, double z) {
    h += fmt::format(
        "   JOINT {0}Arm\n   {{\n    OFFSET 0 0 {1}\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "    JOINT {0}ForeArm\n    {{\n     OFFSET 0 {2} 0\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "     JOINT {0}Hand\n     {{\n      OFFSET 0 {3} 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "      End Site\n      {{\n       OFFSET 0 -0.08 0\n      }}\n     }}\n    }}\n   }}\n",
        side, z, -upper, -fore);
  };
  arm("Right", 0.2);
  arm("Left", -0.2);
  h += "  }\n }\n}\n";
  const int frames = static_cast<int>(run.seconds * run.fps);
  h += fmt::format("MOTION\nFrames: {}\nFrame Time: {:.9f}\n", frames, 1.0 / run.fps);
  // World rotations about Z: "down" segments θ, "up" segments −θ, the foot θ (toe up); each joint's
  // local rotation is its world rotation minus its parent's.
  for (int f = 0; f < frames; ++f) {
    const double t = f / run.fps;
    const Angles r = run.right(t), l = run.left(t);
    h += fmt::format("{:.9f} {:.9f} 0 0 0 0", run.forward ? run.forward(t) : run.speedMs * t, run.waistHeight(t));
    for (const Angles* a : {&r, &l}) {
      const Angles& x = *a;
      h += fmt::format(" {:.9f} 0 0 {:.9f} 0 0 {:.9f} 0 0 0 0 0", x[kThigh], x[kShank] - x[kThigh], x[kFoot] - x[kShank]);
    }
    const Angles& x = r;  // trunk, neck and head: one chain, driven by the right side's angles
    h += fmt::format(" {:.9f} 0 0 {:.9f} 0 0 {:.9f} 0 0", -x[kTrunk], -x[kNeck] + x[kTrunk], -x[kHead] + x[kNeck]);
    for (const Angles* a : {&r, &l}) h += fmt::format(" {:.9f} 0 0 {:.9f} 0 0 0 0 0", (*a)[kUpperArm] + x[kNeck], (*a)[kForearm] - (*a)[kUpperArm]);
    h += "\n";
  }
  return h;
}

}  // namespace hashire::testing
