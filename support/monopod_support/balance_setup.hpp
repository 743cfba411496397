// The robot, the balance controller and the start states every benchmark shares, so that
// the monopod and MuJoCo (or dynamic-baseline) sides of each ratio run the same problem.
//
// Controller: Command | PreviewFilter<N> | ZeroInsertion | BalanceLaw<relative> | TorqueMap,
// poles (-20, -20, -20), zeros (-20, -20), Tc table over qa in [-1.5, 1.5] rad, the ICRA
// 2021 robot. Its command is the ICRA 2021 tracking sequence (ramps, holds, a sine) so that
// the Tc lookups and the preview window see a moving command, not a constant.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <monopod/closed_loop.hpp>
#include <monopod/compose.hpp>
#include <monopod/controller.hpp>
#include <monopod/laws/primitives/constant.hpp>
#include <monopod/robots/contact/compliant.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace monopod::bench {

using Robot = robots::SpringyDip<double>;
using Plant = robots::ContactPlant<Robot>;
using robots::Angle;
constexpr int NX = Plant::state_size;

inline const Robot& icra_robot() {
  static const Robot r{robots::presets::icra2021()};
  return r;
}
inline const laws::BalancePoles<double>& poles() {
  static const laws::BalancePoles<double> p{-20.0, -20.0, -20.0};
  return p;
}
inline const laws::TcTable<double, 129>& tc_table() {
  static const auto t = laws::balanced_tc_table<129>(icra_robot(), Angle::relative, -1.5, 1.5);
  return t;
}

// The command the controller tracks; the first ramp starts after 0.2 s of hold.
inline laws::Schedule<double, 16> tracking_schedule() { return laws::icra2021_tracking<double>(0.2); }

template <int N>
auto make_controller(double tick, const laws::Schedule<double, 16>& schedule = tracking_schedule(),
                     const laws::BalancePoles<double>& p = poles()) {
  laws::IcraBalanceOptions o;
  o.poles = p;
  o.zero2 = p.lambda2;
  o.zero3 = p.lambda3;
  o.qa_min = -1.5;
  o.qa_max = 1.5;
  return laws::icra_balance<N>(icra_robot(), schedule, tick, o);
}
template <int N>
using BalanceChain = decltype(make_controller<N>(1e-3));

// A controller state with a full preview window at t0, as a running controller has: the
// initial (empty-window) state would take the cheap under-run branch for N ticks.
template <class Chain>
typename Chain::state primed_controller_state(const Chain& c, double t0, double tick) {
  monopod::Controller<Chain> ctl{c, tick};
  ctl.initialize(t0);
  return ctl.state();
}

// The balance point for qa = q3 = 0 (q1 ~ 0.539 rad, q2 ~ -0.00968 m).
inline Eigen::Vector3d balanced_joints() { return robots::balance_point(icra_robot(), 0.0, Angle::relative).q; }

// Foot depth at which the compliant normal force carries the weight: sqrt(d) Kn d = m g.
inline double static_contact_depth() {
  const double w = icra_robot().total_mass() * icra_robot().params().g;
  return std::cbrt(std::pow(w / contact::CompliantParams{}.Kn, 2.0));
}

// Standing at rest near the balanced pose, foot at the static contact depth.
inline Plant::vector standing_state() {
  const Eigen::Vector3d qj = balanced_joints();
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, -static_contact_depth(), qj(0), qj(1), 0.0;
  dq.setZero();
  return Plant::pack(q, dq);
}

// The hip torque that holds the balanced pose [N m], held constant: the controller
// replaced by nothing, to time the plant side alone.
using ConstantTorque = Constant<sig::tau3>;
inline ConstantTorque balanced_torque() {
  const Eigen::Vector3d q = balanced_joints();
  return {icra_robot().bias_fixed(q, Eigen::Vector3d::Zero())(2)};
}

inline const Plant& plant() {
  static const Plant p{icra_robot(), contact::Compliant{}};
  return p;
}

// Joint states (q, dq) scattered around the balance point, as a balancing robot sees them.
struct JointState {
  Eigen::Vector3d q, dq;
};
inline std::vector<JointState> near_balance_states(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d q0 = balanced_joints();
  std::vector<JointState> out(static_cast<std::size_t>(count));
  for (auto& s : out) {
    s.q = q0 + Eigen::Vector3d(0.05 * unit(rng), 0.002 * unit(rng), 0.2 * unit(rng));
    s.dq = Eigen::Vector3d(0.3 * unit(rng), 0.02 * unit(rng), 1.0 * unit(rng));
  }
  return out;
}

// Floating-base states anywhere in a wide range, for the H and C benchmarks.
struct FloatingState {
  Eigen::Matrix<double, 5, 1> q, dq;
};
inline std::vector<FloatingState> random_floating_states(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<FloatingState> out(static_cast<std::size_t>(count));
  for (auto& s : out) {
    s.q << unit(rng), 0.5 + 0.5 * unit(rng), 1.5 * unit(rng), 0.05 * unit(rng), 3.0 * unit(rng);
    for (int i = 0; i < 5; ++i) s.dq(i) = 2.0 * unit(rng);
  }
  return out;
}

[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "monopod_bench: %s\n", what);
  std::exit(1);
}

}  // namespace monopod::bench
