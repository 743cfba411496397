// Test problems with closed-form solutions, shared by the integrator tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace monopod::integrators::test {

// x0' = x1, x1' = -x0 (harmonic oscillator) and x2' = x2 cos t (non-autonomous, nonlinear in
// t), so that a wrong node c_i shows up as a lost order. x(0) = (1, 0, 1):
// x = (cos t, -sin t, exp(sin t)).
struct OscillatorAndExp {
  using vector = Eigen::Matrix<double, 3, 1>;
  long calls = 0;
  void operator()(double t, const vector& x, vector& dx) {
    ++calls;
    dx[0] = x[1];
    dx[1] = -x[0];
    dx[2] = x[2] * std::cos(t);
  }
  static vector initial() { return vector(1.0, 0.0, 1.0); }
  static vector exact(double t) { return vector(std::cos(t), -std::sin(t), std::exp(std::sin(t))); }
};

// Least-squares slope of log(err) against log(h): the measured order of convergence.
inline double fitted_order(const std::vector<double>& h, const std::vector<double>& err) {
  const std::size_t n = h.size();
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double lx = std::log(h[i]), ly = std::log(err[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace monopod::integrators::test
