// BalanceLaw<S, A, Robot>: the pole-placement balance law on a springy (or rigid) leg.
//
// Gamba & Featherstone, ICRA 2021, Sections IV-V, eqs. (4)-(18), with the lost dots restored
// (docs/modeling.md, "Lost dots and the chain L -> cx"). From the measured fixed-base state it computes
//     L   = H11 q1' + H12 q2' + H13 q3'              (eq. 6, angular momentum about the foot)
//     L'  = -m g cx                                  (eq. 4)
//     L'' = -g (H01 q1' + H02 q2' + H03 q3')         (eqs. 5, 8)
// all including the q2 terms (the paper's main point: the spring motion enters the state
// map), the plant coefficients of qa' = Y1 L + Y2 L'' (eq. 13; q2' neglected only here)
//     D = H01 H13 - H11 H03                                        (eq. 12)
//     A = relative, qa = q3:       Y1 = H01/D,          Y2 = H11/(g D)          (eq. 14)
//     A = absolute, qa = q1 + q3:  Y1 = (H01 - H03)/D,  Y2 = (H11 - H13)/(g D)  (HOSM paper)
//     Tc = sqrt(-Y2/Y1),  lambda4 = -1/Tc   (updated every evaluation)
// and the law (eq. 16, output L''' not L''):
//     L''' = kdd L'' + kd L' + kL L + kq (qa - u),   gains of eq. (17)-(18), see pole_placement.hpp.
// cx comes with H and C from the robot's fixed_dynamics (the same trigonometry), not from
// the gravity part of C, which also holds the velocity products.
//
// Singular configurations. If D is near zero (|D| <= tol (|H01 H13| + |H11 H03|)), or
// -Y2/Y1 is not in [tc_min^2, tc_max^2] (this covers Y1 -> 0, Tc -> infinity, and a negative
// Tc^2), the law raises Fault::singular_configuration and uses the last safe (Y1, Y2), held in
// its state by update() (initially the balance point at qa = 0). Non-finite q, dq or u raise
// Fault::nonfinite_input, finite ones beyond monopod::sensor_limit Fault::implausible_input;
// both give L = 0, qa = 0, L''' = 0 and leave the state as it was (nothing is computed).
//
// Robots: SpringyDip<S> (q = (q1, q2, q3)) or RigidDip<S> (q = (q1, q3), joint 2 locked): the
// rigid model is padded to the same eq. (7) form with q2' = 0 (see robots/dip/fixed_model.hpp).
//
// Ports (n = Robot::fixed_dofs: 3 springy, 2 rigid)
//   inputs   sig::q<n>   [rad, m, rad]         fixed-base joint positions
//            sig::dq<n>  [rad/s, m/s, rad/s]   joint velocities
//            sig::u      [rad]                 law input (ZeroInsertion output)
//   outputs  sig::L      [N m s, N m, N m/s]   3   (L, L', L'')
//            sig::qa     [rad]                     q3 or q1 + q3
//            sig::tc     [s]                       Tc used this evaluation
//            sig::Lddd   [N m/s^2]                 L''' commanded
//            sig::law_status                       singular_configuration, nonfinite_input,
//                                                  implausible_input, nonfinite_output
//   optional sig::dip_model                    the model of FixedModelEvaluation, when it
//                                              precedes this block (else evaluated here)
//   direct feedthrough: yes.
#pragma once

#include <string_view>

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/robots/dip/fixed_model.hpp>
#include <monopod/laws/balance/fixed_model_evaluation.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace monopod::laws {

using robots::Angle;

template <class S>
struct BalanceLawOptions {
  S tc_min = S(1e-3);               // [s] smallest Tc accepted as a safe configuration
  S tc_max = S(10);                 // [s] largest (Y1 -> 0 sends Tc to infinity)
  S singular_tolerance = S(1e-6);   // relative threshold on D
  void validate() const {
    const double a = monopod::value_of(tc_min), b = monopod::value_of(tc_max);
    if (!(a > 0.0) || !std::isfinite(a))
      throw std::invalid_argument("tc_min = " + detail::number(a) + ", should be > 0 (s)");
    if (!(b > a) || !std::isfinite(b))
      throw std::invalid_argument("tc_max = " + detail::number(b) + ", should be finite and > tc_min = " +
                                  detail::number(a) + " (s)");
    const double e = monopod::value_of(singular_tolerance);
    if (!(e >= 0.0) || !(e < 1.0))
      throw std::invalid_argument("singular_tolerance = " + detail::number(e) + ", should be in [0, 1)");
  }
};

