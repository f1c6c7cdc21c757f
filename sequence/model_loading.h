#pragma once
// Where the fitted models live and how tools load them.

#include <string>

#include "motion/models/jumping_model.h"
#include "motion/models/running_model.h"

namespace hashire::sequence {

// The committed models of this checkout (motion/models/).
inline const char* kDefaultModelDir = HASHIRE_SOURCE_DIR "/motion/models";

// form: "sine" (the paper's model), "fourier", or "default": whichever of the two files states the
// lower held-out error (leave one subject out; `hashire fit` writes it), the sine on a tie.
std::string resolveRunningForm(const std::string& dir, const std::string& form);
motion::RunningModel loadRunningModel(const std::string& dir, const std::string& form);
motion::JumpingModel loadJumpingModel(const std::string& dir);

}  // namespace hashire::sequence
