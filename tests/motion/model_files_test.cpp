#include "motion/models/model_files.h"

#include <gtest/gtest.h>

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

TEST(ModelFiles, MalformedFilesNameTheField) {
  auto errorOf = [](const std::string& text) {
    try {
      runningModelFromJson(text, "m.json");
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(errorOf(R"({"model": "jumping"})"), "m.json: model: expected \"running\"");
  EXPECT_EQ(errorOf(R"({"model": "running", "form": "cubic"})"), "m.json: form: expected \"sine\" or \"fourier\"");
  std::string broken = committed("running_sine.json");
  broken.replace(broken.find("\"omega\": ["), 10, "\"omega\": [\"x\", ");
  EXPECT_EQ(errorOf(broken), "m.json: omega: expected [slope, intercept]");
}

}  // namespace
}  // namespace hashire::motion
