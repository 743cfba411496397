// TakeoffSpinNull: the hip torque in the rebound of a landing (from the spring's largest
// compression to the lift-off) that removes the robot's spin about its CoM before it leaves
// the ground, for the springy double inverted pendulum (SpringyDip) on a pinned foot.
// Derivation: docs/modeling.md, "A take-off law: no spin at lift-off".
//
// In flight the angular momentum about the CoM, H_c, is constant and no hip torque can change
// it (laws/balance/flight_foot_placement.hpp): a hop that leaves with H_c != 0 turns the torso over the whole
// flight (H_c = 0.044 N m s in the paper's run: qa rises by 0.37 rad before the second
// touchdown). H_c is set in stance, by the moment of the ground force f = (fx, fy) about the
// CoM, with the foot at p and the CoM at c, cx = c_x - p_x, cy = c_y - p_y (z out of the plane):
//     H_c' = (p - c) x f = cy fx - cx fy,                                         (1)
// and the horizontal ground force is what the balance law commands: the fictitious joint 0 of
// eq. (7) (Gamba & Featherstone, ICRA 2021; TorqueMap, eq. 21) gives
//     fx = m c_x'' = -L'''/g.                                                      (2)
// So H_c has relative degree one in L''' and the law is the first-order output linearisation
//     fx* = (cx fy - k H_c) / cy,  clamped to |fx*| <= mu fy (0 when fy <= 0),     (3)
//     L''' = -g fx*,  tau3 = TorqueMap(q, q', L''', tau_s),
// which gives H_c' = -k H_c while the clamp is inactive and the foot holds. fy is the measured
// ground force (a foot force sensor, as the floating HOSM regressor uses); H_c = L - m (cx vcy -
// cy vcx) from the pinned-foot model: L = eq. (6), (cx, cy) and (vcx, vcy) the CoM offset from
// the foot and its velocity. The friction clamp keeps the command inside the cone the contact
// can deliver; near lift-off fy -> 0 and the law's authority with it, so it has to act from
// the largest compression on. It does not regulate qa: the rebound lasts about 0.1 s, and
// what the next stance inherits from the flight is set by H_c (the flight law places the foot,
// the balance law takes qa back after the next touchdown).
// The spring force the torque map needs is not taken from a spring model or an estimate (in
// the rebound right after the failure the HOSM estimate is far off: D_hat 45 N s/m for 8, a
// 100 N error at q2' = 3 m/s, which moves fx by tens of N): with the foot pinned (x'' = y'' = 0)
// the floating rows x, y and q1 of H v' + C = (fx, fy, 0, tau_s, tau3) hold no unknown but
// the joint accelerations a = (q1'', q2'', q3''), so the measured force gives them and then the
// spring's force, row q2:
//     H[x,y,q1; j] a = (fx - C_x, fy - C_y, -C_1),   tau_s = H[q2; j] a + C_2.          (4)
//
// Ports (the same outputs as TorqueMap, so that a monopod::Switch can swap the two)
//   inputs   sig::q<3>, sig::dq<3>   [rad, m; rad/s, m/s]  q1 (absolute), q2, q3 and rates
//            sig::foot               [m, m/s] (x, y, x', y') of the foot
//            sig::foot_force         [N] ground force on the foot (fx, fy)
//   outputs  sig::tau3               [N m] hip torque
//            sig::ddq<3>             [rad/s^2, m/s^2, rad/s^2] predicted (q1'', q2'', q3'')
//            sig::torque_status      fault bits (the torque map's; cy <= 1 cm or (4) singular:
//                                    singular_configuration, tau3 = 0)
//   direct feedthrough: yes. Stateless. No allocation.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/LU>  // the 3x3 solve of (4), fixed size

#include <monopod/block.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::laws {

struct TakeoffSpinNullParams {
  double rate = 50.0;  // 1/s, k of (3): H_c decays as exp(-k t)
  double mu = 1.0;     // -, friction coefficient of the ground (the clamp of (3))

  void validate() const {
    const auto bad = [](const char* n, double v, const char* should) {
      throw std::invalid_argument(std::string(n) + " = " + std::to_string(v) + ", should be " + should);
    };
    if (!(rate > 0.0) || !std::isfinite(rate)) bad("rate", rate, "finite and > 0 (1/s)");
    if (!(mu >= 0.0) || !std::isfinite(mu)) bad("mu", mu, "finite and >= 0");
  }
};


