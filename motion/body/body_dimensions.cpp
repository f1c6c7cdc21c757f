#include "motion/body/body_dimensions.h"

#include <cmath>

#include <fmt/format.h>

#include "base/user_error.h"

namespace hashire::motion {

BodyDimensions BodyDimensions::fromHeight(double H) {
  if (!std::isfinite(H) || H < 0.5 || H > 2.5)
    throw UserError(SourceLocation{{}, 0, 0, "body_height"}, fmt::format("must be between 0.5 and 2.5 m (got {})", H));
  BodyDimensions b;
  b.height = H;
  b.trunk = (0.818 - 0.530) * H;  // hip centre to shoulder centre
  b.neck = (0.870 - 0.818) * H;   // shoulder centre to the head joint (chin level)
  b.head = (1.000 - 0.870) * H;   // head joint to the top of the head
  b.upperArm = 0.186 * H;
  b.forearm = 0.146 * H;
  b.hand = 0.108 * H;
  b.thigh = (0.530 - 0.285) * H;
  b.shank = (0.285 - 0.039) * H;
  b.ankleHeight = 0.039 * H;
  b.ankleToToe = 0.152 * H * 0.75;  // the toe marker sits at the ball of the foot
  b.heelBehindAnkle = 0.152 * H * 0.25;
  b.shoulderHalfWidth = 0.112 * H;
  b.hipHalfWidth = 0.053 * H;
  b.trunkRadius = 0.076 * H;
  b.neckRadius = 0.029 * H;
  b.headRadius = 0.065 * H;
  b.upperArmRadius = 0.026 * H;
  b.forearmRadius = 0.021 * H;
  b.handRadius = 0.025 * H;
  b.thighRadius = 0.038 * H;
  b.shankRadius = 0.029 * H;
  b.footRadius = 0.022 * H;  // ≈ the ankle height: the sole touches the ground in stance
  b.pelvisRadius = 0.047 * H;
  b.shoulderRadius = 0.029 * H;
  return b;
}

}  // namespace hashire::motion
