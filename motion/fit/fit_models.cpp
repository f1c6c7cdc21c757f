#include "motion/fit/fit_models.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "base/user_error.h"
#include "motion/body/model_poses.h"

namespace hashire::motion {

namespace {

double meanOf(const Angles& a) {
  double s = 0.0;
  for (double x : a) s += x;
  return s / static_cast<double>(kAngleCount);
}

template <typename Clip>
std::vector<Clip> allBut(const std::vector<Clip>& clips, std::size_t skip) {
  std::vector<Clip> out;
  for (std::size_t i = 0; i < clips.size(); ++i)
    if (i != skip) out.push_back(clips[i]);
  return out;
}

// Fills per-clip RMSE in and out of sample for a running form; returns the mean LOO RMSE.
double reportRunning(const std::vector<RunClipFit>& runs, const std::vector<std::string>& files, RunningForm form, int k,
                     const RunningModelParameters& all, ModelProvenance& provenance) {
  const RunningModel model(all);
  double loo = 0.0;
  provenance.clips.clear();
  for (std::size_t c = 0; c < runs.size(); ++c) {
    ClipReport r;
    r.file = files[c];
    r.measure = runs[c].speedKmh;
    r.detail = fmt::format("{} stride(s), {:.3f} s from the right foot strike at {:.3f} s", runs[c].strides,
                           runs[c].windowEnd - runs[c].windowStart, runs[c].strikeTime);
    r.rmseDeg = rmse(model, runs[c]);
    if (runs.size() > 2) {
      auto others = allBut(runs, c);
      auto p = regressRunning(others, form, k);
      p.minSpeedKmh = all.minSpeedKmh, p.maxSpeedKmh = all.maxSpeedKmh;  // evaluated where the clip is
      r.leaveOneOutRmseDeg = rmse(RunningModel(p), runs[c]);
      loo += meanOf(r.leaveOneOutRmseDeg) / static_cast<double>(runs.size());
    }
    provenance.clips.push_back(r);
  }
  return loo;
}

}  // namespace

void limitToPlantedFeet(RunningModelParameters& p) {
  const RunningModel model(p);
  const BodyDimensions body = BodyDimensions::fromHeight(1.70);
  auto planted = [&](double v) {
    const StanceSliding s = stanceSliding(model, body, v);
    return s.stances <= 4 && s.maxMetres < kMaxStanceSlidingMetres;  // two strides: two stances a foot
  };
  constexpr double kStep = 0.25;
  double bestLo = 0.0, bestHi = -1.0, runLo = 0.0;
  bool inRun = false;
  for (double v = p.minSpeedKmh; v <= p.maxSpeedKmh + 1e-9; v += kStep) {
    if (planted(v)) {
      if (!inRun) runLo = v, inRun = true;
      if (v - runLo > bestHi - bestLo) bestLo = runLo, bestHi = v;
    } else {
      inRun = false;
    }
  }
  if (bestHi < bestLo) throw UserError("the running model's stance foot slides at every speed: no valid range");
  p.minSpeedKmh = bestLo, p.maxSpeedKmh = bestHi;
}

FitResults fitModels(const ClipManifest& manifest) {
  FitResults out;
  CaptureSettings settings;
  settings.metresPerUnit = manifest.metresPerUnit;
  settings.skipFrames = manifest.skipFrames;
  std::vector<std::string> runFiles, jumpFiles;
  std::vector<SagittalClip> jumpSources;
  for (const auto& entry : manifest.clips) {
    const std::string path = (std::filesystem::path(manifest.folder) / entry.file).string();
    const SagittalClip clip = analyseClip(loadBvh(path), settings);
    if (entry.kind == ClipKind::kRun) {
      out.runs.push_back(fitRunClip(clip));
      runFiles.push_back(entry.file);
    } else {
      out.jumps.push_back(analyseJump(clip));
      jumpSources.push_back(clip);
      jumpFiles.push_back(entry.file);
    }
  }
  if (out.runs.size() < 2) throw UserError(SourceLocation{manifest.folder, 0, 0, {}}, "need at least two running clips");
  if (out.jumps.size() < 2) throw UserError(SourceLocation{manifest.folder, 0, 0, {}}, "need at least two jumping clips");

  out.sine = regressRunning(out.runs, RunningForm::kSine, 1);
  limitToPlantedFeet(out.sine);
  out.sineLeaveOneOut = reportRunning(out.runs, runFiles, RunningForm::kSine, 1, out.sine, out.sineProvenance);
  double best = 1e30;
  for (int k : kFourierCandidates) {
    auto p = regressRunning(out.runs, RunningForm::kFourier, k);
    ModelProvenance prov;
    const double loo = reportRunning(out.runs, runFiles, RunningForm::kFourier, k, p, prov);
    out.fourierLeaveOneOut.push_back({k, loo});
    if (loo < best) best = loo, out.fourier = p, out.fourierProvenance = prov;
  }
  limitToPlantedFeet(out.fourier);

  out.jumping = fitJumping(out.jumps, jumpSources);
  const JumpingModel validated(out.jumping);  // refuses an inconsistent fit before anything is written
  for (std::size_t c = 0; c < out.jumps.size(); ++c) {
    ClipReport r;
    r.file = jumpFiles[c];
    const auto& e = out.jumps[c].events;
    r.measure = e.distance;
    r.detail = fmt::format("crouch {:.3f} s, take-off {:.3f} s, landing {:.3f} s", e.crouch, e.takeOff, e.landing);
    r.rmseDeg = rmse(out.jumping, out.jumps[c]);
    if (out.jumps.size() > 2) {
      // The held-out clip is compared on the full fit's resampling (same τ grid).
      auto others = allBut(out.jumps, c);
      r.leaveOneOutRmseDeg = rmse(fitJumping(others, allBut(jumpSources, c)), out.jumps[c]);
    }
    out.jumpingProvenance.clips.push_back(r);
  }
  return out;
}

}  // namespace hashire::motion