// A template on the robot (SpringyDip<double> only, today) so that a translation unit that
// includes the header without using the law does not compile its solve.
template <class RobotT = robots::SpringyDip<double>>
struct TakeoffSpinNull {
  static constexpr std::string_view name = "takeoff_spin_null";
  using scalar = double;
  using inputs = signals<sig::q<3>, sig::dq<3>, sig::foot, sig::foot_force>;
  using outputs = signals<sig::tau3, sig::ddq<3>, sig::torque_status>;
  static constexpr bool direct_feedthrough = true;
  using Params = TakeoffSpinNullParams;
  using Robot = RobotT;
  using Vec3 = Eigen::Vector3d;
  struct state {};

  TakeoffSpinNull(const Robot& robot, const Params& p) : map_(robot), p_(p) { p_.validate(); }
  state initial_state() const { return {}; }

  struct Solution {
    double tau3 = 0.0;        // N m
    Vec3 ddq = Vec3::Zero();  // predicted joint accelerations
    double H_c = 0.0;         // N m s, angular momentum about the CoM
    double fx = 0.0;          // N, commanded horizontal ground force (3)
    double Lddd = 0.0;        // N m/s^2, -g fx
    double tau_s = 0.0;       // N, the spring force the foot force implies (4)
    Fault fault = Fault::none;
  };

  [[nodiscard]] Solution solve(const Vec3& q, const Vec3& dq, const Eigen::Vector4d& foot,
                               const Eigen::Vector2d& f) const {
    Solution r;
    if (const Fault bad = input_faults(q, dq, foot, f); any(bad)) {
      r.fault = bad;
      return r;
    }
    const Robot& robot = map_.robot();
    const double m = robot.total_mass(), g = robot.params().g;
    const Eigen::Vector2d c = robot.com_fixed(q), vc = robot.com_velocity_fixed(q, dq);
    if (!(c(1) > 0.01)) {
      r.fault = Fault::singular_configuration;
      return r;
    }
    r.H_c = robot.angular_momentum_fixed(q, dq) - m * (c(0) * vc(1) - c(1) * vc(0));
    const double fy = std::max(f(1), 0.0);
    r.fx = std::clamp((c(0) * fy - p_.rate * r.H_c) / c(1), -p_.mu * fy, p_.mu * fy);
    r.Lddd = -g * r.fx;
    // (4): the spring force from the measured ground force, foot pinned
    Eigen::Matrix<double, 5, 1> q5, v5;
    q5 << foot(0), foot(1), q;
    v5 << 0.0, 0.0, dq;
    const auto [H, C] = robot.mass_matrix_and_bias(q5, v5);  // one trigonometry for both
    Eigen::Matrix3d A;
    A << H.template block<2, 3>(0, 2), H.template block<1, 3>(Robot::i1, 2);
    const Eigen::Vector3d rhs(f(0) - C(0), f(1) - C(1), -C(Robot::i1));
    const double det = A.determinant();
    if (!(std::abs(det) > 1e-9 * A.row(0).norm() * A.row(1).norm() * A.row(2).norm())) {
      r.fault = Fault::singular_configuration;
      return r;
    }
    const Eigen::Vector3d acc = A.partialPivLu().solve(rhs);
    r.tau_s = H.template block<1, 3>(Robot::i2, 2).dot(acc) + C(Robot::i2);
    const auto s = map_.solve(q, dq, r.Lddd, r.tau_s);
    r.fault = s.fault;
    if (any(s.fault)) return r;
    r.tau3 = s.tau3;
    r.ddq = s.ddq;
    return r;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const Solution r = solve(get<sig::q<3>>(in), get<sig::dq<3>>(in), get<sig::foot>(in), get<sig::foot_force>(in));
    get<sig::tau3>(out) = r.tau3;
    get<sig::ddq<3>>(out) = r.ddq;
    get<sig::torque_status>(out) = r.fault;
  }

  [[nodiscard]] const Robot& robot() const noexcept { return map_.robot(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

 private:
  TorqueMap<double, Robot, SpringSource::signal> map_;  // fed the spring force of (4)
  Params p_;
};

}  // namespace monopod::laws
