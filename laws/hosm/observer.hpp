// HosmObserver: finite-time estimate of the leg spring's stiffness Ks and damping Ds.
//
// Gamba, Leite & Featherstone, "Robust balancing control of a spring-legged robot based on a
// high-order sliding mode observer", Section V, eqs. (25)-(32) (the algorithm of Moreno &
// Guzman, IFAC 2011). On the channel of qa = q1 + q3 (or q3, see Angle):
//     qa'' = f_l(q, q', tau3) + Gamma_l(q, q') theta,   theta = (Ks, Ds)          (eq. 28)
//     Gamma_l = r_a^T M^-1 e_q2 (-q2, -q2'),  f_l = r_a^T M^-1 (B tau3 + J^T f - C)  (eq. 26)
// where r_a selects qa'' from the joint accelerations (the last row of (H T)^-1 in eq. 26: the
// rows q1 and q3 for qa = q1 + q3) and M, C are one of two models (RegressorModel):
//     floating: the floating-base model q = (x, y, q1, q2, q3) with the measured ground force
//               f on the foot (exact in stance, flight and slip when f is measured);
//     pinned:   the controller's own pinned-foot model q = (q1, q2, q3) (eq. 3), no contact
//               force needed, exact only while the foot neither moves nor leaves the ground.
// The observer (e = qa'_hat - qa', qa' = q1' + q3' measured):
//     qa'_hat' = -k1 phi(e) + Gamma_l theta_hat + f_l                              (eq. 29)
//     theta_hat' = -alpha(e) diag(k2, k3) Gamma_l^T                                (eq. 30)
//     phi(e)   = |e|^1/2 sgn(e) + e                                                (eq. 31)
//     alpha(e) = (1/2) sgn(e) + (3/2) |e|^1/2 sgn(e) + e                           (eq. 32)
// (alpha = phi' phi). The printed eq. (30) multiplies by Gamma_l^T (a column): theta_hat is
// 2 x 1 and so is diag(k2, k3) Gamma_l^T.
//
// Discretisation at the controller period h (compile-time choice, HosmStep):
//   explicit_euler  e_k = x_k - w_k,  x_{k+1} = x_k + h(-k1 phi(e_k) + G_k th_k + f_k),
//                   th_{k+1} = th_k - h alpha(e_k) K G_k^T, sgn(0) = 0. The (1/2) sgn(e)
//                   term makes e chatter with amplitude ~ h^2 (G K G^T)/2 per step and the
//                   estimates with it.
//   implicit        the step from tick k to k+1, made at k+1: the sliding terms at the new
//                   error e_{k+1} = x_{k+1} - w_{k+1}, the smooth terms at the interval's mean
//                   G = (G_k + G_{k+1})/2, f = (f_k + f_{k+1})/2 (trapezoidal, both ends known),
//                   theta in G th implicit:
//                     e + h k1 phi(e) + h^2 g alpha(e) in r,   g = G K G^T >= 0,
//                     r = x_k + h (G th_k + f) - w_{k+1}
//                   (a maximal monotone inclusion: alpha holds the set-valued Sgn). Solved in
//                   closed form: if |r| <= h^2 g / 2 then e = 0 exactly and Sgn takes the value
//                   sigma = 2 r / (h^2 g) in [-1, 1]; else e = sgn(r) a^2 with a > 0 the root
//                   of (1 + h k1 + h^2 g) a^2 + (h k1 + 3/2 h^2 g) a = |r| - h^2 g / 2.
//                   Then th_{k+1} = th_k - h alpha K G^T, x_{k+1} = w_{k+1} + e. No chatter:
//                   once on the sliding surface e stays 0 and theta moves only by the
//                   equivalent (filtered) injection.
// The first update sets x = w (e = 0); theta starts at theta0 (default zero).
// No division by e anywhere, sqrt of |e| only: no NaN at e = 0.
// Divergence guard: an update whose estimate leaves the plausible box |Ks_hat| <= Ks_max,
// |Ds_hat| <= Ds_max (HosmGains), or whose error |e| exceeds e_max, or that is not finite, is
// refused: the last accepted estimate is held, the observer restarts its error at x = w at
// that tick (the finite-time convergence starts again from the held theta), and the
// update reports observer_divergence. A diverged observer never passes on an estimate outside
// the box.
//
// Ports (n = 3: q = (q1, q2, q3))
//   inputs   sig::q<3>         [rad, m, rad]     joint positions (q1 absolute, from an IMU)
//            sig::dq<3>        [rad/s, m/s, rad/s]
//            sig::tau3         [N m]             the hip torque applied at this tick
//            sig::foot_force   [N]   (fx, fy)    floating model only: ground force on the foot
//   outputs  sig::spring_hat   [N/m, N s/m]  2   (Ks_hat, Ds_hat)
//            sig::hosm_error   [rad/s]           e at the last update
//            sig::hosm_status                    nonfinite_input or implausible_input (an
//                                                input beyond monopod::sensor_limit: estimates
//                                                held), singular_configuration (model not
//                                                solvable), observer_divergence (see below)
//   direct feedthrough: no (outputs are the state), so it may sit after the torque map it
//   feeds through laws::SpringForceEstimate; it reads the tick-start bus in update().
// Discrete state only: (x = qa'_hat, theta_hat, G_k, f_k of the last tick, e, started).
// No allocation.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(hosm_error, "rad/s", "HOSM observer error e = qa'_hat - qa' at the last update");
MONOPOD_SIGNAL_TAG(hosm_status, "-", "fault bits of the HOSM observer");
}  // namespace tag
namespace sig {
using hosm_error = signal<tag::hosm_error, 1>;
using hosm_status = fault_signal<tag::hosm_status>;
}  // namespace sig
}  // namespace monopod