// Plant coefficients of qa' = Y1 L + Y2 L'' from the eq. (7) matrix, with the safety test.
// Besides Y1, Y2 and Tc, the quantities the law needs from them: inv_Y1 = 1/Y1 (for
// kq = -a0/Y1 and a0 Y2/Y1 = a0 Y2 inv_Y1) and lambda4 = -1/Tc. With Y1 = N1/D and
// Y2 = N2/(g D) (eq. 14: N1 = H01, N2 = H11 for qa = q3; N1 = H01 - H03, N2 = H11 - H13 for
// qa = q1 + q3) every one of them is a quotient of the H entries:
//     inv_Y1 = D/N1,   Tc^2 = -Y2/Y1 = -N2/(g N1),   lambda4 = -sqrt(-g N1/N2),
// so the divisions and the two square roots are independent of each other (no chain of
// division after division); each differs from the quotient of the rounded Y1, Y2 by
// rounding only. Gains = false (BalanceLaw::update) computes Y1, Y2 and Tc alone.
template <class S>
struct PlantYs {
  S Y1, Y2, Tc;
  bool safe;
  S inv_Y1 = S(0), lambda4 = S(0);
};
template <Angle A, class S, bool Gains = true>
[[nodiscard]] PlantYs<S> plant_ys(const Eigen::Matrix<S, 4, 4>& H, const S& g,
                                  const BalanceLawOptions<S>& o) noexcept {
  using std::abs;
  using std::sqrt;
  const S D = H(0, 1) * H(1, 3) - H(1, 1) * H(0, 3);
  const S scale = abs(H(0, 1) * H(1, 3)) + abs(H(1, 1) * H(0, 3));
  PlantYs<S> p{S(0), S(0), S(0), false};
  if (!(abs(D) > o.singular_tolerance * scale) || !detail::finite(D)) return p;
  const auto y = robots::balance_ys<S>(H(0, 1), H(0, 3), H(1, 1), H(1, 3), g, A);
  p.Y1 = y.Y1;
  p.Y2 = y.Y2;
  if (!(abs(p.Y1) > S(0)) || !detail::finite(p.Y1) || !detail::finite(p.Y2)) return p;  // Y1 -> 0: Tc -> infinity
  const S N1 = A == Angle::relative ? H(0, 1) : S(H(0, 1) - H(0, 3));
  const S N2 = A == Angle::relative ? H(1, 1) : S(H(1, 1) - H(1, 3));
  const S gN1 = g * N1;
  const S tc2 = -N2 / gN1;
  p.safe = detail::finite(tc2) && tc2 >= o.tc_min * o.tc_min && tc2 <= o.tc_max * o.tc_max;
  if (p.safe) {
    p.Tc = S(sqrt(tc2));
    if constexpr (Gains) {
      p.inv_Y1 = D / N1;
      p.lambda4 = -S(sqrt(-gN1 / N2));  // N2 != 0 since tc2 > 0
    }
  } else {
    p.Tc = S(0);
  }
  return p;
}

template <class S, Angle A, class Robot = robots::SpringyDip<S>>
struct BalanceLaw {
  static constexpr std::string_view name = "balance_law";  // chain.named<"balance_law">()
  static constexpr int n = Robot::fixed_dofs;
  using scalar = S;
  using inputs = signals<sig::dip_q<n>, sig::dip_dq<n>, sig::u>;
  using outputs = signals<sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status>;
  using optional_inputs = signals<sig::dip_model>;  // read when FixedModelEvaluation precedes
  static constexpr bool direct_feedthrough = true;
  static constexpr Angle angle = A;
  using robot_type = Robot;
  using Vec = Eigen::Matrix<S, n, 1>;

