#pragma once
// Eigen fixed-size vectors per dimension: the pair-level maths is written once for d = 1, 2, 3.
#include <Eigen/Core>

namespace rsph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

template <int D>
concept SupportedDimension = (D == 1 || D == 2 || D == 3);

}  // namespace rsph
