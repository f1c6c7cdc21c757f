#pragma once
// The least-squares line y ≈ slope·x + intercept through a set of points (Eigen's QR); with a single
// distinct x it degenerates gracefully to a constant.

#include <vector>

#include "motion/models/running_model.h"  // Linear

namespace hashire::motion {

Linear fitLine(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace hashire::motion