namespace monopod::laws {

using robots::Angle;

enum class HosmStep { explicit_euler, implicit };
enum class RegressorModel { floating, pinned };

// Gains of eqs. (29)-(30); defaults of the paper's Section VI.
struct HosmGains {
  double k1 = 10.83;   // 1/s^(1/2) on |e|^1/2, 1/s on e
  double k2 = 9.9e3;   // adaptation gain of Ks_hat
  double k3 = 18.26;   // adaptation gain of Ds_hat
  Eigen::Vector2d theta0 = Eigen::Vector2d::Zero();  // (Ks_hat, Ds_hat) at the first update
  // Divergence guard: the plausible box of the estimates and the largest plausible error.
  double Ks_max = 1e6;  // N/m: three orders above any leg spring of the presets
  double Ds_max = 1e4;  // N s/m
  double e_max = 1e3;   // rad/s on the torso-rate channel
  void validate() const {
    const auto pos = [](const char* n, double v) {
      if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument(std::string(n) + " = " + detail::number(v) + ", should be finite and > 0");
    };
    pos("k1", k1);
    pos("k2", k2);
    pos("k3", k3);
    pos("Ks_max", Ks_max);
    pos("Ds_max", Ds_max);
    pos("e_max", e_max);
    if (!std::isfinite(theta0(0)) || !std::isfinite(theta0(1)) || !plausible(theta0))
      throw std::invalid_argument("theta0 = (" + detail::number(theta0(0)) + ", " + detail::number(theta0(1)) +
                                  "), should be finite and within (Ks_max, Ds_max) = (" + detail::number(Ks_max) +
                                  ", " + detail::number(Ds_max) + ")");
  }
  // Inside the plausible box (false for NaN).
  [[nodiscard]] bool plausible(const Eigen::Vector2d& theta) const noexcept {
    return std::abs(theta(0)) <= Ks_max && std::abs(theta(1)) <= Ds_max;
  }
};

// The estimator of eqs. (29)-(32) on a scalar channel w' = f + G theta, independent of any
// robot: what HosmObserver runs, and what the synthetic tests drive directly.
struct HosmEstimator {
  struct State {
    double x = 0.0;                                 // qa'_hat [rad/s]
    Eigen::Vector2d theta = Eigen::Vector2d::Zero();  // (Ks_hat, Ds_hat)
    Eigen::Vector2d G = Eigen::Vector2d::Zero();      // regressor of the last tick (implicit)
    double f = 0.0;                                   // f_l of the last tick (implicit)
    double e = 0.0;                                   // error at the last update
    bool started = false;
  };

  HosmGains gains{};

  static double sgn(double v) noexcept { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); }
  // |e|^1/2 sgn(e): continuous, zero at zero.
  static double sqrt_sgn(double v) noexcept { return std::sqrt(std::abs(v)) * sgn(v); }
  static double phi(double e) noexcept { return sqrt_sgn(e) + e; }
  // alpha with a given selection sigma of Sgn(e) (sigma = sgn(e) for e != 0).
  static double alpha(double e, double sigma) noexcept { return 0.5 * sigma + 1.5 * sqrt_sgn(e) + e; }

  State initial(double w, const Eigen::Vector2d& G, double f) const {
    State s;
    s.x = w;
    s.theta = gains.theta0;
    s.G = G;
    s.f = f;
    s.e = 0.0;
    s.started = true;
    return s;
  }

