// BVH synthesised from known running-model parameters at three speeds is analysed and fitted back:
// amplitudes, offsets, ω and relative phases within 0.1° (and 0.1 %), speeds within 1 %. The foot's
// angle is stored as its pitch from flat (sagittal.h): its offsets are compared with the capture's
// flat angle added back.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "base/user_error.h"
#include "motion/fit/fit_running.h"
#include "synthetic_capture.h"

namespace hashire::motion {
namespace {

// The truth: every parameter linear in v (km/h), as eq. (2).
struct Truth {
  Angles amplitude, offset, phase;  // deg, deg, rad at v = 0
  Angles amplitudeSlope, offsetSlope, phaseSlope;
  double omega0 = 6.5, omegaSlope = 0.15;  // rad/s
  double omega(double v) const { return omega0 + omegaSlope * v; }
  Angles at(double v, double t) const {
    Angles a{};
    for (int i = 0; i < kAngleCount; ++i)
      a[i] = (amplitude[i] + amplitudeSlope[i] * v) * std::sin(omega(v) * t - (phase[i] + phaseSlope[i] * v)) + offset[i] + offsetSlope[i] * v;
    return a;
  }
};

Truth truth() {
  Truth t;
  //           head  neck trunk  arm  fore thigh shank  foot
  t.amplitude = {2.0, 1.5, 2.0, 10.0, 15.0, 25.0, 30.0, 35.0};
  t.amplitudeSlope = {0.1, 0.1, 0.05, 1.0, 1.5, 0.8, 1.2, 1.0};
  t.offset = {5.0, 10.0, 6.0, -25.0, 70.0, 5.0, -45.0, -60.0};
  t.offsetSlope = {-0.2, 0.1, 0.2, -0.5, -1.0, 0.1, -0.3, -0.2};
  t.phase = {1.0, 0.5, -0.2, 1.0, 0.7, -2.0, -1.0, -1.0};
  t.phaseSlope = {0.01, 0.02, -0.01, -0.01, 0.0, 0.005, -0.01, 0.0};
  return t;
}

RunClipFit fitSynthetic(const Truth& truth, double v) {
  testing::SyntheticRun run;
  run.speedMs = v / 3.6;
  const double w = truth.omega(v);
  run.right = [&](double t) { return truth.at(v, t); };
  run.left = [&, w](double t) { return truth.at(v, t + std::numbers::pi / w); };
  run.waistHeight = [w](double t) { return 0.9 + 0.03 * std::sin(2 * w * t); };
  CaptureSettings settings;
  settings.metresPerUnit = 1.0;
  settings.skipFrames = 0;
  return fitRunClip(analyseClip(parseBvh(testing::synthesiseBvh(run), "synthetic.bvh"), settings));
}

TEST(FitRoundTrip, PerClipParametersAreRecovered) {
  const Truth t = truth();
  for (double v : {10.0, 13.0, 16.0}) {
    const RunClipFit fit = fitSynthetic(t, v);
    EXPECT_NEAR(fit.speedKmh, v, 0.01 * v);
    EXPECT_NEAR(fit.sine.omega, t.omega(v), 1e-3 * t.omega(v)) << v;
    for (int i = 0; i < kAngleCount; ++i) {
      EXPECT_NEAR(fit.sine.series[i].amplitude(), t.amplitude[i] + t.amplitudeSlope[i] * v, 0.1) << kAngleNames[i] << " at " << v;
      const double flat = i == kFoot ? fit.footFlatDeg : 0.0;
      EXPECT_NEAR(fit.sine.series[i].c + flat, t.offset[i] + t.offsetSlope[i] * v, 0.1) << kAngleNames[i] << " at " << v;
      // Phases are measured from the detected right foot strike, so compare them relative to the thigh's.
      const double fitted = fit.sine.series[i].phase() - fit.sine.series[kThigh].phase();
      const double expected = (t.phase[i] + t.phaseSlope[i] * v) - (t.phase[kThigh] + t.phaseSlope[kThigh] * v);
      EXPECT_NEAR(std::remainder(fitted - expected, 2 * std::numbers::pi), 0.0, 0.1 * std::numbers::pi / 180.0) << kAngleNames[i] << " at " << v;
    }
  }
}

TEST(FitRoundTrip, LinearLawsAcrossSpeedsAreRecovered) {
  const Truth t = truth();
  std::vector<RunClipFit> clips;
  for (double v : {10.0, 13.0, 16.0}) clips.push_back(fitSynthetic(t, v));
  const RunningModelParameters p = regressRunning(clips, RunningForm::kSine, 1);
  EXPECT_NEAR(p.omega.slope, t.omegaSlope, 1e-3);
  EXPECT_NEAR(p.omega.intercept, t.omega0, 1e-2);
  for (int i = 0; i < kAngleCount; ++i) {
    EXPECT_NEAR(p.amplitude[i].slope, t.amplitudeSlope[i], 0.02) << kAngleNames[i];
    // At an unseen speed, amplitude within 0.1°.
    EXPECT_NEAR(p.amplitude[i](14.5), t.amplitude[i] + t.amplitudeSlope[i] * 14.5, 0.1) << kAngleNames[i];
    if (i == kFoot) {
      // The foot's pitch from flat, with each clip's own flat angle added back. The flat angle is
      // measured per clip (a median over its flat frames), so the line through the pitches misses
      // by that measurement's scatter, a few tenths of a degree.
      for (const auto& c : clips) EXPECT_NEAR(p.offset[i](c.speedKmh) + c.footFlatDeg, t.offset[i] + t.offsetSlope[i] * c.speedKmh, 0.5);
      continue;
    }
    EXPECT_NEAR(p.offset[i].slope, t.offsetSlope[i], 0.02) << kAngleNames[i];
    EXPECT_NEAR(p.offset[i](14.5), t.offset[i] + t.offsetSlope[i] * 14.5, 0.1) << kAngleNames[i];
  }
  // The whole curves: phases are measured from the detected right foot strike, and where the strike
  // falls in the cycle (a threshold crossing of the ankle's height) is not exactly linear in v, so
  // the phase laws leave a residual of a few tenths of a degree; amplitudes and offsets are exact.
  const RunningModel model(p);
  for (const auto& c : clips)
    for (double e : rmse(model, c)) EXPECT_LT(e, 0.5);
}

TEST(FitRoundTrip, ClipsWithoutAStrideAreRefusedWithTheReason) {
  testing::SyntheticRun still;
  still.right = still.left = [](double) { return Angles{0, 0, 0, 0, 0, 0, 0, -20}; };
  still.speedMs = 1.0;
  CaptureSettings settings;
  settings.metresPerUnit = 1.0;
  settings.skipFrames = 0;
  try {
    fitRunClip(analyseClip(parseBvh(testing::synthesiseBvh(still), "still.bvh"), settings));
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), "still.bvh: no right foot strike found (the right ankle never comes down to the ground)");
  }
}

}  // namespace
}  // namespace hashire::motion
