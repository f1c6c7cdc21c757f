#include "sequence/report/fit_report.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "sequence/report/line_plot.h"

namespace hashire::sequence {

namespace {

using namespace hashire::motion;

constexpr std::array<std::array<float, 3>, 6> kClipColours = {
    {{0.12f, 0.35f, 0.75f}, {0.80f, 0.25f, 0.10f}, {0.10f, 0.55f, 0.20f}, {0.55f, 0.20f, 0.65f}, {0.85f, 0.55f, 0.05f}, {0.20f, 0.60f, 0.65f}}};

std::string clipName(const std::string& file) { return std::filesystem::path(file).stem().string(); }

// Measured samples (dots) and the model at the clip's speed (line), per angle, against stride phase.
void plotRunning(const std::string& path, const std::string& title, const RunningModel& model, const std::vector<RunClipFit>& runs,
                 const ModelProvenance& prov) {
  std::vector<PlotPanel> panels(kAngleCount);
  for (int i = 0; i < kAngleCount; ++i) {
    panels[i].title = fmt::format("theta{} {}", i + 1, kAngleNames[i]);
    panels[i].xLabel = "stride phase from right foot strike (%)";
    panels[i].yLabel = "deg";
  }
  for (std::size_t c = 0; c < runs.size(); ++c) {
    const auto& run = runs[c];
    const auto colour = kClipColours[c % kClipColours.size()];
    const std::string label = fmt::format("{} {:.1f} km/h", clipName(prov.clips[c].file), run.speedKmh);
    for (int i = 0; i < kAngleCount; ++i) {
      PlotSeries measured{{}, {}, colour, false, true, label}, fitted{{}, {}, colour, false, false, ""};
      for (std::size_t s = 0; s < run.time.size(); ++s) {
        // Periodic: a window that starts before its strike wraps into the plotted strides.
        const double percent = 100.0 * run.sine.omega * run.time[s] / (2.0 * std::numbers::pi);
        const double span = 100.0 * run.strides;
        measured.x.push_back(percent - span * std::floor(percent / span));
        measured.y.push_back(run.angles[i][s]);
      }
      for (int k = 0; k <= 100; ++k) {
        const double phase = 2.0 * std::numbers::pi * k / 100.0 * run.strides;
        fitted.x.push_back(100.0 * phase / (2.0 * std::numbers::pi));
        fitted.y.push_back(model.angles(run.speedKmh, phase)[i]);
      }
      panels[i].series.push_back(measured);
      panels[i].series.push_back(fitted);
    }
  }
  writeLinePlots(path, title, panels, 4);
}

void plotJumping(const std::string& path, const JumpingModel& model, const std::vector<JumpClipFit>& jumps, const ModelProvenance& prov) {
  std::vector<PlotPanel> panels(kAngleCount);
  for (int i = 0; i < kAngleCount; ++i) {
    panels[i].title = fmt::format("theta{} {}", i + 1, kAngleNames[i]);
    panels[i].xLabel = "jump time tau (0 crouch start, 1 lowest, 2 take-off, 3 landing)";
    panels[i].yLabel = "deg";
  }
  const auto& tau = model.parameters().tau;
  for (std::size_t c = 0; c < jumps.size(); ++c) {
    const auto colour = kClipColours[c % kClipColours.size()];
    const double d = jumps[c].events.distance;
    const std::string label = fmt::format("{} {:.2f} m", clipName(prov.clips[c].file), d);
    for (int i = 0; i < kAngleCount; ++i) {
      PlotSeries measured{tau, jumps[c].angles[i], colour, false, true, label}, fitted{{}, {}, colour, false, false, ""};
      for (double t : tau) fitted.x.push_back(t), fitted.y.push_back(model.poseAtTau(d, t).angles[i]);
      panels[i].series.push_back(measured);
      panels[i].series.push_back(fitted);
    }
  }
  writeLinePlots(path, "Jumping model (eq. 3-6): measured (dots) vs model at each clip's distance (lines)", panels, 4);
}

std::string rmseTable(const char* title, const char* measureName, const ModelProvenance& prov) {
  std::string s = fmt::format("## {}\n\n| clip | {} |", title, measureName);
  for (auto n : kAngleNames) s += fmt::format(" {} |", n);
  s += " mean |\n|---|---:|";
  for (int i = 0; i <= kAngleCount; ++i) s += "---:|";
  s += "\n";
  auto row = [&](const std::string& name, double measure, const Angles& a) {
    double mean = 0.0;
    s += fmt::format("| {} | {:.2f} |", name, measure);
    for (double x : a) s += fmt::format(" {:.1f} |", x), mean += x / static_cast<double>(kAngleCount);
    s += fmt::format(" {:.1f} |\n", mean);
  };
  for (const auto& c : prov.clips) row(c.file, c.measure, c.rmseDeg);
  for (const auto& c : prov.clips) row(c.file + " (subject " + c.subject + " held out)", c.measure, c.heldOutRmseDeg);
  return s + fmt::format("\nMean over subjects of the held-out RMSE: {:.2f}°\n\n", prov.heldOutMeanRmseDeg);
}

}  // namespace

void writeFitReport(const std::string& folder, const FitResults& r) {
  namespace fs = std::filesystem;
  const auto rep = [&](const char* name) { return (fs::path(folder) / name).string(); };
  plotRunning(rep("running_sine.png"), "Running, paper's sine model (eq. 1-2): measured (dots) vs model at each clip's speed (lines)",
              RunningModel(r.sine), r.runs, r.sineProvenance);
  plotRunning(rep("running_fourier.png"),
              fmt::format("Running, Fourier model with {} harmonics: measured (dots) vs model (lines)", r.fourier.harmonics), RunningModel(r.fourier),
              r.runs, r.fourierProvenance);
  plotJumping(rep("jumping.png"), JumpingModel(r.jumping), r.jumps, r.jumpingProvenance);

  std::string table =
      "# Fit report\n\nRMSE in degrees of each model against each clip (in sample), and of the model fitted "
      "without any clip of that clip's subject (held out). Written by `hashire fit`.\n\n";
  table += rmseTable("Running, sine (the paper's model)", "km/h", r.sineProvenance);
  table += rmseTable(fmt::format("Running, Fourier, K = {}", r.fourier.harmonics).c_str(), "km/h", r.fourierProvenance);
  table += fmt::format(
      "Mean held-out RMSE: sine {:.2f}°; Fourier by harmonics K and speed-slope shrinkage s:\n\n| K | s | held-out RMSE ° |\n|---:|---:|---:|\n",
      r.sineProvenance.heldOutMeanRmseDeg);
  for (const auto& c : r.fourierHeldOut) table += fmt::format("| {} | {:.2f} | {:.2f} |\n", c.harmonics, c.slopeShrink, c.heldOutRmseDeg);
  table += fmt::format("\nKept: K = {}, s = {:.2f}. The default running model is the {} form.\n\n", r.fourier.harmonics, r.fourierSlopeShrink,
                       r.defaultForm);
  table += fmt::format(
      "## Real runners as models of each other\n\nOne clip made periodic (its own {} harmonics) against another within "
      "{:.1f} km/h, mean RMSE over the eight angles:\n\n| model clip | other clip | same subject | RMSE ° |\n|---|---|---|---:|\n",
      r.fourier.harmonics, kRealVsRealMaxSpeedGapKmh);
  for (const auto& x : r.realVsReal)
    table += fmt::format("| {} | {} | {} | {:.1f} |\n", x.model, x.other, x.sameSubject ? "yes" : "no", x.meanRmseDeg);
  if (!r.starts.empty()) {
    table +=
        "\n## Starts from standing\n\n| clip | sets off s | steady from s | steady km/h | mean acceleration m/s² | trunk lean up to ° |\n"
        "|---|---:|---:|---:|---:|---:|\n";
    for (const auto& st : r.starts)
      table += fmt::format("| {} | {:.2f} | {:.2f} | {:.1f} | {:.2f} | {:.1f} |\n", st.file, st.setOff, st.steadyFrom, st.steadySpeedKmh,
                           st.accelerationMs2, st.maxTrunkLeanDeg);
  }
  table += "\n" + rmseTable(fmt::format("Jumping (angle slopes in d shrunk by s = {:.2f})", r.jumpingSlopeShrink).c_str(), "m", r.jumpingProvenance);
  table += "Jumping held-out RMSE by shrinkage:";
  for (const auto& c : r.jumpingHeldOut) table += fmt::format(" s = {:.2f}: {:.2f}°;", c.slopeShrink, c.heldOutRmseDeg);
  table += "\n";
  writeFileAtomically(rep("rmse.md"), table);
}

}  // namespace hashire::sequence
