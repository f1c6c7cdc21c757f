#include "motion/models/model_files.h"

#include <cmath>
#include <tuple>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "base/json_document.h"
#include "base/user_error.h"

namespace hashire::motion {

namespace {

using nlohmann::ordered_json;

// Values are rounded to 9 significant digits when written: far below any measurement's precision,
// and short enough to read.
double tidy(double x) { return std::stod(fmt::format("{:.9g}", x)); }

ordered_json line(const Linear& l) { return ordered_json::array({tidy(l.slope), tidy(l.intercept)}); }

ordered_json angleArray(const Angles& a) {
  ordered_json j = ordered_json::object();
  for (int i = 0; i < kAngleCount; ++i) j[std::string(kAngleNames[i])] = tidy(a[i]);
  return j;
}

ordered_json provenanceJson(const ModelProvenance& p, const char* measure) {
  ordered_json clips = ordered_json::array();
  for (const auto& c : p.clips)
    clips.push_back({{"file", c.file},
                     {"subject", c.subject},
                     {measure, tidy(c.measure)},
                     {"detail", c.detail},
                     {"rmse_deg", angleArray(c.rmseDeg)},
                     {"held_out_rmse_deg", angleArray(c.heldOutRmseDeg)}});
  return clips;
}

Linear linear(const JsonDocument& doc, const Json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2) doc.fail(field, "expected [slope, intercept]");
  const Json& a = j;
  return {doc.number(a[0], JsonDocument::index(field, 0)), doc.number(a[1], JsonDocument::index(field, 1))};
}

Linear linear(JsonObject& o, std::string_view key) { return linear(o.document(), o.required(key), o.field(key)); }

std::vector<Linear> linears(const JsonDocument& doc, const Json& j, const std::string& field) {
  doc.array(j, field);
  std::vector<Linear> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(linear(doc, j[i], JsonDocument::index(field, i)));
  return out;
}

std::vector<Linear> linears(JsonObject& o, std::string_view key) { return linears(o.document(), o.required(key), o.field(key)); }

// [min, max] with min < max.
std::pair<double, double> range(JsonObject& o, std::string_view key) {
  const Linear r = linear(o, key);
  if (!(r.slope < r.intercept)) o.fail(key, "expected [min, max] with min < max");
  return {r.slope, r.intercept};
}

void checkKind(JsonObject& top, const char* kind) {
  if (top.string("model") != kind) top.fail("model", fmt::format("expected \"{}\"", kind));
}

// What a model file carries for people and for provenance, not for the model.
void allowDescriptions(JsonObject& top) { top.allow({"equation", "laws", "units", "source", "held_out_mean_rmse_deg", "clips", "time_warp"}); }

}  // namespace

std::string runningModelToJson(const RunningModelParameters& p, const ModelProvenance& provenance) {
  ordered_json j;
  j["model"] = "running";
  j["form"] = p.form == RunningForm::kSine ? "sine" : "fourier";
  j["equation"] = p.form == RunningForm::kSine
                      ? "theta_i = A_i(v) sin(phase - phi_i(v)) + C_i(v), phase = integral of omega(v) dt from the right foot strike"
                      : "theta_i = c_i(v) + sum_k a_ik(v) sin(k phase) + b_ik(v) cos(k phase)";
  j["laws"] = "every parameter X(v) = slope * v + intercept, v in km/h; listed as [slope, intercept]";
  j["units"] = {{"angles", "deg"}, {"phase", "rad"}, {"omega", "rad/s"}, {"root_height", "leg lengths (hip to ankle)"}};
  j["harmonics"] = p.harmonics;
  j["valid_speed_kmh"] = {tidy(p.minSpeedKmh), tidy(p.maxSpeedKmh)};
  j["omega"] = line(p.omega);
  ordered_json angles = ordered_json::object();
  for (int i = 0; i < kAngleCount; ++i) {
    ordered_json a;
    if (p.form == RunningForm::kSine) {
      a["amplitude"] = line(p.amplitude[i]);
      a["phase"] = line(p.phase[i]);
      a["offset"] = line(p.offset[i]);
    } else {
      a["offset"] = line(p.offset[i]);
      a["sin"] = ordered_json::array();
      a["cos"] = ordered_json::array();
      for (int k = 0; k < p.harmonics; ++k) a["sin"].push_back(line(p.sinTerms[i][k])), a["cos"].push_back(line(p.cosTerms[i][k]));
    }
    angles[std::string(kAngleNames[i])] = a;
  }
  j["angles"] = angles;
  j["root_height"] = {{"equation", "offset + amplitude sin(2 phase - phase0)"},
                      {"offset", line(p.rootOffset)},
                      {"amplitude", line(p.rootAmplitude)},
                      {"phase0", line(p.rootPhase)}};
  j["root_surge"] = {{"equation", "sin2 sin(2 phase) + cos2 cos(2 phase), leg lengths ahead of steady travel"},
                     {"sin2", line(p.surgeSin)},
                     {"cos2", line(p.surgeCos)}};
  j["stance_fraction"] = line(p.stanceFraction);
  ordered_json ranges = ordered_json::object();
  for (int i = 0; i < kAngleCount; ++i) ranges[std::string(kAngleNames[i])] = {tidy(p.capturedRange[i].min), tidy(p.capturedRange[i].max)};
  j["captured_range_deg"] = ranges;
  j["source"] = provenance.source;
  j["held_out_mean_rmse_deg"] = tidy(provenance.heldOutMeanRmseDeg);
  j["clips"] = provenanceJson(provenance, "speed_kmh");
  return j.dump(1) + "\n";
}

