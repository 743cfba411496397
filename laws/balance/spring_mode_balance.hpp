// SpringModeBalance<Src, Ks>: a stance balance law for the springy double inverted pendulum
// (SpringyDip, foot pinned) that also damps the leg spring's bounce through the hip torque.
// Derivation: docs/modeling.md, "A stance law that damps the spring (`landing_law =
// takeoff_spring_damping`)".
//
// Why. The paper's law (BalanceLaw, eq. 16: L''' = kdd L'' + kd L' + kL L + kq (qa - u),
// Gamba & Featherstone, ICRA 2021; the HOSM paper's qa = q1 + q3) is a design on the 4-state
// plant qa' = Y1 L + Y2 L'' that neglects q2' (eq. 13). On the whole pinned robot (6 states)
// the spring is left almost as it is: linearised at the failed robot's balance point
// (K = 1000 N/m, D = 8 N s/m, qa = 0) the paper's loop has the spring pair at
// -1.44 +- 20.6i rad/s, a decay time of 0.69 s (the ringing measured in hosm-spring-failure).
//
// State and input. With the foot pinned, the state (q1, q2, q3, q1', q2', q3') maps one to one
// onto (near a balance point; sign conventions of docs/modeling.md, "Conventions": x right,
// y up, angles counter-clockwise, q2 > 0 extends the leg)
//     x = (L, L', L'', qa - u, e_s, q2'),
//     L   = H11 q1' + H12 q2' + H13 q3'         angular momentum about the foot (eq. 6)
//     L'  = -m g cx,  L'' = -m g cx'            cx = CoM x - foot x (eqs. 4, 5)
//     qa  = q1 + q3                             torso angle (absolute), u the law input
//     e_s = q2 + g (m2 + m3) cos(q1) / K        the spring's deflection from the one that
//                                               holds the current pose statically (row q2 of
//                                               eq. 3 at rest: K q2 = -g (m2 + m3) cos q1),
// and the input is v = L''' = -m g cx'' = -g fx (eq. 9: the horizontal ground force), which
// TorqueMap (eq. 21) turns into the hip torque tau3 exactly. So d/dt (L, L', L'') = (L', L'', v)
// holds exactly, and linearising the rest at a balance point (qa*, K) gives
//     x' = A x + B v,   A, B by central differences of TorqueMap + the forward dynamics (eq. 3)
// at construction (B = (0, 0, 1, 0, 0, b6): v drives q2'' directly, b6 = 0.122 m/s^2 per
// N m/s^2 at qa = 0, K = 1000, because the leg leans 0.45 rad: the hip torque that moves the
// CoM sideways also pushes along the spring).
// The law is full state feedback, the paper's form with two more gains:
//     L''' = k(qa, K) . x,                                                          (1)
// with k placing the 6 closed-loop eigenvalues of A + B k at the paper's four,
// pole, pole, pole, -1/Tc (Tc of the balance point), and the spring pair at the same natural
// frequency as it has without the law, w_s = sqrt(-A(q2', e_s)), with damping ratio zeta_s:
//     -zeta_s w_s +- i w_s sqrt(1 - zeta_s^2)   (zeta_s < 1),                         (2)
//     -w_s (zeta_s -+ sqrt(zeta_s^2 - 1))       (zeta_s >= 1: two real roots, product w_s^2).
// k by Ackermann's formula, k = -e6^T C^-1 P(A), C = [B, AB, .., A^5 B] (single input; the
// pair (A, B) is controllable at every grid point, tested), P the desired characteristic
// polynomial. The spring pair keeps its frequency: the law damps the bounce, it does not
// stiffen the leg (a stiffer pair would ask for more horizontal force for the same state).
// In energy terms: the feedback makes the spring mode's energy decay at 2 zeta_s w_s instead
// of D / m (its passive rate), the hip doing negative work on it through the horizontal
// ground force.
//
// Gain schedule. k is computed at construction on a grid of balance points: qa* from -1.2 to
// 1.2 rad in steps of 0.1 rad and K geometric from K_min to K_max (9 values; D = K D0/K0, the
// failure scaling both), and interpolated bilinearly in (qa, log K) at run time, with the
// current qa (as the paper's law uses the current Tc) and the stiffness the variant assumes:
//     Ks::model      the robot's K (the intact spring);
//     Ks::estimate   sig::spring_hat(0), the HOSM observer's K_hat;
//     Ks::scaled     sig::passive_scale x the robot's K (the true spring after a failure).
// qa and K outside the grid are clamped to it; a grid point with no balance point takes the
// gains of its neighbour toward qa = 0. The table (SpringModeGainTable) can be built once
// and given to the laws of many runs of the same robot and params.
// Spring force for the torque map: Src as TorqueMap (model: the robot's, signal: sig::tau_s).
//
// Ports (outputs as TorqueMap's, so that a monopod::Switch can swap the two)
//   inputs   sig::q<3>, sig::dq<3>   [rad, m, rad; rad/s, m/s, rad/s]  q1 (absolute), q2, q3
//            sig::u                  [rad] the law input (ZeroInsertion)
//            sig::tau_s              [N]   only with SpringSource::signal
//            sig::spring_hat         [N/m, N s/m] only with Ks::estimate
//            sig::passive_scale      [-]   only with Ks::scaled
//   outputs  sig::tau3               [N m] hip torque
//            sig::ddq<3>             predicted (q1'', q2'', q3'')
//            sig::torque_status      fault bits (non-finite or implausible input, singular)
//   direct feedthrough: yes. Stateless. No allocation (the gain table is a fixed-size array).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <complex>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/LU>  // construction only: T^-1 and the controllability solve

