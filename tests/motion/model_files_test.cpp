#include "motion/models/model_files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "base/user_error.h"

namespace hashire::motion {
namespace {

std::string committed(const char* name) { return readTextFile(std::string(HASHIRE_SOURCE_DIR "/motion/models/") + name); }

TEST(ModelFiles, RunningModelsRoundTripThroughJson) {
  for (const char* name : {"running_sine.json", "running_fourier.json"}) {
    const auto p = runningModelFromJson(committed(name), name);
    const auto again = runningModelFromJson(runningModelToJson(p, {}), "again");
    const RunningModel a(p), b(again);
    for (double v : {9.0, 12.0, 17.5})
      for (double phase : {0.0, 1.0, 4.0}) {
        const Angles x = a.angles(v, phase), y = b.angles(v, phase);
        for (int i = 0; i < kAngleCount; ++i) EXPECT_NEAR(x[i], y[i], 1e-6) << name;
        EXPECT_NEAR(a.rootHeight(v, phase), b.rootHeight(v, phase), 1e-9);
      }
    EXPECT_EQ(a.minSpeed(), b.minSpeed());
  }
}

TEST(ModelFiles, JumpingModelRoundTripsThroughJson) {
  const auto p = jumpingModelFromJson(committed("jumping.json"), "jumping.json");
  const JumpingModel a(p), b(jumpingModelFromJson(jumpingModelToJson(p, {}), "again"));
  for (double d : {0.5, 1.0, 2.0})
    for (double s : {0.0, 0.7, 1.3, 2.0}) EXPECT_NEAR(a.pose(d, s).angles[kThigh], b.pose(d, s).angles[kThigh], 1e-6);
  EXPECT_NEAR(a.durationSeconds(1.0), b.durationSeconds(1.0), 1e-9);
}

TEST(ModelFiles, CommittedModelsRecordTheirClipsAndErrors) {
  const std::string text = committed("running_sine.json");
  for (const char* clip : {"16_35.bvh", "09_07.bvh", "09_01.bvh", "102_10.bvh"}) EXPECT_NE(text.find(clip), std::string::npos) << clip;
  EXPECT_NE(text.find("held_out_rmse_deg"), std::string::npos);
  EXPECT_NE(text.find("held_out_mean_rmse_deg"), std::string::npos);
  EXPECT_NE(committed("jumping.json").find("105_41.bvh"), std::string::npos);
}

// What reading `text` with `read` says: its UserError, or "(no error)".
template <typename Read>
std::string errorOf(Read read, const std::string& text, const char* file) {
  try {
    read(text, file);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ModelFiles, MalformedFilesNameTheField) {
  const auto errorOf = [](const std::string& text) { return motion::errorOf(runningModelFromJson, text, "m.json"); };
  EXPECT_EQ(errorOf(R"({"model": "jumping"})"), "m.json:1:11: model: expected \"running\"");
  EXPECT_EQ(errorOf(R"({"model": "running", "form": "cubic"})"), "m.json:1:30: form: expected \"sine\" or \"fourier\"");
  const std::string good = committed("running_sine.json");
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return text;
  };
  EXPECT_EQ(errorOf(edited("\"omega\": [", "\"omega\": [\"x\", ")), "m.json:17:11: omega: expected [slope, intercept]");
  // A typo is not a silent default; a key given twice is not a silent replacement.
  EXPECT_NE(errorOf(edited("\"omega\": [", "\"omgea\": 1, \"omega\": [")).find("m.json:17:2: omgea: unknown field (expected one of: "),
            std::string::npos)
      << errorOf(edited("\"omega\": [", "\"omgea\": 1, \"omega\": ["));
  EXPECT_NE(errorOf(edited("\"harmonics\": 1,", "\"harmonics\": 1, \"harmonics\": 2,")).find("harmonics: appears twice"), std::string::npos);
  EXPECT_NE(errorOf(edited("\"harmonics\": 1", "\"harmonics\": 1.5")).find("harmonics: expected a whole number from 1 to 16"), std::string::npos);
}

TEST(ModelFiles, InconsistentJumpingModelsAreUserErrors) {
  // Each of these would break a promise JumpingModel checks as a bug; the loader must catch it first.
  const auto errorOf = [](const std::string& text) { return motion::errorOf(jumpingModelFromJson, text, "j.json"); };
  const std::string good = committed("jumping.json");
  EXPECT_EQ(errorOf(good), "(no error)");
  nlohmann::json j = nlohmann::json::parse(good);
  auto swapped = j;
  std::swap(swapped["tau"][3], swapped["tau"][4]);
  EXPECT_NE(errorOf(swapped.dump()).find("tau[4]: expected samples in increasing order"), std::string::npos) << errorOf(swapped.dump());
  auto shortAngle = j;
  shortAngle["angles"]["shank"].erase(0);
  EXPECT_NE(errorOf(shortAngle.dump()).find("angles.shank: expected"), std::string::npos) << errorOf(shortAngle.dump());
  EXPECT_NE(errorOf(shortAngle.dump()).find("laws, one per tau sample"), std::string::npos);
  auto noTime = j;
  noTime["phase_seconds"]["flight"] = {0.0, -0.1};
  EXPECT_NE(errorOf(noTime.dump()).find("phase_seconds.flight: lasts no time at"), std::string::npos) << errorOf(noTime.dump());
  auto empty = j;
  empty["valid_distance_m"] = {2.0, 1.0};
  EXPECT_NE(errorOf(empty.dump()).find("valid_distance_m: expected [min, max] with min < max"), std::string::npos);
}

}  // namespace
}  // namespace hashire::motion