std::string jumpingModelToJson(const JumpingModelParameters& p, const ModelProvenance& provenance) {
  ordered_json j;
  j["model"] = "jumping";
  j["equation"] = "theta_i(d, tau) = alpha_i(tau) d + beta_i(tau), d in m; listed per tau sample as [alpha, beta]";
  j["time_warp"] = "tau in [k, k+1] is phase k: countermovement, push_off, flight, landing; each lasts [slope, intercept] seconds in d";
  j["units"] = {{"angles", "deg"}, {"root_forward", "m"}, {"root_height", "leg lengths (hip to ankle)"}, {"durations", "s"}};
  j["valid_distance_m"] = {tidy(p.minDistance), tidy(p.maxDistance)};
  j["phase_seconds"] = {{"countermovement", line(p.phaseSeconds[kCountermovement])},
                        {"push_off", line(p.phaseSeconds[kPushOff])},
                        {"flight", line(p.phaseSeconds[kFlight])},
                        {"landing", line(p.phaseSeconds[kLanding])}};
  ordered_json tau = ordered_json::array();
  for (double t : p.tau) tau.push_back(tidy(t));
  j["tau"] = tau;
  ordered_json angles = ordered_json::object();
  for (int i = 0; i < kAngleCount; ++i) {
    ordered_json laws = ordered_json::array();
    for (const auto& l : p.angles[i]) laws.push_back(line(l));
    angles[std::string(kAngleNames[i])] = laws;
  }
  j["angles"] = angles;
  ordered_json fwd = ordered_json::array(), height = ordered_json::array();
  for (const auto& l : p.rootForward) fwd.push_back(line(l));
  for (const auto& l : p.rootHeight) height.push_back(line(l));
  j["root_forward"] = fwd;
  j["root_height"] = height;
  j["source"] = provenance.source;
  j["held_out_mean_rmse_deg"] = tidy(provenance.heldOutMeanRmseDeg);
  j["clips"] = provenanceJson(provenance, "distance_m");
  return j.dump(1) + "\n";
}

