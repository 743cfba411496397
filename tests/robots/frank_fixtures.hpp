// Random FRANK states for the model tests: configurations near the hopping range (leg within
// 20 cm of its stop, angles within about 0.6 rad), rates of a few rad/s and m/s.
#pragma once

#include <random>

#include <Eigen/Core>

#include <monopod/robots/frank/frank.hpp>

namespace frank_test {

using Vec6 = Eigen::Matrix<double, 6, 1>;

struct State {
  Vec6 q, v;
};

inline State random_state(std::mt19937& rng, const monopod::robots::FrankParams& p) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  s.q << 0.3 * u(rng), 0.2 + 0.2 * u(rng), 0.6 * u(rng), 0.6 * u(rng), p.l0 - 0.1 - 0.1 * u(rng), 0.03 * u(rng);
  s.v << 2.0 * u(rng), 2.0 * u(rng), 4.0 * u(rng), 4.0 * u(rng), 1.5 * u(rng), 1.0 * u(rng);
  return s;
}

// The robot with friction removed (for the energy tests).
inline monopod::robots::FrankParams frictionless(monopod::robots::FrankParams p = {}) {
  p.b1 = p.b2 = p.f1 = p.f2 = 0.0;
  return p;
}

template <class M>
double rel_diff(const M& a, const M& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-300, b.cwiseAbs().maxCoeff());
}

}  // namespace frank_test
