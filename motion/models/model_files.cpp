#include "motion/models/model_files.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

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

class Reader {
 public:
  Reader(const std::string& text, std::string file) : file_(std::move(file)) {
    try {
      doc_ = ordered_json::parse(text);
    } catch (const ordered_json::exception& e) {
      throw UserError(SourceLocation{file_, 0, 0, {}}, std::string("invalid JSON: ") + e.what());
    }
  }
  const ordered_json& doc() const { return doc_; }
  [[noreturn]] void fail(const std::string& field, const std::string& m) const { throw UserError(SourceLocation{file_, 0, 0, field}, m); }
  const ordered_json& at(const ordered_json& j, const std::string& key, const std::string& field) const {
    if (!j.is_object() || !j.contains(key)) fail(field + (field.empty() ? "" : ".") + key, "missing");
    return j.at(key);
  }
  double number(const ordered_json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "expected a finite number");
    return v;
  }
  Linear linear(const ordered_json& j, const std::string& field) const {
    if (!j.is_array() || j.size() != 2) fail(field, "expected [slope, intercept]");
    return {number(j[0], field + "[0]"), number(j[1], field + "[1]")};
  }
  std::vector<Linear> linears(const ordered_json& j, const std::string& field) const {
    if (!j.is_array()) fail(field, "expected an array of [slope, intercept]");
    std::vector<Linear> out;
    for (std::size_t i = 0; i < j.size(); ++i) out.push_back(linear(j[i], fmt::format("{}[{}]", field, i)));
    return out;
  }

 private:
  std::string file_;
  ordered_json doc_;
};

void checkKind(const Reader& r, const char* kind) {
  const auto& k = r.at(r.doc(), "model", "");
  if (!k.is_string() || k.get<std::string>() != kind) r.fail("model", fmt::format("expected \"{}\"", kind));
}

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
  const Reader r(text, file);
  checkKind(r, "running");
  const auto& d = r.doc();
  RunningModelParameters p;
  const auto& form = r.at(d, "form", "");
  if (form == "sine")
    p.form = RunningForm::kSine;
  else if (form == "fourier")
    p.form = RunningForm::kFourier;
  else
    r.fail("form", "expected \"sine\" or \"fourier\"");
  const auto& h = r.at(d, "harmonics", "");
  if (!h.is_number_integer() || h.get<int>() < 1 || h.get<int>() > 16) r.fail("harmonics", "expected an integer from 1 to 16");
  p.harmonics = h.get<int>();
  const auto& valid = r.at(d, "valid_speed_kmh", "");
  if (!valid.is_array() || valid.size() != 2) r.fail("valid_speed_kmh", "expected [min, max]");
  p.minSpeedKmh = r.number(valid[0], "valid_speed_kmh[0]");
  p.maxSpeedKmh = r.number(valid[1], "valid_speed_kmh[1]");
  p.omega = r.linear(r.at(d, "omega", ""), "omega");
  const auto& angles = r.at(d, "angles", "");
  for (int i = 0; i < kAngleCount; ++i) {
    const std::string name(kAngleNames[i]);
    const auto& a = r.at(angles, name, "angles");
    const std::string at = "angles." + name;
    p.offset[i] = r.linear(r.at(a, "offset", at), at + ".offset");
    if (p.form == RunningForm::kSine) {
      p.amplitude[i] = r.linear(r.at(a, "amplitude", at), at + ".amplitude");
      p.phase[i] = r.linear(r.at(a, "phase", at), at + ".phase");
    } else {
      p.sinTerms[i] = r.linears(r.at(a, "sin", at), at + ".sin");
      p.cosTerms[i] = r.linears(r.at(a, "cos", at), at + ".cos");
    }
  }
  const auto& root = r.at(d, "root_height", "");
  p.rootOffset = r.linear(r.at(root, "offset", "root_height"), "root_height.offset");
  p.rootAmplitude = r.linear(r.at(root, "amplitude", "root_height"), "root_height.amplitude");
  p.rootPhase = r.linear(r.at(root, "phase0", "root_height"), "root_height.phase0");
  const auto& surge = r.at(d, "root_surge", "");
  p.surgeSin = r.linear(r.at(surge, "sin2", "root_surge"), "root_surge.sin2");
  p.surgeCos = r.linear(r.at(surge, "cos2", "root_surge"), "root_surge.cos2");
  p.stanceFraction = r.linear(r.at(d, "stance_fraction", ""), "stance_fraction");
  const auto& ranges = r.at(d, "captured_range_deg", "");
  for (int i = 0; i < kAngleCount; ++i) {
    const std::string name(kAngleNames[i]);
    const Linear range = r.linear(r.at(ranges, name, "captured_range_deg"), "captured_range_deg." + name);  // [min, max]
    if (!(range.slope < range.intercept)) r.fail("captured_range_deg." + name, "expected [min, max] with min < max");
    p.capturedRange[i] = {range.slope, range.intercept};
  }
  return p;
}

double heldOutMeanRmse(const std::string& text, const std::string& file) {
  const Reader r(text, file);
  return r.number(r.at(r.doc(), "held_out_mean_rmse_deg", ""), "held_out_mean_rmse_deg");
}

JumpingModelParameters jumpingModelFromJson(const std::string& text, const std::string& file) {
  const Reader r(text, file);
  checkKind(r, "jumping");
  const auto& d = r.doc();
  JumpingModelParameters p;
  const auto& valid = r.at(d, "valid_distance_m", "");
  if (!valid.is_array() || valid.size() != 2) r.fail("valid_distance_m", "expected [min, max]");
  p.minDistance = r.number(valid[0], "valid_distance_m[0]");
  p.maxDistance = r.number(valid[1], "valid_distance_m[1]");
  const auto& phases = r.at(d, "phase_seconds", "");
  const char* names[] = {"countermovement", "push_off", "flight", "landing"};
  for (int k = 0; k < kJumpPhaseCount; ++k)
    p.phaseSeconds[k] = r.linear(r.at(phases, names[k], "phase_seconds"), std::string("phase_seconds.") + names[k]);
  const auto& tau = r.at(d, "tau", "");
  if (!tau.is_array()) r.fail("tau", "expected an array");
  for (std::size_t i = 0; i < tau.size(); ++i) p.tau.push_back(r.number(tau[i], fmt::format("tau[{}]", i)));
  const auto& angles = r.at(d, "angles", "");
  for (int i = 0; i < kAngleCount; ++i) {
    const std::string name(kAngleNames[i]);
    p.angles[i] = r.linears(r.at(angles, name, "angles"), "angles." + name);
  }
  p.rootForward = r.linears(r.at(d, "root_forward", ""), "root_forward");
  p.rootHeight = r.linears(r.at(d, "root_height", ""), "root_height");
  return p;
}

}  // namespace hashire::motion
