#pragma once
// The fitted models committed in motion/models/, loaded once per test binary: what the motion tests
// run against, as `hashire` would load them by default (the running form with the lower held-out
// error), and the paper's sine beside it.

#include <string>

#include "motion/models/model_files.h"

namespace hashire::motion {

inline std::string committedModelPath(const std::string& name) { return std::string(HASHIRE_SOURCE_DIR "/motion/models/") + name; }

inline RunningModel committedRunningModel(const std::string& form) {
  std::string chosen = form;
  if (form == "default") {
    const std::string sine = committedModelPath("running_sine.json"), fourier = committedModelPath("running_fourier.json");
    chosen = heldOutMeanRmse(readTextFile(fourier), fourier) < heldOutMeanRmse(readTextFile(sine), sine) ? "fourier" : "sine";
  }
  const std::string path = committedModelPath("running_" + chosen + ".json");
  return RunningModel(runningModelFromJson(readTextFile(path), path));
}

struct CommittedModels {
  RunningModel running = committedRunningModel("default");
  RunningModel sine = committedRunningModel("sine");
  JumpingModel jumping{jumpingModelFromJson(readTextFile(committedModelPath("jumping.json")), committedModelPath("jumping.json"))};
};

inline const CommittedModels& committedModels() {
  static const CommittedModels models;
  return models;
}

}  // namespace hashire::motion