  // One step of period h. w: the measured rate at this tick; G, f: the regressor and drift at
  // this tick. Explicit: e_k from (x_k, w_k), advance with (G, f) of this tick. Implicit: the
  // step from the last tick to this one, ending on w (see the header), then (G, f) stored.
  template <HosmStep Step>
  void step(State& s, double w, const Eigen::Vector2d& G, double f, double h) const {
    if (!s.started) {
      s = initial(w, G, f);
      if constexpr (Step == HosmStep::implicit) return;  // the first implicit step ends on the next tick
    }
    const Eigen::Vector2d K(gains.k2, gains.k3);
    if constexpr (Step == HosmStep::explicit_euler) {
      const double e = s.x - w;
      const double drift = G.dot(s.theta) + f;
      s.theta -= h * alpha(e, sgn(e)) * K.cwiseProduct(G);
      s.x += h * (-gains.k1 * phi(e) + drift);
      s.e = e;
    } else {
      // The smooth terms at the interval's mean (trapezoidal: both ends are known now).
      const Eigen::Vector2d Gm = 0.5 * (s.G + G);
      const double fm = 0.5 * (s.f + f);
      const double g = Gm.dot(K.cwiseProduct(Gm));  // G K G^T >= 0
      const double r = s.x + h * (Gm.dot(s.theta) + fm) - w;
      const double beta = 0.5 * h * h * g;  // half-width of the set G(0) = [-beta, beta]
      double e = 0.0, sigma = 0.0;
      if (std::abs(r) <= beta) {
        sigma = beta > 0.0 ? r / beta : 0.0;  // |r| <= beta > 0, or r = 0 when beta = 0
      } else {
        const double c2 = 1.0 + h * gains.k1 + h * h * g;
        const double c1 = h * gains.k1 + 1.5 * h * h * g;
        const double c0 = std::abs(r) - beta;  // > 0
        const double a = 2.0 * c0 / (c1 + std::sqrt(c1 * c1 + 4.0 * c2 * c0));  // stable root
        sigma = sgn(r);
        e = sigma * a * a;
      }
      s.theta -= h * alpha(e, sigma) * K.cwiseProduct(Gm);
      s.x = w + e;
      s.e = e;
      s.G = G;
      s.f = f;
    }
  }
};

template <RegressorModel Model>
struct hosm_inputs {
  using type = signals<sig::dip_q<3>, sig::dip_dq<3>, sig::tau3, sig::foot_force>;
};
template <>
struct hosm_inputs<RegressorModel::pinned> {
  using type = signals<sig::dip_q<3>, sig::dip_dq<3>, sig::tau3>;
};

template <HosmStep Step = HosmStep::implicit, RegressorModel Model = RegressorModel::floating,
          Angle A = Angle::absolute>
struct HosmObserver {
  static constexpr std::string_view name = "hosm_observer";  // chain.named<"hosm_observer">()
  using scalar = double;
  using inputs = typename hosm_inputs<Model>::type;
  using outputs = signals<sig::spring_hat, sig::hosm_error, sig::hosm_status>;
  static constexpr bool direct_feedthrough = false;
  static constexpr HosmStep step_kind = Step;
  static constexpr RegressorModel regressor_model = Model;
  using Robot = robots::SpringyDip<double>;
  struct state {
    HosmEstimator::State est;
    Fault fault = Fault::none;  // of the last update
  };

  // robot: the model behind the regressor (its K and D are not used: they are what is
  // estimated); gains: eqs. (29)-(30).
  explicit HosmObserver(const Robot& robot, const HosmGains& gains = {}) : robot_(robot), est_{gains} {
    gains.validate();
  }

  state initial_state() const { return {}; }