  struct state {
    S Y1, Y2, Tc;  // last safe plant coefficients
  };

  BalanceLaw(const Robot& robot, const BalancePoles<S>& poles, const BalanceLawOptions<S>& options = {})
      : robot_(robot), poles_(poles), opt_(options) {
    poles_.validate();
    opt_.validate();
    const auto bp = robots::balance_point(robot_, S(0), A);
    if (!bp.converged)
      throw std::invalid_argument("qa = 0: the static balance did not converge; no initial safe Tc");
    initial_ = state{bp.Y1, bp.Y2, bp.Tc};
    // (s - lambda1)(s - lambda2)(s - lambda3), expanded as characteristic_coefficients expands
    // its first three roots; with_fourth_root() multiplies by (s - lambda4) per evaluation.
    S c[5] = {S(1), S(0), S(0), S(0), S(0)};
    const S roots[3] = {poles_.lambda1, poles_.lambda2, poles_.lambda3};
    for (int k = 0; k < 3; ++k) {
      for (int j = k + 1; j >= 1; --j) c[j] = c[j - 1] - roots[k] * c[j];
      c[0] = -roots[k] * c[0];
    }
    for (int j = 0; j < 4; ++j) cubic_[j] = c[j];
  }

  state initial_state() const { return initial_; }

  // Everything the law computes, for the output ports and for tests.
  struct Evaluation {
    Eigen::Matrix<S, 3, 1> L;  // (L, L', L'')
    S qa, Tc, Lddd;
    BalanceGains<S> gains;
    PlantYs<S> ys;  // from the current configuration (ys.safe false: held values used)
    Fault fault;
  };

