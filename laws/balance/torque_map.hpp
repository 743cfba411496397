// TorqueMap<S, Robot, Spring>: the hip torque that realises the balance law's L'''.
//
// Gamba & Featherstone, ICRA 2021, eq. (21), from eqs. (7) and (9) with the lost dot restored:
// the fictitious joint-0 row of eq. (7) is the horizontal ground force on the robot,
//     tau0 = m cx'',  and  L' = -m g cx  =>  L''' = -m g cx''  =>  tau0 = -L'''/g.
// With q0'' = 0 the four rows of eq. (7) in the unknowns (tau3, q1'', q2'', q3'') read
//     [ 0  H01 H02 H03 ] [tau3]   [ -L'''/g - C0 ]
//     [ 0  H11 H12 H13 ] [q1'' ] = [ -C1          ]
//     [ 0  H21 H22 H23 ] [q2'' ]   [ tau_s - C2   ]
//     [-1  H31 H32 H33 ] [q3'' ]   [ -C3          ]
// (the paper prints -L''/g in the first row: a lost dot). The first column makes it block
// triangular: the top three rows give the accelerations (a 3x3 solve by cofactors), the last
// row then gives tau3 = H3. q'' + C3. The solve does not depend on the choice of qa
// (q3 or q1 + q3): only the law's qa, Y1, Y2 do. For qa = q1 + q3, qa'' = q1'' + q3''.
// The 3x3 determinant is -D for the rigid leg (D of eq. 12), so it is singular exactly where
// the balance law is.
//
// Spring force tau_s [N]: SpringSource::model uses the robot's tau_s = -K q2 - D q2'
// (the measured-model case of the paper); SpringSource::signal reads sig::tau_s, so an
// observer's estimate can be plugged in. For the rigid leg tau_s is not used (joint 2 locked).
//
// Faults: non-finite input -> Fault::nonfinite_input, finite beyond monopod::sensor_limit ->
// Fault::implausible_input (refused before any arithmetic); |det| <= 1e-9 * (product of the
// row norms) -> Fault::singular_configuration; in each case tau3 = 0 and q'' = 0.
//
// Ports (n = Robot::fixed_dofs)
//   inputs   sig::q<n>, sig::dq<n>   fixed-base joint positions / velocities
//            sig::Lddd   [N m/s^2]   from BalanceLaw
//            sig::tau_s  [N]         only with SpringSource::signal
//   outputs  sig::tau3   [N m]       hip torque
//            sig::ddq<n> [rad/s^2, m/s^2, rad/s^2]  predicted joint accelerations
//                                    (an acceleration command, as the paper allows)
//            sig::torque_status
//   optional sig::dip_model          the model of FixedModelEvaluation, when it precedes
//                                    this block (else evaluated here)
//   direct feedthrough: yes. Stateless.
#pragma once

#include <string_view>

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/robots/dip/fixed_model.hpp>
#include <monopod/laws/balance/fixed_model_evaluation.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::laws {

enum class SpringSource {
  model,   // tau_s = robot.spring_force(q2, q2')
  signal,  // tau_s read from sig::tau_s
};

namespace detail {
template <int n, SpringSource Src>
struct torque_map_inputs {
  using type = signals<sig::dip_q<n>, sig::dip_dq<n>, sig::Lddd>;
};
template <int n>
struct torque_map_inputs<n, SpringSource::signal> {
  using type = signals<sig::dip_q<n>, sig::dip_dq<n>, sig::Lddd, sig::tau_s>;
};
}  // namespace detail

template <class S, class Robot = robots::SpringyDip<S>, SpringSource Src = SpringSource::model>
struct TorqueMap {
  static constexpr std::string_view name = "torque_map";  // chain.named<"torque_map">()
  static constexpr int n = Robot::fixed_dofs;
  using scalar = S;
  using inputs = typename detail::torque_map_inputs<n, Src>::type;
  using outputs = signals<sig::tau3, sig::ddq<n>, sig::torque_status>;
  using optional_inputs = signals<sig::dip_model>;  // read when FixedModelEvaluation precedes
  static constexpr bool direct_feedthrough = true;
  using Vec = Eigen::Matrix<S, n, 1>;
  struct state {};

  explicit TorqueMap(const Robot& robot) : robot_(robot), inv_g_(S(1) / robot.params().g) {}

  state initial_state() const { return {}; }

  struct Solution {
    S tau3;
    Eigen::Matrix<S, 3, 1> ddq;  // (q1'', q2'', q3''), q2'' = 0 for the rigid leg
    S tau0;                      // -L'''/g = m cx'' [N]
    Fault fault;
  };