  // The regressor G = Gamma_l and drift f = f_l of eq. (28) at (q, dq, tau3, foot force).
  struct Regressor {
    Eigen::Vector2d G;
    double f;
    bool ok;
  };
  [[nodiscard]] Regressor regressor(const Eigen::Vector3d& q, const Eigen::Vector3d& dq, double tau3,
                                    const Eigen::Vector2d& foot_force) const {
    Regressor r{Eigen::Vector2d::Zero(), 0.0, false};
    double z_q2 = 0.0;  // r_a^T M^-1 e_q2
    if constexpr (Model == RegressorModel::floating) {
      Eigen::Matrix<double, 5, 1> q5, v5;
      q5 << 0.0, 0.0, q(0), q(1), q(2);
      v5 << 0.0, 0.0, dq(0), dq(1), dq(2);  // C does not depend on the foot's (x, y, x', y')
      const Eigen::Matrix<double, 5, 5> M = robot_.mass_matrix(q5);
      const Eigen::Matrix<double, 5, 1> C = robot_.bias(q5, v5);
      Eigen::Matrix<double, 5, 1> sel = Eigen::Matrix<double, 5, 1>::Zero();
      sel(Robot::i3) = 1.0;
      if constexpr (A == Angle::absolute) sel(Robot::i1) = 1.0;
      const Eigen::Matrix<double, 5, 1> z = robots::detail::floating_solve<double, 3>(M, sel);  // M symmetric
      Eigen::Matrix<double, 5, 1> tau = -C;
      tau(Robot::ix) += foot_force(0);
      tau(Robot::iy) += foot_force(1);
      tau(Robot::i3) += tau3;
      z_q2 = z(Robot::i2);
      r.f = z.dot(tau);
    } else {
      const Eigen::Matrix3d M = robot_.mass_matrix_fixed(q);
      const Eigen::Vector3d C = robot_.bias_fixed(q, dq);
      const Eigen::Vector3d sel(A == Angle::absolute ? 1.0 : 0.0, 0.0, 1.0);
      const Eigen::Vector3d z = robots::detail::spd_solve<double, 3>(M, sel);
      z_q2 = z(1);
      r.f = z(2) * tau3 - z.dot(C);
    }
    r.G << -z_q2 * q(1), -z_q2 * dq(1);
    r.ok = std::isfinite(r.f) && std::isfinite(r.G(0)) && std::isfinite(r.G(1));
    return r;
  }

  template <class In, class Out>
  void output(const state& s, const In&, Out& out, double) const {
    get<sig::spring_hat>(out) = s.est.theta;
    get<sig::hosm_error>(out) = s.est.e;
    get<sig::hosm_status>(out) = s.fault;
  }

  template <class In>
  void update(state& s, const In& in, double, double dt) const {
    const Eigen::Vector3d& q = get<sig::q<3>>(in);
    const Eigen::Vector3d& dq = get<sig::dq<3>>(in);
    const double tau3 = get<sig::tau3>(in);
    Eigen::Vector2d ff = Eigen::Vector2d::Zero();
    if constexpr (Model == RegressorModel::floating) ff = get<sig::foot_force>(in);
    if (const Fault bad = detail::input_faults(q, dq, tau3, ff); any(bad)) {
      s.fault = bad;  // estimates held; nothing computed with the value
      return;
    }
    const Regressor r = regressor(q, dq, tau3, ff);
    if (!r.ok) {
      s.fault = Fault::singular_configuration;
      return;
    }
    const double w = A == Angle::absolute ? dq(0) + dq(2) : dq(2);
    HosmEstimator::State next = s.est;
    est_.template step<Step>(next, w, r.G, r.f, dt);
    if (!std::isfinite(next.x) || !std::isfinite(next.e) || !(std::abs(next.e) <= est_.gains.e_max) ||
        !est_.gains.plausible(next.theta)) {
      // Never passed on: the last accepted estimate is held and the error restarts at zero
      // from this tick (x = w), as after the first update.
      s.est.x = w;
      s.est.e = 0.0;
      s.est.G = r.G;
      s.est.f = r.f;
      s.fault = Fault::observer_divergence;
      return;
    }
    s.est = next;
    s.fault = Fault::none;
  }

  [[nodiscard]] const HosmEstimator& estimator() const noexcept { return est_; }
  [[nodiscard]] const Robot& robot() const noexcept { return robot_; }

 private:
  Robot robot_;
  HosmEstimator est_;
};

// SpringForceEstimate: the spring force the torque map assumes, from the observer's estimate:
//     tau_s_hat = -Ks_hat q2 - Ds_hat q2'       (the F_s_hat of eq. (22), the paper's eq. 3 form)
// Ports: in sig::q<3>, sig::dq<3>, sig::spring_hat; out sig::tau_s [N]. Direct feedthrough
// (from q, q' and the observer's state output). Stateless. A non-finite estimate gives 0.
struct SpringForceEstimate {
  static constexpr std::string_view name = "spring_force_estimate";
  using scalar = double;
  using inputs = signals<sig::dip_q<3>, sig::dip_dq<3>, sig::spring_hat>;
  using outputs = signals<sig::tau_s>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const Eigen::Vector2d& th = get<sig::spring_hat>(in);
    const Eigen::Vector3d& q = get<sig::q<3>>(in);
    const Eigen::Vector3d& dq = get<sig::dq<3>>(in);
    const double f = -th(0) * q(1) - th(1) * dq(1);
    get<sig::tau_s>(out) = std::isfinite(f) ? f : 0.0;
  }
};

}  // namespace monopod::laws
