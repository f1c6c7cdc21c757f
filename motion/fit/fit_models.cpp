#include "motion/fit/fit_models.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/analysis/motion_analysis.h"

namespace hashire::motion {

namespace {

double meanOf(const Angles& a) {
  double s = 0.0;
  for (double x : a) s += x;
  return s / static_cast<double>(kAngleCount);
}

template <typename Clip>
std::vector<Clip> without(const std::vector<Clip>& clips, const std::vector<std::string>& subjects, const std::string& subject) {
  std::vector<Clip> out;
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (subjects[i] != subject) out.push_back(clips[i]);
  return out;
}

// The mean over subjects of each subject's mean held-out RMSE over its clips.
double meanOverSubjects(const std::vector<ClipReport>& clips) {
  std::map<std::string, std::pair<double, int>> bySubject;
  for (const auto& c : clips) bySubject[c.subject].first += meanOf(c.heldOutRmseDeg), ++bySubject[c.subject].second;
  double sum = 0.0;
  for (const auto& [subject, total] : bySubject) sum += total.first / total.second;
  return bySubject.empty() ? 0.0 : sum / static_cast<double>(bySubject.size());
}

std::vector<std::string> subjectsOf(const std::vector<RunClipFit>& runs) {
  std::vector<std::string> s;
  for (const auto& r : runs) s.push_back(r.subject);
  return s;
}

// Fills per-clip RMSE in sample and held out (the model fitted without the clip's subject) for a
// running form; returns the mean held-out RMSE over subjects.
double reportRunning(const std::vector<RunClipFit>& runs, const std::vector<std::string>& files, RunningForm form, int k, double shrink,
                     const RunningModelParameters& all, ModelProvenance& provenance) {
  const RunningModel model(all);
  const std::vector<std::string> subjects = subjectsOf(runs);
  provenance.clips.clear();
  for (std::size_t c = 0; c < runs.size(); ++c) {
    ClipReport r;
    r.file = files[c];
    r.subject = runs[c].subject;
    r.measure = runs[c].speedKmh;
    r.detail = fmt::format("{} stride(s), {:.3f} s from the right foot strike at {:.3f} s; contact {:.0f} % of the stride", runs[c].strides,
                           runs[c].windowEnd - runs[c].windowStart, runs[c].strikeTime, 100.0 * runs[c].stanceFraction);
    r.rmseDeg = rmse(model, runs[c]);
    const auto others = without(runs, subjects, runs[c].subject);
    std::vector<double> speeds;
    for (const auto& o : others) speeds.push_back(o.speedKmh);
    if (others.size() >= 2 && *std::min_element(speeds.begin(), speeds.end()) < *std::max_element(speeds.begin(), speeds.end())) {
      auto p = regressRunning(others, form, k, shrink);
      p.minSpeedKmh = all.minSpeedKmh, p.maxSpeedKmh = all.maxSpeedKmh;  // evaluated where the clip is
      r.heldOutRmseDeg = rmse(RunningModel(p), runs[c]);
    } else {
      r.heldOutRmseDeg = r.rmseDeg;  // too few other subjects to fit without this one
    }
    provenance.clips.push_back(r);
  }
  provenance.heldOutMeanRmseDeg = meanOverSubjects(provenance.clips);
  return provenance.heldOutMeanRmseDeg;
}

BvhClip loadClip(const ClipManifest& manifest, const ClipEntry& entry) {
  BvhClip bvh = loadBvh((std::filesystem::path(manifest.folder) / entry.file).string());
  if (entry.frameTime > 0.0) bvh.frameTime = entry.frameTime;
  return bvh;
}

MotionReport analyseCapture(const BvhClip& bvh, const CaptureSettings& settings) {
  FramesFromBvh options;
  options.metresPerUnit = settings.metresPerUnit;
  options.skipFrames = settings.skipFrames;
  return analyseMotion(framesFromBvh(bvh, options));
}

// The right foot's touch-downs as `hashire analyze` sees them: phase 0 of the running model is when
// the foot meets the ground, as hashire's feet do.
std::vector<double> rightTouchDowns(const MotionReport& report) {
  std::vector<double> out;
  for (const auto& s : report.stances)
    if (s.side == 0 && s.start > 0.0) out.push_back(s.start);
  return out;
}

// One foot's contact as a fraction of the stride, as `hashire analyze` measures it on the capture's
// own joints: the mean whole stance of either foot over the stride period.
double stanceFraction(const BvhClip& bvh, const MotionReport& report, double strideSeconds) {
  double sum = 0.0;
  int count = 0;
  for (const auto& s : report.stances)
    if (s.whole) sum += s.end - s.start + bvh.frameTime, ++count;
  if (count == 0) throw UserError(SourceLocation{bvh.source, 0, 0, {}}, "no whole stance of either foot: cannot measure the ground contact");
  return sum / count / strideSeconds;
}

// Where a start from standing becomes steady running: the waist's speed over ±0.2 s stays at 90 % or
// more of its mean over the last 0.8 s from then on.
StartReport findSteadyRunning(const SagittalClip& clip, const std::string& file) {
  const auto& f = clip.frames;
  const double dt = clip.frameTime;
  const int h = static_cast<int>(std::lround(0.2 / dt));
  const int n = static_cast<int>(f.size());
  auto speed = [&](int i) {
    const int a = std::max(0, i - h), b = std::min(n - 1, i + h);
    return (f[b].rootForward - f[a].rootForward) / ((b - a) * dt);
  };
  const int last = std::max(0, n - 1 - static_cast<int>(std::lround(0.8 / dt)));
  const double final = (f[n - 1].rootForward - f[last].rootForward) / ((n - 1 - last) * dt);
  StartReport s;
  s.file = file;
  s.steadySpeedKmh = final * 3.6;
  int steady = n - 1;
  while (steady > 0 && speed(steady - 1) >= 0.9 * final) --steady;
  int setOff = 0;
  while (setOff < steady && speed(setOff) < 0.3) ++setOff;
  s.steadyFrom = steady * dt;
  s.setOff = setOff * dt;
  s.accelerationMs2 = s.steadyFrom > s.setOff ? final / (s.steadyFrom - s.setOff) : 0.0;
  for (int i = setOff; i <= steady; ++i) s.maxTrunkLeanDeg = std::max(s.maxTrunkLeanDeg, f[static_cast<std::size_t>(i)].angles[kTrunk]);
  if (s.steadyFrom > clip.frames.back().time - 0.5)
    throw UserError(SourceLocation{clip.source, 0, 0, {}}, "the start never settles into steady running for half a second");
  return s;
}

}  // namespace

FitResults fitModels(const ClipManifest& manifest) {
  FitResults out;
  CaptureSettings settings;
  settings.metresPerUnit = manifest.metresPerUnit;
  settings.skipFrames = manifest.skipFrames;
  std::vector<std::string> jumpFiles, jumpSubjects;
  std::vector<SagittalClip> jumpSources;
  for (const auto& entry : manifest.clips) {
    const BvhClip bvh = loadClip(manifest, entry);
    if (entry.kind == ClipKind::kRunningJump) continue;  // measured by `hashire analyze`; not part of these models
    SagittalClip clip = analyseClip(bvh, settings);
    CaptureSettings clipSettings = settings;
    if (entry.kind == ClipKind::kStart) {
      // Its steady end is one more running clip.
      const StartReport start = findSteadyRunning(clip, entry.file);
      out.starts.push_back(start);
      clipSettings.skipFrames += static_cast<int>(std::lround(start.steadyFrom / bvh.frameTime));
      clip = analyseClip(bvh, clipSettings);
    }
    if (entry.kind == ClipKind::kRun || entry.kind == ClipKind::kStart) {
      const MotionReport report = analyseCapture(bvh, clipSettings);
      RunClipFit run = fitRunClip(clip, rightTouchDowns(report));
      run.subject = entry.subject;
      run.stanceFraction = stanceFraction(bvh, report, 2.0 * std::numbers::pi / run.sine.omega);
      out.runs.push_back(run);
      out.runFiles.push_back(entry.file);
    } else {
      out.jumps.push_back(analyseJump(clip));
      jumpSources.push_back(clip);
      jumpFiles.push_back(entry.file);
      jumpSubjects.push_back(entry.subject);
    }
  }
  if (out.runs.size() < 2) throw UserError(SourceLocation{manifest.folder, 0, 0, {}}, "need at least two running clips");
  if (out.jumps.size() < 2) throw UserError(SourceLocation{manifest.folder, 0, 0, {}}, "need at least two jumping clips");

  // The paper's sine: eq. (2) as it stands. The Fourier form: K and the slope shrinkage by held-out error.
  out.sine = regressRunning(out.runs, RunningForm::kSine, 1);
  const double sineHeldOut = reportRunning(out.runs, out.runFiles, RunningForm::kSine, 1, 1.0, out.sine, out.sineProvenance);
  double best = 1e30;
  int bestK = kFourierCandidates[0];
  for (int k : kFourierCandidates)
    for (double shrink : kSlopeShrinkCandidates) {
      auto p = regressRunning(out.runs, RunningForm::kFourier, k, shrink);
      ModelProvenance prov;
      const double heldOut = reportRunning(out.runs, out.runFiles, RunningForm::kFourier, k, shrink, p, prov);
      out.fourierHeldOut.push_back({k, shrink, heldOut});
      if (heldOut < best - 1e-9) best = heldOut, bestK = k, out.fourier = p, out.fourierProvenance = prov, out.fourierSlopeShrink = shrink;
    }
  out.defaultForm = best < sineHeldOut ? "fourier" : "sine";

  // Real runners as models of each other, at similar speeds.
  for (std::size_t i = 0; i < out.runs.size(); ++i)
    for (std::size_t j = 0; j < out.runs.size(); ++j) {
      if (i == j || std::abs(out.runs[i].speedKmh - out.runs[j].speedKmh) > kRealVsRealMaxSpeedGapKmh) continue;
      out.realVsReal.push_back(
          {out.runFiles[i], out.runFiles[j], out.runs[i].subject == out.runs[j].subject, meanOf(realVsRealRmse(out.runs[i], out.runs[j], bestK))});
    }

  // Jumping: eq. (3)-(6), the angles' slopes in d shrunk as held-out error says.
  auto reportJumping = [&](double shrink, ModelProvenance& provenance) {
    JumpingModelParameters all = fitJumping(out.jumps, jumpSources, shrink);
    provenance.clips.clear();
    for (std::size_t c = 0; c < out.jumps.size(); ++c) {
      ClipReport r;
      r.file = jumpFiles[c];
      r.subject = jumpSubjects[c];
      const auto& e = out.jumps[c].events;
      r.measure = e.distance;
      r.detail = fmt::format("crouch {:.3f} s, take-off {:.3f} s, landing {:.3f} s", e.crouch, e.takeOff, e.landing);
      r.rmseDeg = rmse(all, out.jumps[c]);
      auto others = without(out.jumps, jumpSubjects, jumpSubjects[c]);
      auto otherSources = without(jumpSources, jumpSubjects, jumpSubjects[c]);
      std::vector<double> d;
      for (const auto& o : others) d.push_back(o.events.distance);
      if (others.size() >= 2 && *std::min_element(d.begin(), d.end()) < *std::max_element(d.begin(), d.end()))
        r.heldOutRmseDeg = rmse(fitJumping(others, otherSources, shrink), out.jumps[c]);  // on the full fit's τ grid
      else
        r.heldOutRmseDeg = r.rmseDeg;
      provenance.clips.push_back(r);
    }
    provenance.heldOutMeanRmseDeg = meanOverSubjects(provenance.clips);
    fitJumping(out.jumps, jumpSources, shrink);  // the clips' resampling as the kept fit has it
    return all;
  };
  double bestJump = 1e30;
  for (double shrink : kJumpSlopeShrinkCandidates) {
    ModelProvenance prov;
    JumpingModelParameters p = reportJumping(shrink, prov);
    out.jumpingHeldOut.push_back({0, shrink, prov.heldOutMeanRmseDeg});
    if (prov.heldOutMeanRmseDeg < bestJump - 1e-9)
      bestJump = prov.heldOutMeanRmseDeg, out.jumping = p, out.jumpingProvenance = prov, out.jumpingSlopeShrink = shrink;
  }
  reportJumping(out.jumpingSlopeShrink, out.jumpingProvenance);  // leaves the clips resampled as the kept fit has them
  const JumpingModel validated(out.jumping);                     // refuses an inconsistent fit before anything is written
  return out;
}

}  // namespace hashire::motion
