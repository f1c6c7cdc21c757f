#include "sequence/model_loading.h"

#include <filesystem>
#include <stdexcept>

#include "base/user_error.h"
#include "motion/models/model_files.h"

namespace hashire::sequence {

namespace {
template <typename Model, typename Read>
Model build(const std::string& path, Read read) {
  try {
    return Model(read(readTextFile(path), path));
  } catch (const std::invalid_argument& e) {
    throw UserError(SourceLocation{path, 0, 0, {}}, e.what());
  }
}
}  // namespace

std::string resolveRunningForm(const std::string& dir, const std::string& form) {
  if (form != "sine" && form != "fourier" && form != "default")
    throw UserError(SourceLocation{{}, 0, 0, "--form"}, "expected default, sine (the paper's model) or fourier, got '" + form + "'");
  if (form != "default") return form;
  auto heldOut = [&](const char* name) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    return motion::heldOutMeanRmse(readTextFile(path), path);
  };
  return heldOut("running_fourier.json") < heldOut("running_sine.json") ? "fourier" : "sine";
}

motion::RunningModel loadRunningModel(const std::string& dir, const std::string& form) {
  return build<motion::RunningModel>((std::filesystem::path(dir) / ("running_" + resolveRunningForm(dir, form) + ".json")).string(),
                                     motion::runningModelFromJson);
}

motion::JumpingModel loadJumpingModel(const std::string& dir) {
  return build<motion::JumpingModel>((std::filesystem::path(dir) / "jumping.json").string(), motion::jumpingModelFromJson);
}

}  // namespace hashire::sequence
