#pragma once
// The fitted models committed in motion/models/, loaded once per test binary: what the motion tests
// run against, as `hashire` would load them by default.

#include "motion/models/model_files.h"

namespace hashire::motion {

struct CommittedModels {
  RunningModel running{runningModelFromJson(readTextFile(HASHIRE_SOURCE_DIR "/motion/models/running_sine.json"),
                                            HASHIRE_SOURCE_DIR "/motion/models/running_sine.json")};
  JumpingModel jumping{jumpingModelFromJson(readTextFile(HASHIRE_SOURCE_DIR "/motion/models/jumping.json"),
                                            HASHIRE_SOURCE_DIR "/motion/models/jumping.json")};
};

inline const CommittedModels& committedModels() {
  static const CommittedModels models;
  return models;
}

}  // namespace hashire::motion
