#include "motion/fit/fit_running.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <Eigen/Dense>

#include "base/user_error.h"
#include "motion/fit/gait_events.h"
#include "motion/fit/least_squares.h"

namespace hashire::motion {

namespace {

using std::numbers::pi;
constexpr double kTwoPi = 2.0 * pi;

// Phases are angles: bring each onto the branch nearest the first, so that a line through them
// does not jump by 2π between clips.
std::vector<double> unwrapNear(std::vector<double> phases) {
  for (std::size_t i = 1; i < phases.size(); ++i) phases[i] -= kTwoPi * std::round((phases[i] - phases[0]) / kTwoPi);
  return phases;
}

std::vector<std::vector<double>> angleSignals(const SagittalClip& clip, std::size_t from, std::size_t to) {
  std::vector<std::vector<double>> s(kAngleCount);
  for (std::size_t f = from; f < to; ++f)
    for (int i = 0; i < kAngleCount; ++i) s[i].push_back(clip.frames[f].angles[i]);
  return s;
}

}  // namespace

RunClipFit fitRunClip(const SagittalClip& clip, const std::vector<double>& touchDowns) {
  const auto fail = [&](const std::string& m) { throw UserError(SourceLocation{clip.source, 0, 0, {}}, m); };
  std::vector<double> time, ankle;
  for (const auto& f : clip.frames) time.push_back(f.time), ankle.push_back(f.rightAnkleHeight);
  const auto strikes = touchDowns.empty() ? footStrikes(time, ankle) : touchDowns;
  if (strikes.empty()) fail("no right foot strike found (the right ankle never comes down to the ground)");

  // The stride period from the whole clip first, then whole strides from a strike.
  const double omegaMin = kTwoPi * kMinStrideHz, omegaMax = kTwoPi * kMaxStrideHz;
  const auto all = fitSharedFrequency(time, angleSignals(clip, 0, clip.frames.size()), omegaMin, omegaMax, 1);
  const double duration = time.back();
  double period = kTwoPi / all.omega;
  int strides = static_cast<int>(std::floor(duration / period + 1e-6));
  if (strides < 1) fail(fmt::format("the clip lasts {:.2f} s, less than one stride ({:.2f} s)", duration, period));
  RunClipFit fit;
  fit.source = clip.source;
  fit.speedKmh = clip.speedKmh;
  fit.footFlatDeg = clip.footFlatDeg;
  // The window starts at the first strike that leaves room for whole strides, else ends at the clip's end.
  double start = duration - strides * period;
  for (double s : strikes)
    if (s + strides * period <= duration + 1e-9) {
      start = s;
      break;
    }
  fit.windowStart = std::max(0.0, start);
  fit.windowEnd = fit.windowStart + strides * period;
  fit.strides = strides;
  // The phase reference: the strike nearest the window start.
  fit.strikeTime = *std::min_element(strikes.begin(), strikes.end(),
                                     [&](double a, double b) { return std::abs(a - fit.windowStart) < std::abs(b - fit.windowStart); });

  std::size_t from = 0, to = clip.frames.size();
  while (from < to && time[from] < fit.windowStart - 1e-9) ++from;
  while (to > from && time[to - 1] > fit.windowEnd + 1e-9) --to;
  for (std::size_t f = from; f < to; ++f) fit.time.push_back(time[f] - fit.strikeTime);
  fit.angles = angleSignals(clip, from, to);
  for (std::size_t f = from; f < to; ++f) fit.rootHeight.push_back(clip.frames[f].rootHeight / clip.legLength);
  // The surge: the root's forward position less the straight line through it.
  std::vector<double> forward;
  for (std::size_t f = from; f < to; ++f) forward.push_back(clip.frames[f].rootForward);
  const Linear steady = fitLine(fit.time, forward);
  for (std::size_t s = 0; s < forward.size(); ++s) fit.rootSurge.push_back((forward[s] - steady(fit.time[s])) / clip.legLength);

  fit.sine = fitSharedFrequency(fit.time, fit.angles, omegaMin, omegaMax, 1);
  fit.rootFit = fitAtFrequency(fit.time, {fit.rootHeight}, 2.0 * fit.sine.omega, 1);
  fit.surgeFit = fitAtFrequency(fit.time, {fit.rootSurge}, 2.0 * fit.sine.omega, 1);
  return fit;
}

RunningModelParameters regressRunning(const std::vector<RunClipFit>& clips, RunningForm form, int harmonics, double slopeShrink) {
  if (clips.size() < 2) throw UserError("the running model needs at least two running clips");
  // The angles' laws: the least-squares line with its slope scaled by slopeShrink about the clips'
  // mean (v̄, ȳ); 1 is eq. (2) as the paper has it, 0 a constant.
  auto angleLaw = [&](const std::vector<double>& x, const std::vector<double>& y) {
    const Linear full = fitLine(x, y);
    double xm = 0.0;
    for (double xi : x) xm += xi / static_cast<double>(x.size());
    const double ym = full(xm);
    return Linear{full.slope * slopeShrink, ym - full.slope * slopeShrink * xm};
  };
  RunningModelParameters p;
  p.form = form;
  p.harmonics = form == RunningForm::kSine ? 1 : harmonics;
  std::vector<double> v, omega;
  for (const auto& c : clips) v.push_back(c.speedKmh), omega.push_back(c.sine.omega);
  p.omega = fitLine(v, omega);

  for (int i = 0; i < kAngleCount; ++i) {
    if (form == RunningForm::kSine) {
      std::vector<double> amp, phase, off;
      for (const auto& c : clips) {
        amp.push_back(c.sine.series[i].amplitude());
        phase.push_back(c.sine.series[i].phase());
        off.push_back(c.sine.series[i].c);
      }
      p.amplitude[i] = angleLaw(v, amp);
      p.phase[i] = angleLaw(v, unwrapNear(phase));
      p.offset[i] = angleLaw(v, off);
    } else {
      // Each clip's K harmonics at its own ω; the coefficients are linear in v.
      std::vector<FourierSeries> series;
      for (const auto& c : clips) series.push_back(fitAtFrequency(c.time, {c.angles[i]}, c.sine.omega, p.harmonics).series[0]);
      std::vector<double> off;
      for (const auto& s : series) off.push_back(s.c);
      p.offset[i] = angleLaw(v, off);
      for (int k = 0; k < p.harmonics; ++k) {
        std::vector<double> a, b;
        for (const auto& s : series) a.push_back(s.a[k]), b.push_back(s.b[k]);
        p.sinTerms[i].push_back(angleLaw(v, a));
        p.cosTerms[i].push_back(angleLaw(v, b));
      }
    }
  }
  std::vector<double> rootOff, rootAmp, rootPhase;
  for (const auto& c : clips) {
    rootOff.push_back(c.rootFit.series[0].c);
    rootAmp.push_back(c.rootFit.series[0].amplitude());
    rootPhase.push_back(c.rootFit.series[0].phase());
  }
  p.rootOffset = fitLine(v, rootOff);
  p.rootAmplitude = fitLine(v, rootAmp);
  p.rootPhase = fitLine(v, unwrapNear(rootPhase));
  std::vector<double> surgeSin, surgeCos, stance;
  for (const auto& c : clips) {
    surgeSin.push_back(c.surgeFit.series[0].a[0]), surgeCos.push_back(c.surgeFit.series[0].b[0]);
    stance.push_back(c.stanceFraction);
  }
  p.surgeSin = fitLine(v, surgeSin);
  p.surgeCos = fitLine(v, surgeCos);
  p.stanceFraction = fitLine(v, stance);
  for (int i = 0; i < kAngleCount; ++i) {
    p.capturedRange[i] = {1e30, -1e30};
    for (const auto& c : clips)
      for (double a : c.angles[i])
        p.capturedRange[i].min = std::min(p.capturedRange[i].min, a), p.capturedRange[i].max = std::max(p.capturedRange[i].max, a);
  }

  // Valid speeds: a jog to a fast run, 7–20 km/h, or wider where the captures reach further (from
  // 0.75× the slowest to 1.25× the fastest), cut where ω would reach zero. Outside the captured
  // speeds the laws extrapolate and every angle saturates into its captured range; amplitudes that
  // would cross zero are clamped at 0 when sampled ("no oscillation").
  const auto [vmin, vmax] = std::minmax_element(v.begin(), v.end());
  double lo = std::min(kSlowestRunKmh, 0.75 * *vmin), hi = std::max(kFastestRunKmh, 1.25 * *vmax);
  if (p.omega.slope > 0) lo = std::max(lo, -p.omega.intercept / p.omega.slope + 0.5);
  if (p.omega.slope < 0) hi = std::min(hi, -p.omega.intercept / p.omega.slope - 0.5);
  p.minSpeedKmh = lo;
  p.maxSpeedKmh = hi;
  return p;
}

Angles realVsRealRmse(const RunClipFit& model, const RunClipFit& other, int harmonics) {
  const SharedFrequencyFit own = fitAtFrequency(model.time, model.angles, model.sine.omega, harmonics);
  Angles sum{};
  for (std::size_t s = 0; s < other.time.size(); ++s) {
    const double phase = other.sine.omega * other.time[s];
    for (int i = 0; i < kAngleCount; ++i) {
      const double d = own.series[i](1.0, phase) - other.angles[i][s];
      sum[i] += d * d;
    }
  }
  for (auto& x : sum) x = std::sqrt(x / static_cast<double>(other.time.size()));
  return sum;
}

Angles rmse(const RunningModel& model, const RunClipFit& clip) {
  Angles sum{};
  const double w = model.omega(clip.speedKmh);
  for (std::size_t s = 0; s < clip.time.size(); ++s) {
    const Angles a = model.angles(clip.speedKmh, w * clip.time[s]);
    for (int i = 0; i < kAngleCount; ++i) sum[i] += (a[i] - clip.angles[i][s]) * (a[i] - clip.angles[i][s]);
  }
  for (auto& x : sum) x = std::sqrt(x / static_cast<double>(clip.time.size()));
  return sum;
}

}  // namespace hashire::motion
