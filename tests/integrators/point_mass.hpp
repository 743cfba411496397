// A 2.5 kg point mass on the compliant ground, the 5-state system of the contact tests:
// state (y, dy, x, dx, u) in m, m/s, m, m/s, m. Gravity is rotated by theta in the ground
// frame (a slope): normal component -g cos(theta), tangential +g sin(theta) (downhill = +x).
#pragma once

#include <cmath>

#include <Eigen/Core>

#include <monopod/robots/contact/compliant.hpp>

namespace monopod::integrators::test {

struct PointMassOnGround {
  using vector = Eigen::Matrix<double, 5, 1>;
  double m = 2.5, g = 9.81, theta = 0.0;
  contact::Compliant ground{};
  void operator()(double, const vector& s, vector& ds) const {
    const auto c = ground.force(s[0], s[3], s[1], s[4]);
    ds[0] = s[1];
    ds[1] = c.fy / m - g * std::cos(theta);
    ds[2] = s[3];
    ds[3] = c.fx / m + g * std::sin(theta);
    ds[4] = c.du;
  }
};

}  // namespace monopod::integrators::test
