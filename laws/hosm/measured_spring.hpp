// MeasuredSpringForce: the leg spring's true force, as an instrumented (load-cell) spring
// would measure it on a robot whose spring may have failed:
//     tau_s = s (-K q2 - D q2')      [N]
// K, D the robot's intact spring (SpringyDip params), s the factor the plant reports
// (sig::passive_scale of robots::PassiveFailurePlant: 1 intact, the failure fraction after).
// The "true spring force" variant of the HOSM scenario feeds it to TorqueMap's sig::tau_s.
// Ports: in sig::q<3>, sig::dq<3>, sig::passive_scale; out sig::tau_s [N]. Direct
// feedthrough, stateless; a non-finite result gives 0.
#pragma once

#include <cmath>
#include <string_view>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/robots/dip/passive_failure.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::laws {

struct MeasuredSpringForce {
  static constexpr std::string_view name = "measured_spring_force";
  using scalar = double;
  using inputs = signals<sig::dip_q<3>, sig::dip_dq<3>, sig::passive_scale>;
  using outputs = signals<sig::tau_s>;
  static constexpr bool direct_feedthrough = true;
  struct state {};

  explicit MeasuredSpringForce(const robots::SpringyDip<double>& robot) : robot_(robot) {}
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const Eigen::Vector3d& q = get<sig::q<3>>(in);
    const Eigen::Vector3d& dq = get<sig::dq<3>>(in);
    const double f = get<sig::passive_scale>(in) * robot_.spring_force(q(1), dq(1));
    get<sig::tau_s>(out) = std::isfinite(f) ? f : 0.0;
  }

 private:
  robots::SpringyDip<double> robot_;
};

}  // namespace monopod::laws
