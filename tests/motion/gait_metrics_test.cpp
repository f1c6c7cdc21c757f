// Gait metrics of the committed models' motion as the renderer draws it (a steady run, a standing
// jump): internal consistency (a stride is two contacts plus two flights), the direction of every
// trend a running coach knows, and plausible magnitudes.

#include <gtest/gtest.h>

#include "base/text_file.h"
#include "motion/analysis/gait_metrics.h"
#include "motion/models/model_files.h"
#include "tests/motion/committed_models.h"

namespace hashire::motion {
namespace {

const RunningModel& runModel() { return committedModels().running; }
const JumpingModel& jumpModel() { return committedModels().jumping; }
RunningMetrics runAt(double v) { return runningMetrics(runModel(), jumpModel(), 1.70, v); }

TEST(GaitMetrics, CadenceAndStrideFollowFromTheStridePeriod) {
  for (double v : {10.0, 13.0, 16.0, 19.0}) {
    const RunningMetrics m = runAt(v);
    // Measured from the drawn feet at 240 fps: within a frame of the model's stride.
    EXPECT_NEAR(m.strideSeconds, runModel().strideSeconds(v), 2.0 / 240.0) << v;
    EXPECT_NEAR(m.cadenceStepsPerMinute, 120.0 / m.strideSeconds, 1e-9) << v;
    EXPECT_NEAR(m.strideLengthM, v / 3.6 * m.strideSeconds, 0.02 * m.strideLengthM) << v;
    EXPECT_NEAR(m.stepLengthM * 2.0, m.strideLengthM, 1e-12);
  }
}

TEST(GaitMetrics, AStrideIsTwoContactsAndTwoFlights) {
  for (double v : {10.0, 13.0, 16.0, 19.0}) {
    const RunningMetrics m = runAt(v);
    // Running has no double support, so the parts add up to the cycle (within two frames at each
    // changeover).
    EXPECT_NEAR(2.0 * m.contactSecondsPerStep + m.flightSecondsPerStride, m.strideSeconds, 0.02) << v;
    EXPECT_GT(m.flightSecondsPerStride, 0.0) << v << " km/h: running must have a flight phase";
  }
}

TEST(GaitMetrics, FasterRunningMeansHigherCadenceLongerStridesShorterContacts) {
  RunningMetrics previous = runAt(10.0);
  for (double v = 12.0; v <= 20.0; v += 2.0) {
    const RunningMetrics m = runAt(v);
    EXPECT_GT(m.cadenceStepsPerMinute, previous.cadenceStepsPerMinute) << v;
    EXPECT_GT(m.strideLengthM, previous.strideLengthM) << v;
    EXPECT_LT(m.contactSecondsPerStep, previous.contactSecondsPerStep) << v;
    // The thigh swings further.
    const auto& t = m.ranges[kThigh];
    const auto& p = previous.ranges[kThigh];
    EXPECT_GT(t.max - t.min, p.max - p.min) << v;
    previous = m;
  }
}

TEST(GaitMetrics, MagnitudesAreThoseOfHumanRunners) {
  // Recreational runners at 10-20 km/h: 150-200 steps/min, contact 0.15-0.35 s (e.g. Cavanagh &
  // Kram 1989; Weyand et al. 2000).
  for (double v : {10.0, 15.0, 20.0}) {
    const RunningMetrics m = runAt(v);
    EXPECT_GT(m.cadenceStepsPerMinute, 150.0) << v;
    EXPECT_LT(m.cadenceStepsPerMinute, 200.0) << v;
    EXPECT_GT(m.contactSecondsPerStep, 0.15) << v;
    EXPECT_LT(m.contactSecondsPerStep, 0.35) << v;
  }
}

TEST(GaitMetrics, LongerJumpsFlyLongerAndRiseHigher) {
  JumpMetrics previous = jumpMetrics(runModel(), jumpModel(), 1.70, 0.5);
  EXPECT_GT(previous.flightSeconds, 0.05);
  for (double d = 1.0; d <= 2.0; d += 0.5) {
    const JumpMetrics m = jumpMetrics(runModel(), jumpModel(), 1.70, d);
    EXPECT_GT(m.flightSeconds, previous.flightSeconds) << d;
    EXPECT_GT(m.peakWaistRiseM, previous.peakWaistRiseM) << d;
    EXPECT_LT(m.flightSeconds, m.durationSeconds);
    // Ballistic bound: a flight of T seconds cannot rise the waist more than g T²/8 above take-off
    // plus what the legs extend; a generous 0.5 m of extension.
    EXPECT_LT(m.peakWaistRiseM, 9.81 * m.flightSeconds * m.flightSeconds / 8.0 + 0.5) << d;
    previous = m;
  }
}

}  // namespace
}  // namespace hashire::motion