RunningModelParameters runningModelFromJson(const std::string& text, const std::string& file) {
  const JsonDocument doc(text, file);
  JsonObject top(doc, doc.root(), "");
  checkKind(top, "running");
  RunningModelParameters p;
  const std::string form = top.string("form");
  if (form == "sine")
    p.form = RunningForm::kSine;
  else if (form == "fourier")
    p.form = RunningForm::kFourier;
  else
    top.fail("form", "expected \"sine\" or \"fourier\"");
  p.harmonics = static_cast<int>(top.integer("harmonics", 1, kMaxHarmonics));
  std::tie(p.minSpeedKmh, p.maxSpeedKmh) = range(top, "valid_speed_kmh");
  p.omega = linear(top, "omega");
  // Laws of speed: what they must give over the whole valid range (linear, so at its two ends).
  const auto overSpeeds = [&](std::string_view key, const Linear& law, double lo, double hi, const char* what) {
    for (double v : {p.minSpeedKmh, p.maxSpeedKmh})
      if (const double x = law.slope * v + law.intercept; !(x > lo && x < hi))
        top.fail(key, fmt::format("gives {} at {} km/h, inside valid_speed_kmh: {}", x, v, what));
  };
  overSpeeds("omega", p.omega, 0.0, 1e3, "a stride frequency must be more than 0 rad/s");
  JsonObject angles(doc, top.required("angles"), "angles");
  for (int i = 0; i < kAngleCount; ++i) {
    const std::string name(kAngleNames[i]);
    JsonObject a(doc, angles.required(name), angles.field(name));
    p.offset[i] = linear(a, "offset");
    if (p.form == RunningForm::kSine) {
      p.amplitude[i] = linear(a, "amplitude");
      p.phase[i] = linear(a, "phase");
    } else {
      p.sinTerms[i] = linears(a, "sin");
      p.cosTerms[i] = linears(a, "cos");
      const auto harmonics = static_cast<std::size_t>(p.harmonics);
      if (p.sinTerms[i].size() != harmonics) a.fail("sin", fmt::format("expected {} terms, one per harmonic", harmonics));
      if (p.cosTerms[i].size() != harmonics) a.fail("cos", fmt::format("expected {} terms, one per harmonic", harmonics));
    }
    a.finish();
  }
  angles.finish();
  JsonObject root(doc, top.required("root_height"), "root_height");
  p.rootOffset = linear(root, "offset");
  p.rootAmplitude = linear(root, "amplitude");
  p.rootPhase = linear(root, "phase0");
  root.allow({"equation"});
  root.finish();
  JsonObject surge(doc, top.required("root_surge"), "root_surge");
  p.surgeSin = linear(surge, "sin2");
  p.surgeCos = linear(surge, "cos2");
  surge.allow({"equation"});
  surge.finish();
  p.stanceFraction = linear(top, "stance_fraction");
  overSpeeds("stance_fraction", p.stanceFraction, 0.0, 1.0, "a stance is a fraction of the stride, between 0 and 1");
  JsonObject ranges(doc, top.required("captured_range_deg"), "captured_range_deg");
  for (int i = 0; i < kAngleCount; ++i) {
    const auto [min, max] = range(ranges, kAngleNames[i]);
    p.capturedRange[i] = {min, max};
  }
  ranges.finish();
  allowDescriptions(top);
  top.finish();
  return p;
}

double heldOutMeanRmse(const std::string& text, const std::string& file) {
  const JsonDocument doc(text, file);
  JsonObject top(doc, doc.root(), "");
  return top.number("held_out_mean_rmse_deg");
}

JumpingModelParameters jumpingModelFromJson(const std::string& text, const std::string& file) {
  const JsonDocument doc(text, file);
  JsonObject top(doc, doc.root(), "");
  checkKind(top, "jumping");
  JumpingModelParameters p;
  std::tie(p.minDistance, p.maxDistance) = range(top, "valid_distance_m");
  if (!(p.minDistance > 0.0)) top.fail("valid_distance_m", "the shortest jump must be more than 0 m");
  JsonObject phases(doc, top.required("phase_seconds"), "phase_seconds");
  const char* names[] = {"countermovement", "push_off", "flight", "landing"};
  for (int k = 0; k < kJumpPhaseCount; ++k) {
    p.phaseSeconds[k] = linear(phases, names[k]);
    for (double d : {p.minDistance, p.maxDistance})
      if (!(p.phaseSeconds[k].slope * d + p.phaseSeconds[k].intercept > 0.0))
        phases.fail(names[k], fmt::format("lasts no time at {} m, inside valid_distance_m", d));
  }
  phases.finish();
  const Json& tau = doc.array(top.required("tau"), "tau");
  for (std::size_t i = 0; i < tau.size(); ++i) {
    p.tau.push_back(doc.number(tau[i], JsonDocument::index("tau", i)));
    if (i > 0 && !(p.tau[i] > p.tau[i - 1])) doc.fail(JsonDocument::index("tau", i), "expected samples in increasing order");
  }
  if (p.tau.size() < 2) doc.fail("tau", "expected at least two samples");
  const auto perSample = [&](JsonObject& o, std::string_view key) {
    std::vector<Linear> laws = linears(o, key);
    if (laws.size() != p.tau.size()) o.fail(key, fmt::format("expected {} laws, one per tau sample", p.tau.size()));
    return laws;
  };
  JsonObject angles(doc, top.required("angles"), "angles");
  for (int i = 0; i < kAngleCount; ++i) p.angles[i] = perSample(angles, kAngleNames[i]);
  angles.finish();
  p.rootForward = perSample(top, "root_forward");
  p.rootHeight = perSample(top, "root_height");
  allowDescriptions(top);
  top.finish();
  return p;
}

}  // namespace hashire::motion
