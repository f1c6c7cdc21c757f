#include "sequence/report/sweep_report.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/atomic_file.h"
#include "base/user_error.h"
#include "sequence/report/line_plot.h"

namespace hashire::sequence {

namespace {

using motion::kAngleCount;
using motion::kAngleNames;

// CSV cells never hold a comma or quote of ours, except free text: quote that.
std::string csvText(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double v, int decimals) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : ""; }

template <class Metrics>
nlohmann::ordered_json rangesJson(const Metrics& m) {
  nlohmann::ordered_json r = nlohmann::ordered_json::object();
  for (int i = 0; i < kAngleCount; ++i) {
    const auto& a = m.ranges[static_cast<std::size_t>(i)];
    r[std::string(kAngleNames[static_cast<std::size_t>(i)])] = {{"min_deg", a.min}, {"max_deg", a.max}};
  }
  return r;
}

void writePlot(const std::string& path, SweepKind kind, const std::vector<SweepVariant>& variants) {
  PlotSeries a, b;
  a.markers = b.markers = true;
  for (const auto& v : variants) {
    if (!v.ok) continue;
    if (kind == SweepKind::kSpeed && v.running) {
      a.x.push_back(v.value), a.y.push_back(v.running->cadenceStepsPerMinute);
      b.x.push_back(v.value), b.y.push_back(v.running->strideLengthM);
    } else if (kind == SweepKind::kDistance && v.jump) {
      a.x.push_back(v.value), a.y.push_back(v.jump->flightSeconds);
      b.x.push_back(v.value), b.y.push_back(v.jump->peakWaistRiseM);
    }
  }
  PlotSeries aLine = a, bLine = b;
  aLine.markers = bLine.markers = false;
  std::vector<PlotPanel> panels;
  if (kind == SweepKind::kSpeed) {
    panels = {{"Cadence", "speed (km/h)", "steps per minute", {a, aLine}}, {"Stride length", "speed (km/h)", "metres per stride", {b, bLine}}};
  } else {
    panels = {{"Flight time", "jump distance (m)", "seconds", {a, aLine}}, {"Waist rise", "jump distance (m)", "metres", {b, bLine}}};
  }
  try {
    writeLinePlots(path, kind == SweepKind::kSpeed ? "Running sweep" : "Jump sweep", panels, 2);
  } catch (const std::runtime_error& e) {
    throw UserError(SourceLocation{path, 0, 0, {}}, e.what());
  }
}

}  // namespace

void writeSweepReports(const std::string& dir, SweepKind kind, const std::vector<SweepVariant>& variants) {
  const bool speed = kind == SweepKind::kSpeed;
  std::string csv = speed ? "speed_kmh,status,reason,cadence_steps_per_min,stride_length_m,step_length_m,stride_s,"
                            "flight_s_per_stride,contact_s_per_step"
                          : "distance_m,status,reason,duration_s,flight_s,peak_waist_rise_m";
  for (const auto& name : kAngleNames) csv += fmt::format(",{0}_min_deg,{0}_max_deg", name);
  csv += ",frames_rendered,frames_skipped,render_s,frames\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const auto& v : variants) {
    nlohmann::ordered_json row;
    row[speed ? "speed_kmh" : "distance_m"] = v.value;
    row["status"] = v.ok ? "rendered" : "failed";
    if (!v.ok) row["reason"] = v.failure;
    if (!v.warnings.empty()) row["warnings"] = v.warnings;
    csv += fmt::format("{},{},{}", number(v.value, 3), v.ok ? "rendered" : "failed", v.ok ? "" : csvText(v.failure));
    const std::array<motion::AngleRange, kAngleCount>* ranges = nullptr;
    if (speed) {
      const auto& r = v.running;
      csv += r ? fmt::format(",{},{},{},{},{},{}", number(r->cadenceStepsPerMinute, 1), number(r->strideLengthM, 3), number(r->stepLengthM, 3),
                             number(r->strideSeconds, 4), number(r->flightSecondsPerStride, 4), number(r->contactSecondsPerStep, 4))
               : ",,,,,,";
      if (r) {
        ranges = &r->ranges;
        row["cadence_steps_per_min"] = r->cadenceStepsPerMinute;
        row["stride_length_m"] = r->strideLengthM;
        row["step_length_m"] = r->stepLengthM;
        row["stride_s"] = r->strideSeconds;
        row["flight_s_per_stride"] = r->flightSecondsPerStride;
        row["contact_s_per_step"] = r->contactSecondsPerStep;
        row["joint_ranges"] = rangesJson(*r);
      }
    } else {
      const auto& j = v.jump;
      csv += j ? fmt::format(",{},{},{}", number(j->durationSeconds, 4), number(j->flightSeconds, 4), number(j->peakWaistRiseM, 3)) : ",,,";
      if (j) {
        ranges = &j->ranges;
        row["duration_s"] = j->durationSeconds;
        row["flight_s"] = j->flightSeconds;
        row["peak_waist_rise_m"] = j->peakWaistRiseM;
        row["joint_ranges"] = rangesJson(*j);
      }
    }
    for (int i = 0; i < kAngleCount; ++i)
      csv += ranges
                 ? fmt::format(",{},{}", number((*ranges)[static_cast<std::size_t>(i)].min, 2), number((*ranges)[static_cast<std::size_t>(i)].max, 2))
                 : ",,";
    csv += fmt::format(",{},{},{},{}\n", v.framesRendered, v.framesSkipped, number(v.renderSeconds, 2), v.ok ? v.pattern : "");
    row["frames_rendered"] = v.framesRendered;
    row["frames_skipped"] = v.framesSkipped;
    row["render_s"] = v.renderSeconds;
    if (v.ok) row["frames"] = v.pattern;
    rows.push_back(row);
  }
  const std::filesystem::path folder(dir);
  writeFileAtomically((folder / "metrics.csv").string(), csv);
  nlohmann::ordered_json doc = {{"kind", speed ? "speed" : "distance"},
                                {"definitions",
                                 "a stride is one gait cycle (two steps); a foot is on the ground while its "
                                 "capsule's lowest point is within 1 cm of it; angles are the right side's, "
                                 "degrees (docs/motion.md)"},
                                {"variants", rows}};
  writeFileAtomically((folder / "metrics.json").string(), doc.dump(1) + "\n");
  writePlot((folder / "plot.png").string(), kind, variants);
}

}  // namespace hashire::sequence
