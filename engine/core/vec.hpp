#pragma once
// Eigen fixed-size vectors per dimension: the pair-level maths is written once for d = 1, 2, 3.
#include <Eigen/Core>

namespace rsph {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

}  // namespace rsph