#include <monopod/block.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/laws/hosm/observer.hpp>  // sig::spring_hat
#include <monopod/params.hpp>
#include <monopod/robots/dip/passive_failure.hpp>  // sig::passive_scale
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace monopod::laws {

// Which stiffness the law schedules its gains on (see the header comment).
enum class StiffnessSource { model, estimate, scaled };

struct SpringModeBalanceParams {
  double pole = -20.0;        // rad/s, the three balance poles (the fourth is -1/Tc), as BalanceLaw's
  double spring_zeta = 0.7071067811865476;  // -, damping ratio of the spring pair (2): 1/sqrt 2; >= 1: real roots
  double K_min = 250.0;       // N/m, stiffness range of the gain table
  double K_max = 4000.0;      // N/m

  void validate() const {
    const auto bad = [](const char* n, double v, const char* should) {
      throw std::invalid_argument(std::string(n) + " = " + std::to_string(v) + ", should be " + should);
    };
    if (!(pole < 0.0) || !std::isfinite(pole)) bad("pole", pole, "finite and < 0 (rad/s)");
    if (!(spring_zeta > 0.0) || !std::isfinite(spring_zeta)) bad("spring_zeta", spring_zeta, "finite and > 0");
    if (!(K_min > 0.0) || !std::isfinite(K_min)) bad("K_min", K_min, "finite and > 0 (N/m)");
    if (!(K_max > K_min) || !std::isfinite(K_max)) bad("K_max", K_max, "finite and > K_min (N/m)");
  }
};

// The gain schedule of SpringModeBalance (the grid of designs of "Gain schedule" above) for
// one robot and one SpringModeBalanceParams; it does not depend on the law's spring-force or
// stiffness source. Built once (the law's static gain_table(robot, params)), it can be given
// read-only to every law of the same robot and params (the cells of a map), whose
// constructor then copies it instead of making the 225 designs again.
struct SpringModeGainTable {
  static constexpr int qa_points = 25;  // -1.2 .. 1.2 rad
  static constexpr int K_points = 9;
  robots::SpringyDipParams<double> robot{};  // what it was built for
  SpringModeBalanceParams params{};
  std::array<Eigen::Matrix<double, 1, 6>, qa_points * K_points> gains{};
  std::array<bool, qa_points * K_points> ok{};

  // Built for this robot and these params: every field equal.
  [[nodiscard]] bool built_for(const robots::SpringyDipParams<double>& r, const SpringModeBalanceParams& p) const {
    if (p.pole != params.pole || p.spring_zeta != params.spring_zeta || p.K_min != params.K_min ||
        p.K_max != params.K_max)
      return false;
    std::array<double, 32> mine{};  // SpringyDipParams has 15 fields
    std::size_t n = 0;
    monopod::params::for_each_field(robot, [&](std::string_view, const auto& v, const auto&) {
      if (n < mine.size()) mine[n] = v;
      ++n;
    });
    bool same = n <= mine.size();
    n = 0;
    monopod::params::for_each_field(r, [&](std::string_view, const auto& v, const auto&) {
      same = same && n < mine.size() && v == mine[n];
      ++n;
    });
    return same;
  }
};

namespace detail {
template <SpringSource Src, StiffnessSource Ks>
struct spring_mode_inputs {
  using base = signals<sig::q<3>, sig::dq<3>, sig::u>;
  using with_tau = std::conditional_t<Src == SpringSource::signal,
                                      signals<sig::q<3>, sig::dq<3>, sig::u, sig::tau_s>, base>;
};
template <class L, StiffnessSource Ks>
struct add_stiffness_input {
  using type = L;
};
template <class... S>
struct add_stiffness_input<signals<S...>, StiffnessSource::estimate> {
  using type = signals<S..., sig::spring_hat>;
};
template <class... S>
struct add_stiffness_input<signals<S...>, StiffnessSource::scaled> {
  using type = signals<S..., sig::passive_scale>;
};
}  // namespace detail

template <SpringSource Src = SpringSource::model, StiffnessSource Ks = StiffnessSource::model>
struct SpringModeBalance {
  static constexpr std::string_view name = "spring_mode_balance";
  using scalar = double;
  using inputs =
      typename detail::add_stiffness_input<typename detail::spring_mode_inputs<Src, Ks>::with_tau, Ks>::type;
  using outputs = signals<sig::tau3, sig::ddq<3>, sig::torque_status>;
  static constexpr bool direct_feedthrough = true;
  using Params = SpringModeBalanceParams;
  using Robot = robots::SpringyDip<double>;
  using Vec3 = Eigen::Vector3d;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Gains = Eigen::Matrix<double, 1, 6>;
  struct state {};

  static constexpr int qa_points = SpringModeGainTable::qa_points;
  static constexpr double qa_lo = -1.2, qa_step = 0.1;
  static constexpr int K_points = SpringModeGainTable::K_points;

  // The linear model (A, B) of x = (L, L', L'', qa, e_s, q2') at one balance point, and what
  // the design made of it: for tests and the documentation's numbers.
  struct Design {
    Mat6 A = Mat6::Zero();
    Vec6 B = Vec6::Zero();
    Gains k = Gains::Zero();
    double Tc = 0.0, w_s = 0.0;
    bool ok = false;
  };

  SpringModeBalance(const Robot& robot, const Params& p) : map_(robot), p_(p) {
    p_.validate();
    auto& table_gains = table_.gains;
    auto& table_ok = table_.ok;
    table_.robot = robot.params();
    table_.params = p_;
    for (int j = 0; j < K_points; ++j) {
      for (int i = 0; i < qa_points; ++i) {
        const Design d = design(qa_lo + qa_step * i, stiffness_at(j));
        table_ok[index(i, j)] = d.ok;
        table_gains[index(i, j)] = d.k;
      }
      // grid points with no balance point: the gains of the neighbour toward qa = 0
      const int mid = qa_points / 2;
      if (!table_ok[index(mid, j)])
        throw std::invalid_argument("SpringModeBalance: no balance point at qa = 0 for K = " +
                                    std::to_string(stiffness_at(j)) + " N/m (K_min too small?)");
      for (int i = mid + 1; i < qa_points; ++i)
        if (!table_ok[index(i, j)]) table_gains[index(i, j)] = table_gains[index(i - 1, j)];
      for (int i = mid - 1; i >= 0; --i)
        if (!table_ok[index(i, j)]) table_gains[index(i, j)] = table_gains[index(i + 1, j)];
    }
  }
  // The same law with the gain table `table` (built for this robot and p: else
  // std::invalid_argument) instead of its own designs.
  SpringModeBalance(const Robot& robot, const Params& p, const SpringModeGainTable& table)
      : map_(robot), p_(p), table_(table) {
    p_.validate();
    if (!table_.built_for(robot.params(), p_))
      throw std::invalid_argument("SpringModeBalance: the gain table was built for another robot or other params");
  }
  // The gain table of (robot, p), for the constructor above.
  [[nodiscard]] static SpringModeGainTable gain_table(const Robot& robot, const Params& p) {
    return SpringModeBalance{robot, p}.table_;
  }
  [[nodiscard]] const SpringModeGainTable& table() const noexcept { return table_; }
  state initial_state() const { return {}; }

  [[nodiscard]] double stiffness_at(int j) const {
    return p_.K_min * std::pow(p_.K_max / p_.K_min, static_cast<double>(j) / (K_points - 1));
  }

  // Linearisation and pole placement at the balance point (qa*, K) (the header's (1), (2)).
  [[nodiscard]] Design design(double qa_star, double K) const {
    Design d;
    const Robot& robot = map_.robot();
    auto rp = robot.params();
    rp.D *= K / rp.K;
    rp.K = K;
    const Robot R{rp};
    robots::BalancePoint<double> bp;
    try {
      bp = robots::balance_point(R, qa_star, robots::Angle::absolute);
    } catch (const std::invalid_argument&) {
      return d;
    }
    if (!bp.converged) return d;
    const TorqueMap<double, Robot, SpringSource::model> map{R};
    const auto f = [&](const Vec6& z, double v) {
      const Vec3 q = z.head<3>(), dq = z.tail<3>();
      const double tau3 = map.solve(q, dq, v, 0.0).tau3;
      Vec6 r;
      r << dq, R.forward_dynamics_fixed(q, dq, tau3);
      return r;
    };
    const auto phi = [&](const Vec6& z) { return coordinates(R, z.head<3>(), z.tail<3>(), 0.0, K); };
    Vec6 z0;
    z0 << bp.q, 0.0, 0.0, 0.0;
    Mat6 J = Mat6::Zero(), T = Mat6::Zero();
    for (int c = 0; c < 6; ++c) {
      const double h = c == 1 || c == 4 ? 1e-7 : 1e-6;  // q2 and q2' in m, m/s
      Vec6 zp = z0, zm = z0;
      zp(c) += h;
      zm(c) -= h;
      J.col(c) = (f(zp, 0.0) - f(zm, 0.0)) / (2.0 * h);
      T.col(c) = (phi(zp) - phi(zm)) / (2.0 * h);
    }
    const Vec6 Bz = (f(z0, 1.0) - f(z0, -1.0)) / 2.0;  // affine in v: exact up to rounding
    const Eigen::FullPivLU<Mat6> Tlu(T);
    if (!Tlu.isInvertible()) return d;
    d.A = T * J * Tlu.inverse();
    d.B = T * Bz;
    d.Tc = bp.Tc;
    d.w_s = std::sqrt(std::max(-d.A(5, 4), 1e-12));
    // desired characteristic polynomial, lowest power first
    // (2): a complex pair for zeta_s < 1, two real roots -w_s (zeta_s -+ sqrt(zeta_s^2 - 1)) from 1 on
    const double z = p_.spring_zeta;
    const std::complex<double> sp = z < 1.0 ? std::complex<double>(-z * d.w_s, d.w_s * std::sqrt(1.0 - z * z))
                                            : std::complex<double>(-d.w_s * (z - std::sqrt(z * z - 1.0)), 0.0);
    const std::complex<double> sq = z < 1.0 ? std::conj(sp) : std::complex<double>(-d.w_s * (z + std::sqrt(z * z - 1.0)), 0.0);
    const std::complex<double> roots[6] = {p_.pole, p_.pole, p_.pole, -1.0 / bp.Tc, sp, sq};
    std::complex<double> c[7] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int r = 0; r < 6; ++r) {
      for (int j = r + 1; j >= 1; --j) c[j] = c[j - 1] - roots[r] * c[j];
      c[0] = -roots[r] * c[0];
    }
    Mat6 C, P = Mat6::Zero(), Ak = Mat6::Identity();
    Vec6 col = d.B;
    for (int j = 0; j < 6; ++j) {
      C.col(j) = col;
      col = d.A * col;
    }
    for (int j = 0; j <= 6; ++j) {
      P += c[j].real() * Ak;
      Ak = Ak * d.A;
    }
    const Eigen::FullPivLU<Mat6> Clu(C.transpose());
    if (Clu.rank() < 6) return d;
    Vec6 e6 = Vec6::Zero();
    e6(5) = 1.0;
    const Vec6 w = Clu.solve(e6);  // C^-T e6
    d.k = -(P.transpose() * w).transpose();
    d.ok = d.k.allFinite();
    return d;
  }

  // x of the header comment for the pinned robot R with stiffness K (u: the law input).
  [[nodiscard]] static Vec6 coordinates(const Robot& R, const Vec3& q, const Vec3& dq, double u, double K) {
    const auto& rp = R.params();
    const double m = R.total_mass(), g = rp.g;
    const Eigen::Vector2d c = R.com_fixed(q), vc = R.com_velocity_fixed(q, dq);
    Vec6 x;
    x << R.angular_momentum_fixed(q, dq), -m * g * c(0), -m * g * vc(0), q(0) + q(2) - u,
        q(1) + g * (rp.m2 + rp.m3) * std::cos(q(0)) / K, dq(1);
    return x;
  }

  // Bilinear interpolation of the gain table in (qa, log K), both clamped to the grid.
  [[nodiscard]] Gains gains(double qa, double K) const {
    const double fi = std::clamp((qa - qa_lo) / qa_step, 0.0, double(qa_points - 1));
    const double lk = std::log(std::clamp(K, p_.K_min, p_.K_max) / p_.K_min) / std::log(p_.K_max / p_.K_min);
    const double fj = std::clamp(lk * (K_points - 1), 0.0, double(K_points - 1));
    const int i = std::min(static_cast<int>(fi), qa_points - 2), j = std::min(static_cast<int>(fj), K_points - 2);
    const double a = fi - i, b = fj - j;
    const auto& g = table_.gains;
    return (1 - a) * (1 - b) * g[index(i, j)] + a * (1 - b) * g[index(i + 1, j)] + (1 - a) * b * g[index(i, j + 1)] +
           a * b * g[index(i + 1, j + 1)];
  }

  struct Solution {
    double tau3 = 0.0;        // N m
    Vec3 ddq = Vec3::Zero();  // predicted joint accelerations
    Vec6 x = Vec6::Zero();    // the state of (1)
    double Lddd = 0.0;        // N m/s^2, (1)
    double K = 0.0;           // N/m, the stiffness scheduled on
    Fault fault = Fault::none;
  };

  [[nodiscard]] Solution solve(const Vec3& q, const Vec3& dq, double u, double tau_s, double K) const {
    Solution r;
    if (const Fault bad = input_faults(q, dq, u, tau_s, K); any(bad)) {
      r.fault = bad;
      return r;
    }
    const Robot& robot = map_.robot();
    r.K = std::clamp(K, p_.K_min, p_.K_max);
    r.x = coordinates(robot, q, dq, u, r.K);
    r.Lddd = gains(q(0) + q(2), r.K).dot(r.x);
    const auto s = map_.solve(q, dq, r.Lddd, tau_s);
    r.fault = s.fault;
    if (any(s.fault)) return r;
    r.tau3 = s.tau3;
    r.ddq = s.ddq;
    if (!std::isfinite(r.tau3) || !r.ddq.allFinite()) {
      Solution z;
      z.fault = Fault::nonfinite_output;
      return z;
    }
    return r;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    double tau_s = 0.0, K = map_.robot().params().K;
    if constexpr (Src == SpringSource::signal) tau_s = get<sig::tau_s>(in);
    if constexpr (Ks == StiffnessSource::estimate) K = get<sig::spring_hat>(in)(0);
    if constexpr (Ks == StiffnessSource::scaled) K *= get<sig::passive_scale>(in);
    const Solution r = solve(get<sig::q<3>>(in), get<sig::dq<3>>(in), get<sig::u>(in), tau_s, K);
    get<sig::tau3>(out) = r.tau3;
    get<sig::ddq<3>>(out) = r.ddq;
    get<sig::torque_status>(out) = r.fault;
  }

  [[nodiscard]] const Robot& robot() const noexcept { return map_.robot(); }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

 private:
  static constexpr int index(int i, int j) { return j * qa_points + i; }
  TorqueMap<double, Robot, Src> map_;
  Params p_;
  SpringModeGainTable table_{};
};

}  // namespace monopod::laws
