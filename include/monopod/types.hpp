// Fixed-size Eigen aliases used across monopod. Dimensions are `int`, as in Eigen.
#pragma once

#include <Eigen/Core>

namespace monopod {

template <class S, int N>
using Vec = Eigen::Matrix<S, N, 1>;
template <class S, int R, int C>
using Mat = Eigen::Matrix<S, R, C>;

using Vec2 = Vec<double, 2>;
using Vec3 = Vec<double, 3>;
using Vec4 = Vec<double, 4>;
using Vec5 = Vec<double, 5>;
using Mat3 = Mat<double, 3, 3>;
using Mat4 = Mat<double, 4, 4>;
using Mat5 = Mat<double, 5, 5>;

}  // namespace monopod
