// LagReference: what the linear theory says qa does for the command, as a block with
// continuous state, integrated by the closed loop together with the plant.
//
// Gamba & Featherstone, ICRA 2021, eq. (20) with its pole-role erratum (docs/modeling.md, "Eq. (20) erratum"): with
// the zeros placed at poles 2 and 3 the closed loop from qc to qa is the first-order lag
//     qa / qc = 1 / (1 - s / lambda1),   i.e.   q_t' = lambda1 (q_t - qc),
// lambda1 < 0 the bandwidth pole [rad/s], q_t(t0) given (the robot's qa when tracking starts).
// Ports: in sig::qc [rad]; out sig::q_t [rad]. Continuous state z = (q_t), size 1; no
// direct feedthrough (the output is the state). No discrete state.
#pragma once

#include <string_view>

#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/signals.hpp>

namespace monopod::laws {

struct LagReference {
  static constexpr std::string_view name = "lag_reference";  // chain.named<"lag_reference">()
  using scalar = double;
  using inputs = signals<sig::qc>;
  using outputs = signals<sig::q_t>;
  static constexpr bool direct_feedthrough = false;
  static constexpr int continuous_size = 1;
  struct state {};

  LagReference(double lambda1, double q_t0) : lambda1_{lambda1}, q_t0_{q_t0} {
    if (!(lambda1 < 0.0) || !(lambda1 > -1e300))
      throw std::invalid_argument("lambda1 = " + std::to_string(lambda1) + ", should be a finite number < 0 (rad/s)");
  }

  state initial_state() const { return {}; }
  Eigen::Matrix<double, 1, 1> initial_continuous() const { return Eigen::Matrix<double, 1, 1>::Constant(q_t0_); }

  template <class In, class Out>
  void output(const state&, const Eigen::Matrix<double, 1, 1>& z, const In&, Out& out, double) const {
    get<sig::q_t>(out) = z(0);
  }
  template <class In>
  void derivative(const state&, const Eigen::Matrix<double, 1, 1>& z, const In& in, Eigen::Matrix<double, 1, 1>& dz,
                  double) const {
    dz(0) = lambda1_ * (z(0) - get<sig::qc>(in));
  }

 private:
  double lambda1_, q_t0_;
};

}  // namespace monopod::laws
