// Analysis and event detection on hand-made signals and clips with known answers.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/user_error.h"
#include "motion/fit/fit_jumping.h"
#include "motion/fit/gait_events.h"
#include "motion/fit/harmonic_fit.h"
#include "synthetic_capture.h"

namespace hashire::motion {
namespace {

TEST(GaitEvents, StrikesAndLiftOffsAreInterpolatedThresholdCrossings) {
  // Height 0.5 + 0.5 cos(2πt): minimum 0 at t = 0.5, threshold 0.1 (10 % of the range), crossed
  // downwards where cos(2πt) = −0.8.
  std::vector<double> t, h;
  for (int i = 0; i <= 2000; ++i) t.push_back(i * 0.001), h.push_back(0.5 + 0.5 * std::cos(2 * std::numbers::pi * t.back()));
  const auto strikes = footStrikes(t, h), lifts = footLiftOffs(t, h);
  ASSERT_EQ(strikes.size(), 2u);
  ASSERT_EQ(lifts.size(), 2u);
  const double down = std::acos(-0.8) / (2 * std::numbers::pi);
  EXPECT_NEAR(strikes[0], down, 1e-5);
  EXPECT_NEAR(strikes[1], 1.0 + down, 1e-5);
  EXPECT_NEAR(lifts[0], 1.0 - down, 1e-5);
}

TEST(HarmonicFit, RecoversFrequencyAmplitudesAndPhasesOfSeveralSignals) {
  std::vector<double> t;
  std::vector<std::vector<double>> s(2);
  const double w = 2 * std::numbers::pi * 1.4;
  for (int i = 0; i < 300; ++i) {
    t.push_back(i / 240.0);
    s[0].push_back(30 * std::sin(w * t.back() - 0.7) + 5);
    s[1].push_back(-12 + 8 * std::sin(w * t.back() + 2.0) + 3 * std::cos(2 * w * t.back()));
  }
  const auto fit = fitSharedFrequency(t, s, 2 * std::numbers::pi * 0.8, 2 * std::numbers::pi * 2.2, 2);
  EXPECT_NEAR(fit.omega, w, 1e-6);
  EXPECT_NEAR(fit.series[0].amplitude(), 30, 1e-6);
  EXPECT_NEAR(fit.series[0].phase(), 0.7, 1e-6);
  EXPECT_NEAR(fit.series[0].c, 5, 1e-6);
  EXPECT_NEAR(fit.series[1].amplitude(), 8, 1e-6);
  EXPECT_NEAR(fit.series[1].phase(), -2.0, 1e-6);
  EXPECT_NEAR(fit.series[1].b[1], 3, 1e-6);  // the second harmonic's cosine
  EXPECT_NEAR(fit.rss, 0.0, 1e-9);
}

CaptureSettings metres() {
  CaptureSettings s;
  s.metresPerUnit = 1.0;
  s.skipFrames = 0;
  return s;
}

testing::SyntheticRun walkingInPlace() {
  testing::SyntheticRun r;
  r.right = r.left = [](double t) { return Angles{0, 0, 0, 0, 0, 10 * std::sin(6 * t), 0, -20}; };
  r.speedMs = 0.5;
  return r;
}

TEST(CaptureAnalysis, AMissingJointIsNamed) {
  std::string bvh = testing::synthesiseBvh(walkingInPlace());
  bvh.replace(bvh.find("JOINT Head"), 10, "JOINT Skull");
  try {
    analyseClip(parseBvh(bvh, "noHead.bvh"), metres());
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "noHead.bvh: missing joint 'Head'");
  }
}

TEST(CaptureAnalysis, AClipThatDoesNotTravelHasNoDirection) {
  auto still = walkingInPlace();
  still.speedMs = 0.0;
  try {
    analyseClip(parseBvh(testing::synthesiseBvh(still), "still.bvh"), metres());
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "still.bvh: the root moves only 0.000 m horizontally: no direction of travel");
  }
}

TEST(CaptureAnalysis, TravelDirectionAndSpeedAreMeasured) {
  const auto clip = analyseClip(parseBvh(testing::synthesiseBvh(walkingInPlace()), "w.bvh"), metres());
  EXPECT_NEAR(clip.forward.x, 1.0, 1e-9);
  EXPECT_NEAR(clip.speedKmh, 0.5 * 3.6, 1e-6);
  EXPECT_NEAR(clip.frames[100].angles[kThigh], 10 * std::sin(6 * clip.frames[100].time), 1e-6);
  // The foot is stored as its pitch from flat: this capture's foot never moves, so flat is −20°.
  EXPECT_NEAR(clip.footFlatDeg, -20, 1e-6);
  EXPECT_NEAR(clip.frames[100].angles[kFoot], 0, 1e-6);
}

TEST(JumpEvents, AClipWithoutFlightIsRefused) {
  try {
    findJumpEvents(analyseClip(parseBvh(testing::synthesiseBvh(walkingInPlace()), "nojump.bvh"), metres()));
    FAIL();
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "nojump.bvh: no flight phase found (both feet are never off the ground for three frames)");
  }
}

TEST(JumpEvents, TakeOffLandingAndDistanceOfASyntheticJump) {
  // Stand with straight legs; between t = 1.0 and 1.4 s the whole body rises up to 0.3 m and moves
  // 0.8 m forward; then it stands again.
  testing::SyntheticRun jump;
  jump.right = jump.left = [](double) { return Angles{0, 0, 0, 0, 0, 0, 0, -20}; };
  jump.seconds = 2.5;
  auto u = [](double t) { return std::clamp((t - 1.0) / 0.4, 0.0, 1.0); };
  jump.waistHeight = [u](double t) { return 0.9 + 0.3 * std::sin(std::numbers::pi * u(t)); };
  jump.forward = [u](double t) { return 0.8 * u(t); };
  const auto e = findJumpEvents(analyseClip(parseBvh(testing::synthesiseBvh(jump), "j.bvh"), metres()));
  // Airborne once the feet are 2.5 cm up: 0.3·sin(π·u) = 0.025.
  const double rise = 0.4 * std::asin(0.025 / 0.3) / std::numbers::pi;
  EXPECT_NEAR(e.takeOff, 1.0 + rise, 1.0 / 120);
  EXPECT_NEAR(e.landing, 1.4 - rise, 1.0 / 120);
  EXPECT_NEAR(e.distance, 0.8, 1e-6);
}

}  // namespace
}  // namespace hashire::motion
