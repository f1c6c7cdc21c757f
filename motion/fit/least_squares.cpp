#include "motion/fit/least_squares.h"

#include <Eigen/Dense>

namespace hashire::motion {

Linear fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd design(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) design(i, 0) = x[static_cast<std::size_t>(i)], design(i, 1) = 1.0;
  const Eigen::VectorXd c = design.colPivHouseholderQr().solve(Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  return {c(0), c(1)};
}

}  // namespace hashire::motion
