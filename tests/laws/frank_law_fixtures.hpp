// Shared pieces of the FRANK law tests: random stance states, and the commanded-jounce
// check's independent path (the hip law evaluated inside the model's jets).
#pragma once

#include <random>

#include <Eigen/Core>

#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/laws/frank/hopfl.hpp>

namespace frank_law_test {
using Vec6 = Eigen::Matrix<double, 6, 1>;
using monopod::robots::Frank;

// A stance state (foot pinned at the origin), leg compressed, moving.
inline void random_stance(std::mt19937& rng, const monopod::robots::FrankParams& p, Vec6& q, Vec6& v) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q << 0.0, 0.0, 0.25 * u(rng), 0.2 * u(rng), p.l0 - 0.07 + 0.05 * u(rng), 0.02 * u(rng);
  v << 0.0, 0.0, 1.5 * u(rng), 1.5 * u(rng), 1.2 * u(rng), 0.8 * u(rng);
}

// L'''' of the closed loop with the hip current u_hip(t) = h(q(t), v(t)) evaluated on the
// state jets (the composite path, without eq. 7-8's decomposition) for a given u_leg.
inline double composite_jounce(const monopod::laws::HipPfl& hip, const monopod::laws::FrankStanceJets& jets,
                               const Vec6& q, const Vec6& v, double u_leg) {
  using namespace monopod::laws;
  const double u = hip.current(q, v);
  const Vec6 a0 = jets.accel(q, v, u_leg, u);
  Eigen::Matrix<Dual1, 6, 1> q1, v1;
  FrankStanceJets::state_jet1(q, v, a0, q1, v1);
  const double du = detail::d1(hip.current(q1, v1));
  const Vec6 a1 = jets.jerk(q, v, a0, u_leg, u, du);
  Eigen::Matrix<Dual2, 6, 1> q2, v2;
  FrankStanceJets::state_jet2(q, v, a0, a1, q2, v2);
  const double ddu = detail::d2(hip.current(q2, v2));
  return jets.jounce(q, v, a0, a1, u_leg, u, du, ddu)(Frank<double>::iL);
}

// u_hip'' of the hip law along the jets at SEA current u_leg (the stance jets evaluated at it).
inline double composite_hip_ddu(const monopod::laws::HipPfl& hip, const monopod::laws::FrankStanceJets& jets,
                                 const Vec6& q, const Vec6& v, double u_leg) {
  using namespace monopod::laws;
  const double u = hip.current(q, v);
  const Vec6 a0 = jets.accel(q, v, u_leg, u);
  Eigen::Matrix<Dual1, 6, 1> q1, v1;
  FrankStanceJets::state_jet1(q, v, a0, q1, v1);
  const double du = detail::d1(hip.current(q1, v1));
  const Vec6 a1 = jets.jerk(q, v, a0, u_leg, u, du);
  Eigen::Matrix<Dual2, 6, 1> q2, v2;
  FrankStanceJets::state_jet2(q, v, a0, a1, q2, v2);
  return detail::d2(hip.current(q2, v2));
}
}  // namespace frank_law_test
