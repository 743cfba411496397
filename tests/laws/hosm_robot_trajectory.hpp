// Sensor samples for the HOSM observer tests: the pinned-foot robot (the foot held at the
// origin: stance without slip) with a hip torque that keeps the torso swinging and the
// spring moving; the true spring is the failed one of presets::hosm_failed() (K = 1000,
// D = 8). RK4 at h/10, the torque evaluated at every stage (a continuous controller, as in
// the scenario), one sample every h. The floating regressor's ground force is the exact force
// that holds the foot: f = (H5 ddq5 + C5) on the foot rows with the foot's acceleration zero.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "laws_test_support.hpp"

namespace laws_test {

struct HosmSample {
  double t;
  Eigen::Vector3d q, dq;
  double tau3;
  Eigen::Vector2d foot_force;
};

inline std::vector<HosmSample> hosm_robot_trajectory(double t_end, double h) {
  using Robot = monopod::robots::SpringyDip<double>;
  const Robot truth{monopod::robots::presets::hosm_failed()};
  constexpr int sub = 10;
  const auto torque = [](double t, const Eigen::Vector3d& q, const Eigen::Vector3d& dq) {
    // PD on the relative hip angle toward a two-tone reference: torso swings, spring rings
    const double ref = 0.3 * std::sin(2 * M_PI * 1.1 * t) + 0.15 * std::sin(2 * M_PI * 3.7 * t);
    return -40.0 * (q(2) - ref) - 2.0 * dq(2);
  };
  std::vector<HosmSample> out;
  Eigen::Matrix<double, 6, 1> x;
  x << 0.1, -0.03, -0.2, 0, 0, 0;
  for (int k = 0; k * h <= t_end; ++k) {
    const double t = k * h;
    const Eigen::Vector3d q = x.head<3>(), dq = x.tail<3>();
    const double tau3 = torque(t, q, dq);
    const Eigen::Vector3d ddq = truth.forward_dynamics_fixed(q, dq, tau3);
    Eigen::Matrix<double, 5, 1> q5, v5, a5;
    q5 << 0, 0, q;
    v5 << 0, 0, dq;
    a5 << 0, 0, ddq;
    const Eigen::Matrix<double, 5, 1> hold = truth.mass_matrix(q5) * a5 + truth.bias(q5, v5);
    out.push_back({t, q, dq, tau3, hold.head<2>()});
    for (int i = 0; i < sub; ++i)
      rk4_step<6>(
          [&](double ts, const Eigen::Matrix<double, 6, 1>& y, Eigen::Matrix<double, 6, 1>& dy) {
            const Eigen::Vector3d qs = y.head<3>(), dqs = y.tail<3>();
            dy.head<3>() = dqs;
            dy.tail<3>() = truth.forward_dynamics_fixed(qs, dqs, torque(ts, qs, dqs));
          },
          t + i * h / sub, x, h / sub);
  }
  return out;
}

}  // namespace laws_test
