// FixedModelEvaluation<S, Robot>: the DIP family's fixed-base model, evaluated once per
// controller evaluation and published on the bus for every block that needs it.
//
// It computes robots::dip::fixed_model (robots/dip/fixed_model.hpp): the eq. (7) matrices
// H (4x4) and C (4) of Gamba & Featherstone, ICRA 2021, over joints (0, 1, 2, 3), and the
// CoM offset cx, from one trigonometry of (q1, q2, q3). BalanceLaw (L, L', L'', Y1, Y2 in
// output, Y1, Y2 again in update) and TorqueMap (the eq. 21 solve) declare sig::dip_model as
// an optional input: placed before them in a chain, this block replaces their three
// evaluations per tick by one; without it each computes its own, with the same result bit
// for bit (the same function on the same numbers). They use the published model only if it
// was evaluated at exactly their q and dq (robots::dip::evaluated_at), so a model of other
// joint values (a renamed or filtered q) is never used in place of theirs.
//
//     Command | PreviewFilter | ZeroInsertion | FixedModelEvaluation | BalanceLaw | TorqueMap
//
// Faults: a non-finite or implausible q or dq (laws::detail::input_faults) is not evaluated:
// the output is FixedModel::Zero() (valid = false), and the readers, which test their own
// inputs first, report the fault.
//
// Ports (n = Robot::fixed_dofs: 3 springy, 2 rigid)
//   inputs   sig::q<n>   [rad, m, rad]         fixed-base joint positions
//            sig::dq<n>  [rad/s, m/s, rad/s]   joint velocities
//   outputs  sig::dip_model  (struct)          robots::dip::FixedModel<S>: H, C, cx, q, dq
//   direct feedthrough: yes. Stateless.
#pragma once

#include <string_view>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/robots/dip/fixed_model.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(dip_model, "-", "fixed-base model of eq. (7) at the current q, dq (H, C, cx), shared by the laws");
}  // namespace tag
namespace sig {
using dip_model = struct_signal<tag::dip_model, robots::dip::FixedModel>;
}  // namespace sig
}  // namespace monopod

namespace monopod::laws {

template <class S, class Robot = robots::SpringyDip<S>>
struct FixedModelEvaluation {
  static constexpr std::string_view name = "fixed_model";  // chain.named<"fixed_model">()
  static constexpr int n = Robot::fixed_dofs;
  using scalar = S;
  using inputs = signals<sig::q<n>, sig::dq<n>>;
  using outputs = signals<sig::dip_model>;
  static constexpr bool direct_feedthrough = true;
  using robot_type = Robot;
  struct state {};

  explicit FixedModelEvaluation(const Robot& robot) : robot_(robot) {}

  state initial_state() const { return {}; }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const auto& q = get<sig::q<n>>(in);
    const auto& dq = get<sig::dq<n>>(in);
    auto& m = get<sig::dip_model>(out);
    if (any(detail::screen_inputs(q, dq))) {
      m = robots::dip::FixedModel<S>::Zero();
      return;
    }
    robots::dip::fixed_model_into<S>(robot_, q, dq, m);
  }

  [[nodiscard]] const Robot& robot() const noexcept { return robot_; }

 private:
  Robot robot_;
};

template <class Robot>
FixedModelEvaluation(const Robot&) -> FixedModelEvaluation<typename Robot::Scalar, Robot>;

}  // namespace monopod::laws