  [[nodiscard]] Solution solve(const Vec& q, const Vec& dq, const S& lddd, const S& tau_s_in) const {
    return solve(q, dq, lddd, tau_s_in, nullptr);
  }
  // The same with the model already evaluated at (q, dq) (shared: sig::dip_model), or
  // nullptr to evaluate it here.
  [[nodiscard]] Solution solve(const Vec& q, const Vec& dq, const S& lddd, const S& tau_s_in,
                               const robots::dip::FixedModel<S>* shared) const {
    Solution r{S(0), Eigen::Matrix<S, 3, 1>::Zero(), S(0), Fault::none};
    if (const Fault bad = detail::screen_inputs(q, dq, lddd, tau_s_in); any(bad)) {
      r.fault = bad;
      return r;
    }
    robots::dip::FixedModel<S> own;
    if (shared == nullptr) own = robots::dip::fixed_model<S>(robot_, q, dq);
    const robots::dip::FixedModel<S>& m = shared != nullptr ? *shared : own;
    S tau_s = S(0);
    if constexpr (n == 3) tau_s = Src == SpringSource::model ? robot_.spring_force(q(1), dq(1)) : tau_s_in;
    const Eigen::Matrix<S, 3, 3> A = m.H.template block<3, 3>(0, 1);
    // tau0 = -L'''/g: a product with the stored 1/g (L''' is the last input to arrive, so
    // a division here would sit on the tick's critical path).
    const S tau0 = -lddd * inv_g_;
    const Eigen::Matrix<S, 3, 1> b(tau0 - m.C(0), -m.C(1), tau_s - m.C(2));
    // Cofactor inverse: with rows r0, r1, r2 of A, the columns of A^-1 are
    // (r1 x r2, r2 x r0, r0 x r1) / det, det = r0 . (r1 x r2).
    const Eigen::Matrix<S, 3, 1> r0 = A.row(0).transpose(), r1 = A.row(1).transpose(),
                                 r2 = A.row(2).transpose();
    const Eigen::Matrix<S, 3, 1> c0 = cross(r1, r2), c1 = cross(r2, r0), c2 = cross(r0, r1);
    const S det = r0.dot(c0);
    // |det| > 1e-9 (|r0| |r1| |r2|), squared: no square root on the hot path.
    const S scale2 = r0.squaredNorm() * r1.squaredNorm() * r2.squaredNorm();
    const double det_v = monopod::value_of(det);
    if (!(det_v * det_v > 1e-18 * monopod::value_of(scale2))) {
      r.fault = Fault::singular_configuration;
      return r;
    }
    const S inv_det = S(1) / det;  // computed while L''' is still on its way
    r.ddq = (c0 * b(0) + c1 * b(1) + c2 * b(2)) * inv_det;
    r.tau3 = m.H.row(3).template tail<3>().dot(r.ddq) + m.C(3);
    r.tau0 = tau0;
    if (!detail::finite(r.tau3) || !detail::all_finite(r.ddq)) {
      r = Solution{S(0), Eigen::Matrix<S, 3, 1>::Zero(), S(0), Fault::nonfinite_output};
    }
    return r;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    S tau_s = S(0);
    if constexpr (Src == SpringSource::signal) tau_s = get<sig::tau_s>(in);
    const Vec& q = get<sig::q<n>>(in);
    const Vec& dq = get<sig::dq<n>>(in);
    const robots::dip::FixedModel<S>* shared = nullptr;
    if constexpr (provides_v<sig::dip_model, In>) {
      const auto& m = get<sig::dip_model>(in);
      if (robots::dip::evaluated_at(m, q, dq)) shared = &m;
    }
    const Solution r = solve(q, dq, get<sig::Lddd>(in), tau_s, shared);
    get<sig::tau3>(out) = r.tau3;
    auto& ddq = get<sig::ddq<n>>(out);
    if constexpr (n == 3) {
      ddq = r.ddq;
    } else {
      ddq << r.ddq(0), r.ddq(2);
    }
    get<sig::torque_status>(out) = r.fault;
  }

  [[nodiscard]] const Robot& robot() const noexcept { return robot_; }

 private:
  // (Eigen's cross() lives in <Eigen/Geometry>; a block header keeps to <Eigen/Core>.)
  static Eigen::Matrix<S, 3, 1> cross(const Eigen::Matrix<S, 3, 1>& a, const Eigen::Matrix<S, 3, 1>& b) {
    return {a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0)};
  }

  Robot robot_;
  S inv_g_;  // 1/g [s^2/m]
};

}  // namespace monopod::laws
