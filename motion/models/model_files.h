#pragma once
// The fitted models on disk: human-readable JSON (docs/motion.md), with the parameters, where they
// came from (clips, measured speeds and distances) and how well they fit (per-angle RMSE in and out
// of sample). Writing is deterministic (fixed key order and number formatting), so that
// `hashire fit` reproduces the committed files byte for byte.

#include <string>
#include <vector>

#include "base/text_file.h"  // readTextFile: callers load the text, then parse it
#include "motion/angles.h"
#include "motion/models/jumping_model.h"
#include "motion/models/running_model.h"

namespace hashire::motion {

struct ClipReport {
  std::string file;         // as listed in the clip manifest
  std::string subject;      // who was captured
  double measure = 0.0;     // speed (km/h) or distance (m)
  std::string detail;       // e.g. "1 stride, 0.80 s from the right foot strike at 0.42 s"
  Angles rmseDeg{};         // the model at this clip's speed/distance against the clip
  Angles heldOutRmseDeg{};  // the model fitted without any clip of this subject
};

struct ModelProvenance {
  std::string source = "hashire fit";
  std::vector<ClipReport> clips;
  // The mean over subjects of the held-out RMSE (mean over the eight angles and the subject's clips).
  double heldOutMeanRmseDeg = 0.0;
};

// The held-out error a model file states (its "held_out_mean_rmse_deg"), so that the running form
// with the lower one can be the default.
double heldOutMeanRmse(const std::string& text, const std::string& file);

std::string runningModelToJson(const RunningModelParameters& p, const ModelProvenance& provenance);
std::string jumpingModelToJson(const JumpingModelParameters& p, const ModelProvenance& provenance);

// Throw UserError naming the file and field on anything malformed.
RunningModelParameters runningModelFromJson(const std::string& text, const std::string& file);
JumpingModelParameters jumpingModelFromJson(const std::string& text, const std::string& file);

}  // namespace hashire::motion
