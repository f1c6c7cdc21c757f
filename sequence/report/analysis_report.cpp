#include "sequence/report/analysis_report.h"

#include "base/atomic_file.h"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"
#include "sequence/report/line_plot.h"

namespace hashire::sequence {

namespace {

using motion::MotionReport;
using nlohmann::ordered_json;

double rounded(double x, int digits) {
  const double s = std::pow(10.0, digits);
  return std::round(x * s) / s;
}

ordered_json optionalJson(const std::optional<double>& x, int digits) { return x ? ordered_json(rounded(*x, digits)) : ordered_json(nullptr); }

std::string optionalCm(const std::optional<double>& x) { return x ? fmt::format("{:+.1f} cm", *x * 100.0) : std::string("n/a"); }

}  // namespace

std::string analysisText(const MotionReport& r) {
  std::string out = fmt::format("{}: {} frames at {:.0f} fps ({:.2f} s), floor {}\n", r.source, r.frames, r.fps, r.duration,
                                r.floor.exact ? "exact (y = 0)" : "calibrated from the clip");
  out += fmt::format("  stances            {} ({} without a planted ankle or ball)\n", r.stances.size(), r.unplantedStances);
  out += fmt::format("  slide per stance   mean {:.1f} cm, max {:.1f} cm\n", r.slideMean * 100, r.slideMax * 100);
  out += fmt::format("  GMD skating ratio  {:.3f}\n", r.skatingRatio);
  out += fmt::format("  penetration        {}\n",
                     r.penetration ? fmt::format("{:.2f} cm", *r.penetration * 100) : std::string("n/a (floor calibrated)"));
  out += fmt::format("  cadence            {:.0f} steps/min over {} steps\n", r.cadence, r.steps.size());
  out += fmt::format("  stride             {:.2f} m over {} strides\n", r.strideLength, r.strides.size());
  out += fmt::format("  contact            {:.3f} s per stance\n", r.contactSeconds);
  out += fmt::format("  flight             {:.3f} s per step ({} of {} steps have one)\n", r.flightSeconds, r.stepsWithFlight, r.steps.size());
  out += fmt::format("  waist oscillation  {:.1f} cm per step; flight minus stance {}; highest at {:.0f} % of the step\n", r.waistRange * 100,
                     optionalCm(r.waistFlightMinusStance), r.waistHighestAt * 100);
  out += fmt::format("  waist speed        within ±{:.0f} % of each stride's mean\n", r.waistSpeedDeviation * 100);
  out += fmt::format("  waist vertical acc {:.1f} to {:+.1f} m/s²\n", r.waistVerticalAccelerationMin, r.waistVerticalAccelerationMax);
  out += fmt::format("  trunk lean         forward {:.1f}° (from {:.1f} to {:.1f}), sideways up to {:.1f}°\n", r.trunkForwardMeanDeg,
                     r.trunkForwardMinDeg, r.trunkForwardMaxDeg, r.trunkLateralMaxDeg);
  out += fmt::format("  largest joint step {:.1f}° per frame ({} at {:.3f} s)\n", r.largestJointChangeDeg, r.largestJointChangeJoint,
                     r.largestJointChangeTime);
  if (!r.stances.empty()) {
    out += fmt::format("  {:>5} {:>8} {:>8} {:>8} {:>10} {:>9}\n", "foot", "from s", "to s", "contact", "ankle cm", "ball cm");
    for (const auto& s : r.stances)
      out += fmt::format("  {:>5} {:8.3f} {:8.3f} {:8.3f} {:10.1f} {:9.1f}{}\n", s.side == 0 ? "right" : "left", s.start, s.end,
                         s.end - s.start + 1.0 / r.fps, s.ankleSlide * 100, s.ballSlide * 100,
                         std::string(s.whole ? "" : "  (cut by the clip)") + (s.planted ? "" : "  (never planted)"));
  }
  return out;
}

std::string analysisJson(const MotionReport& r) {
  ordered_json j;
  j["source"] = r.source;
  j["fps"] = r.fps;
  j["frames"] = r.frames;
  j["duration_s"] = rounded(r.duration, 6);
  j["floor"] = r.floor.exact ? "exact" : "calibrated";
  j["slide_mean_m"] = rounded(r.slideMean, 5);
  j["slide_max_m"] = rounded(r.slideMax, 5);
  j["unplanted_stances"] = r.unplantedStances;
  j["gmd_skating_ratio"] = rounded(r.skatingRatio, 5);
  j["penetration_m"] = optionalJson(r.penetration, 5);
  j["cadence_steps_per_min"] = rounded(r.cadence, 3);
  j["stride_length_m"] = rounded(r.strideLength, 4);
  j["contact_s"] = rounded(r.contactSeconds, 4);
  j["flight_s"] = rounded(r.flightSeconds, 4);
  j["steps_with_flight"] = r.stepsWithFlight;
  j["waist_range_m"] = rounded(r.waistRange, 4);
  j["waist_flight_minus_stance_m"] = optionalJson(r.waistFlightMinusStance, 4);
  j["waist_highest_at_step_fraction"] = rounded(r.waistHighestAt, 3);
  j["waist_speed_deviation"] = rounded(r.waistSpeedDeviation, 4);
  j["waist_vertical_acceleration_m_s2"] = {rounded(r.waistVerticalAccelerationMin, 3), rounded(r.waistVerticalAccelerationMax, 3)};
  j["trunk_forward_deg"] = {
      {"mean", rounded(r.trunkForwardMeanDeg, 2)}, {"min", rounded(r.trunkForwardMinDeg, 2)}, {"max", rounded(r.trunkForwardMaxDeg, 2)}};
  j["trunk_lateral_max_deg"] = rounded(r.trunkLateralMaxDeg, 2);
  j["largest_joint_change"] = {
      {"deg_per_frame", rounded(r.largestJointChangeDeg, 3)}, {"joint", r.largestJointChangeJoint}, {"time_s", rounded(r.largestJointChangeTime, 4)}};
  j["stances"] = ordered_json::array();
  for (const auto& s : r.stances)
    j["stances"].push_back({{"foot", s.side == 0 ? "right" : "left"},
                            {"start_s", rounded(s.start, 4)},
                            {"end_s", rounded(s.end, 4)},
                            {"whole", s.whole},
                            {"planted", s.planted},
                            {"ankle_slide_m", rounded(s.ankleSlide, 5)},
                            {"ball_slide_m", rounded(s.ballSlide, 5)},
                            {"slide_m", rounded(s.slide, 5)}});
  j["steps"] = ordered_json::array();
  for (const auto& s : r.steps)
    j["steps"].push_back({{"start_s", rounded(s.start, 4)},
                          {"seconds", rounded(s.seconds, 4)},
                          {"flight_s", rounded(s.flightSeconds, 4)},
                          {"waist_range_m", rounded(s.waistRange, 4)},
                          {"waist_flight_minus_stance_m", optionalJson(s.waistFlightMinusStance, 4)},
                          {"highest_at", rounded(s.highestAt, 3)}});
  j["strides"] = ordered_json::array();
  for (const auto& s : r.strides)
    j["strides"].push_back({{"foot", s.side == 0 ? "right" : "left"},
                            {"start_s", rounded(s.start, 4)},
                            {"seconds", rounded(s.seconds, 4)},
                            {"length_m", rounded(s.length, 4)},
                            {"mean_speed_m_s", rounded(s.meanSpeed, 4)},
                            {"min_speed_m_s", rounded(s.minSpeed, 4)},
                            {"max_speed_m_s", rounded(s.maxSpeed, 4)}});
  return j.dump() + "\n";
}

void writeAnalysisPlots(const std::string& dir, const MotionReport& r) {
  PlotSeries height, right, left, speed, acceleration, forward, lateral;
  for (const auto& p : r.series) {
    height.x.push_back(p.time), height.y.push_back(p.waistHeight);
    right.x.push_back(p.time), right.y.push_back(p.clearance[0] * 100);
    left.x.push_back(p.time), left.y.push_back(p.clearance[1] * 100);
    speed.x.push_back(p.time), speed.y.push_back(p.waistSpeed * 3.6);
    acceleration.x.push_back(p.time), acceleration.y.push_back(p.waistVerticalAcceleration);
    forward.x.push_back(p.time), forward.y.push_back(p.trunkForwardDeg);
    lateral.x.push_back(p.time), lateral.y.push_back(p.trunkLateralDeg);
  }
  right.label = "right", left.label = "left", left.colour = {0.8f, 0.2f, 0.1f};
  forward.label = "forward", lateral.label = "sideways", lateral.colour = {0.8f, 0.2f, 0.1f};
  const std::vector<PlotPanel> panels = {
      {"Waist height", "time (s)", "m", {height}},
      {"Foot clearance (lowest point)", "time (s)", "cm", {right, left}},
      {"Waist horizontal speed", "time (s)", "km/h", {speed}},
      {"Waist vertical acceleration", "time (s)", "m/s^2", {acceleration}},
      {"Trunk lean", "time (s)", "degrees", {forward, lateral}},
  };
  const std::string path = (std::filesystem::path(dir) / "analysis.png").string();
  ensureFolder(dir, dir);  // made when missing, as every output folder is
  try {
    writeLinePlots(path, std::filesystem::path(r.source).filename().string(), panels, 2);
  } catch (const std::runtime_error& e) {
    throw UserError(SourceLocation{path, 0, 0, {}}, e.what());
  }
}

}  // namespace hashire::sequence