  [[nodiscard]] Evaluation evaluate(const state& s, const Vec& q, const Vec& dq, const S& u) const {
    return evaluate(s, q, dq, u, nullptr);
  }
  // The same with the model already evaluated at (q, dq) (shared: sig::dip_model), or
  // nullptr to evaluate it here.
  [[nodiscard]] Evaluation evaluate(const state& s, const Vec& q, const Vec& dq, const S& u,
                                    const robots::dip::FixedModel<S>* shared) const {
    // Every field is set on each path below (no value-initialisation of the whole struct:
    // it compiled to a block fill on every evaluation).
    Evaluation e;
    e.fault = Fault::none;
    if (const Fault bad = detail::screen_inputs(q, dq, u); any(bad)) {
      e.L.setZero();
      e.qa = S(0);
      e.Tc = s.Tc;
      e.Lddd = S(0);
      e.gains = BalanceGains<S>{S(0), S(0), S(0), S(0)};
      e.ys = PlantYs<S>{S(0), S(0), S(0), false};
      e.fault = bad;
      return e;
    }
    robots::dip::FixedModel<S> own;
    if (shared == nullptr) own = robots::dip::fixed_model<S>(robot_, q, dq);
    const robots::dip::FixedModel<S>& m = shared != nullptr ? *shared : own;
    const S g = robot_.params().g;
    const S mass = robot_.total_mass();
    e.L(0) = m.H.row(1).template tail<3>().dot(m.dq);
    e.L(1) = -mass * g * m.cx;
    e.L(2) = -g * m.H.row(0).template tail<3>().dot(m.dq);
    e.qa = A == Angle::relative ? m.q3 : S(m.q1 + m.q3);
    e.ys = plant_ys<A>(m.H, g, opt_);
    S Y2 = s.Y2, Tc = s.Tc, inv_Y1, lambda4;
    if (e.ys.safe) {
      Y2 = e.ys.Y2;
      Tc = e.ys.Tc;
      inv_Y1 = e.ys.inv_Y1;
      lambda4 = e.ys.lambda4;
    } else {
      e.fault |= Fault::singular_configuration;
      inv_Y1 = S(1) / s.Y1;
      lambda4 = S(-1) / Tc;
    }
    e.Tc = Tc;
    const auto a = with_fourth_root(lambda4);
    e.gains = balance_gains_inverse(a, inv_Y1, Y2);
    e.Lddd = balance_lddd(e.gains, e.L(0), e.L(1), e.L(2), e.qa, u);
    if (!detail::finite(e.Lddd) || !detail::all_finite(e.L)) {
      e.Lddd = S(0);
      e.L.setZero();
      e.fault |= Fault::nonfinite_output;
    }
    return e;
  }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double) const {
    const Vec& q = get<sig::q<n>>(in);
    const Vec& dq = get<sig::dq<n>>(in);
    const Evaluation e = evaluate(s, q, dq, get<sig::u>(in), shared_model(in, q, dq));
    get<sig::L>(out) = e.L;
    get<sig::qa>(out) = e.qa;
    get<sig::tc>(out) = e.Tc;
    get<sig::Lddd>(out) = e.Lddd;
    get<sig::law_status>(out) = e.fault;
  }

  // Holds the current plant coefficients when they are safe.
  template <class In>
  void update(state& s, const In& in, double, double) const {
    const Vec& q = get<sig::q<n>>(in);
    if (any(detail::screen_inputs(q))) return;
    // H does not depend on dq: the tick-start model on the bus serves, whatever its dq.
    const robots::dip::FixedModel<S>* shared = nullptr;
    if constexpr (provides_v<sig::dip_model, In>) {
      const auto& m = get<sig::dip_model>(in);
      if (robots::dip::evaluated_at(m, q)) shared = &m;
    }
    const auto ys = plant_ys<A, S, false>(
        shared != nullptr ? shared->H : robots::dip::fixed_model<S>(robot_, q, Vec::Zero().eval()).H, robot_.params().g,
        opt_);
    if (ys.safe) s = state{ys.Y1, ys.Y2, ys.Tc};
  }

  [[nodiscard]] const Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const BalancePoles<S>& poles() const noexcept { return poles_; }

 private:
  // The model on the bus when an earlier block (FixedModelEvaluation) evaluated it at (q, dq).
  template <class In>
  static const robots::dip::FixedModel<S>* shared_model(const In& in, const Vec& q, const Vec& dq) {
    if constexpr (provides_v<sig::dip_model, In>) {
      const auto& m = get<sig::dip_model>(in);
      if (robots::dip::evaluated_at(m, q, dq)) return &m;
    }
    return nullptr;
  }

  // Eq. (18): the last step of characteristic_coefficients(lambda1, lambda2, lambda3, l4), the
  // same operations in the same order, so the coefficients are identical bit for bit (the
  // three fixed roots are multiplied out once, in the constructor).
  [[nodiscard]] CharPoly<S> with_fourth_root(const S& l4) const noexcept {
    return {-l4 * cubic_[0], cubic_[0] - l4 * cubic_[1], cubic_[1] - l4 * cubic_[2], cubic_[2] - l4 * cubic_[3]};
  }

  Robot robot_;
  BalancePoles<S> poles_;
  BalanceLawOptions<S> opt_;
  state initial_{};
  S cubic_[4]{};  // (s - lambda1)(s - lambda2)(s - lambda3), lowest power first (cubic_[3] = 1)
};

// Tc [s] of the static balance point against qa [rad], for PreviewFilter: M nodes over
// [qa_min, qa_max]. Throws std::invalid_argument when the robot cannot balance somewhere in
// that range (no balance point, Newton not converging, or a balance point whose Tc^2 =
// -Y2/Y1 is not positive: a robot that topples faster than any lean can catch), saying so
// first and naming the range, then the node that failed.
template <int M = 129, class Robot, class S = typename Robot::Scalar>
[[nodiscard]] TcTable<S, M> balanced_tc_table(const Robot& robot, Angle angle, S qa_min, S qa_max) {
  try {
    return TcTable<S, M>(qa_min, qa_max, [&](S qa) {
      const auto bp = robots::balance_point(robot, qa, angle);
      if (!bp.converged)
        throw std::invalid_argument("qa = " + detail::number(monopod::value_of(qa)) +
                                    ": the static balance did not converge");
      return bp.Tc;
    });
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the robot cannot balance over the command's range qa in [" +
                                detail::number(monopod::value_of(qa_min)) + ", " +
                                detail::number(monopod::value_of(qa_max)) +
                                "] rad with these parameters (check the spring K and the masses): " + e.what());
  }
}

}  // namespace monopod::laws
