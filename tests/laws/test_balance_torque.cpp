// BalanceLaw and TorqueMap on the SpringyDip / RigidDip models (fixed base, foot pinned).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include <monopod/compose.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>

#include "laws_test_support.hpp"

using namespace monopod;
using robots::Angle;

namespace {
const robots::SpringyDip<double>& icra_robot() {
  static const robots::SpringyDip<double> r{robots::presets::icra2021()};
  return r;
}

// Fixed-base forward dynamics (RigidDip has none of its own): H ddq = -C + (0, [tau_s,] tau3).
template <class Robot, class V>
V fixed_forward(const Robot& robot, const V& q, const V& dq, double tau3) {
  if constexpr (Robot::fixed_dofs == 3) {
    return robot.forward_dynamics_fixed(q, dq, tau3);
  } else {
    V rhs = -robot.bias_fixed(q, dq);
    rhs(1) += tau3;
    return robot.mass_matrix_fixed(q).ldlt().solve(rhs);
  }
}

template <class Robot>
using Vq = Eigen::Matrix<double, Robot::fixed_dofs, 1>;

template <class Robot, Angle A, int N>
struct Controller {
  static constexpr int n = Robot::fixed_dofs;
  using chain_t = decltype(std::declval<laws::Command<>>() | std::declval<laws::PreviewFilter<N>>() |
                           std::declval<laws::ZeroInsertion<>>() | std::declval<laws::BalanceLaw<double, A, Robot>>() |
                           std::declval<laws::TorqueMap<double, Robot>>());
  using bus_t = bus<double, sig::qc, sig::qc_rate, sig::qc_accel, sig::qc_ahead, sig::af, sig::preview_status, sig::u,
                    sig::zeros_status, sig::q<n>, sig::dq<n>, sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status,
                    sig::tau3, sig::ddq<n>, sig::torque_status>;
};

template <class Robot, Angle A, int N>
auto make_chain(const Robot& robot, const laws::Schedule<double, 16>& sch, double h, laws::BalancePoles<double> poles) {
  const laws::PreviewFilter<N> pf(h, laws::balanced_tc_table<129>(robot, A, -1.5, 1.5));
  return laws::Command<>(sch, pf.preview_horizon()) | pf | laws::ZeroInsertion<>(poles) |
         laws::BalanceLaw<double, A, Robot>(robot, poles) | laws::TorqueMap<double, Robot>(robot);
}

struct Trace {
  std::vector<double> t, L, dL, ddL, lddd, cx, qa, qt, q2, tau3;
  Fault faults = Fault::none;
};

// Fixed-base simulation, controller evaluated at every RK4 stage (continuous controller,
// as in the paper), discrete state (the preview window) advanced once per tick.
template <class Robot, Angle A, int N>
Trace simulate(const Robot& robot, const laws::Schedule<double, 16>& sch, double h, double t_end,
               laws::BalancePoles<double> poles) {
  constexpr int n = Robot::fixed_dofs;
  using X = Eigen::Matrix<double, 2 * n + 1, 1>;
  const auto chain = make_chain<Robot, A, N>(robot, sch, h, poles);
  auto s = chain.initial_state();
  typename Controller<Robot, A, N>::bus_t b{};
  chain.prime(s, b, 0.0, h);  // the command and a full preview window at t = 0
  const auto bp = robots::balance_point(robot, 0.0, A);
  X x = X::Zero();
  if constexpr (n == 3) {
    x.template head<3>() = bp.q;
  } else {
    x(0) = bp.q(0);
    x(1) = bp.q(2);
  }
  x(2 * n) = A == Angle::relative ? (n == 3 ? x(2) : x(1)) : x(0) + (n == 3 ? x(2) : x(1));  // q_t starts at qa
  Trace tr;
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int k = 0; k <= steps; ++k) {
    const double tk = k * h;
    get<sig::q<n>>(b) = x.template head<n>();
    get<sig::dq<n>>(b) = x.template segment<n>(n);
    chain.evaluate(s, b, tk);
    const auto tick_bus = b;
    tr.t.push_back(tk);
    tr.L.push_back(get<sig::L>(b)(0));
    tr.dL.push_back(get<sig::L>(b)(1));
    tr.ddL.push_back(get<sig::L>(b)(2));
    tr.lddd.push_back(get<sig::Lddd>(b));
    tr.cx.push_back(robot.com_fixed(x.template head<n>())(0));
    tr.qa.push_back(get<sig::qa>(b));
    tr.qt.push_back(x(2 * n));
    tr.q2.push_back(n == 3 ? x(1) : 0.0);
    tr.tau3.push_back(get<sig::tau3>(b));
    tr.faults |= get<sig::preview_status>(b) | get<sig::law_status>(b) | get<sig::torque_status>(b) |
                 get<sig::zeros_status>(b);
    if (k == steps) break;
    auto rhs = [&](double t, const X& xx, X& dx) {
      get<sig::q<n>>(b) = xx.template head<n>();
      get<sig::dq<n>>(b) = xx.template segment<n>(n);
      chain.evaluate(s, b, t);
      dx.template head<n>() = xx.template segment<n>(n);
      dx.template segment<n>(n) = fixed_forward(robot, Eigen::Matrix<double, n, 1>(xx.template head<n>()),
                                                    Eigen::Matrix<double, n, 1>(xx.template segment<n>(n)), get<sig::tau3>(b));
      dx(2 * n) = poles.lambda1 * (xx(2 * n) - get<sig::qc>(b));
    };
    laws_test::rk4_step<2 * n + 1>(rhs, tk, x, h);
    chain.update(s, tick_bus, tk, h);
  }
  return tr;
}

double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b, std::size_t from = 0) {
  double m = 0;
  for (std::size_t i = from; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}
struct FdErrors {
  double e[4];      // |L' - dL/dt|, |L'' - dL'/dt|, |L''' - dL''/dt|, |m cx'' + L'''/g|
  double scale[4];  // max |L'|, |L''|, |L'''|, |L'''/g|
  double q2_range;
};
template <int N>
FdErrors fd_errors(double h) {
  // A smooth command (a sine from t = 0) so central differences apply at every interior tick.
  const auto& robot = icra_robot();
  laws::Schedule<double, 16> sch(0.0, 0.0);
  sch.sine(0.4, 1.0, 3);
  const Trace tr = simulate<robots::SpringyDip<double>, Angle::relative, N>(robot, sch, h, 1.0, {-20.0, -20.0, -20.0});
  CHECK(tr.faults == Fault::none);
  const double m = robot.total_mass(), g = robot.params().g;
  FdErrors f{};
  double q2min = 1, q2max = -1;
  for (std::size_t k = 1; k + 1 < tr.t.size(); ++k) {
    const double r[4] = {(tr.L[k + 1] - tr.L[k - 1]) / (2 * h) - tr.dL[k],
                         (tr.dL[k + 1] - tr.dL[k - 1]) / (2 * h) - tr.ddL[k],
                         (tr.ddL[k + 1] - tr.ddL[k - 1]) / (2 * h) - tr.lddd[k],
                         m * (tr.cx[k + 1] - 2 * tr.cx[k] + tr.cx[k - 1]) / (h * h) + tr.lddd[k] / g};
    const double v[4] = {tr.dL[k], tr.ddL[k], tr.lddd[k], tr.lddd[k] / g};
    for (int i = 0; i < 4; ++i) {
      f.e[i] = std::max(f.e[i], std::abs(r[i]));
      f.scale[i] = std::max(f.scale[i], std::abs(v[i]));
    }
    q2min = std::min(q2min, tr.q2[k]);
    q2max = std::max(q2max, tr.q2[k]);
  }
  f.q2_range = q2max - q2min;
  return f;
}
}  // namespace

TEST_CASE("BalanceLaw: L, L', L'' are the springy-leg derivatives; TorqueMap realises L''' (m cx'' = -L'''/g)") {
  // Central differences along a closed-loop motion of the pinned-foot springy robot. The
  // residuals are the differences' truncation errors, O(h^2): they must be small AND shrink
  // about 4x when h halves (a wrong identity leaves an O(1) residual that does not shrink).
  // The preview spans 4 s = 16 Tc: with a short window the slide of its far end (terminal
  // condition y = qc there) moves y by ~e^(-span/Tc) per tick, a small jump of the law's
  // output at every tick that central differences would see as an O(h) residual.
  const FdErrors a = fd_errors<8000>(5e-4), b = fd_errors<16000>(2.5e-4);
  const std::string what[4] = {"L' - dL/dt", "L'' - dL'/dt", "L''' - dL''/dt", "m cx'' + L'''/g"};
  for (int i = 0; i < 4; ++i) {
    MESSAGE(what[i] << ": " << a.e[i] << " (h = 0.5 ms), " << b.e[i] << " (h = 0.25 ms), scale " << a.scale[i]);
    CHECK(b.e[i] < 1e-3 * b.scale[i]);
    CHECK(b.e[i] < a.e[i] / 3.0);
  }
  MESSAGE("q2 range " << a.q2_range * 100 << " cm");
  CHECK(a.q2_range > 1e-3);  // the spring does move: the q2 terms are exercised
  const auto& robot = icra_robot();
  const double m = robot.total_mass(), g = robot.params().g;
  // L from the law equals the robot's own angular momentum about the foot.
  const auto bp = robots::balance_point(robot, 0.3, Angle::relative);
  const Eigen::Vector3d dq(0.3, -0.2, 1.1);
  const laws::BalanceLaw<double, Angle::relative> law(robot, {-20.0, -20.0, -20.0});
  const auto ev = law.evaluate(law.initial_state(), bp.q, dq, 0.1);
  CHECK(ev.L(0) == doctest::Approx(robot.angular_momentum_fixed(bp.q, dq)).epsilon(1e-12));
  CHECK(ev.L(2) == doctest::Approx(-g * m * robot.com_velocity_fixed(bp.q, dq)(0)).epsilon(1e-12));
  CHECK(ev.L(1) == doctest::Approx(0.0).epsilon(1e-9));  // balanced: cx = 0
  CHECK(ev.Tc == doctest::Approx(bp.Tc).epsilon(1e-12));
}

TEST_CASE("TorqueMap: H ddq + C = (tau0, 0, tau_s, tau3) with tau0 = -L'''/g; ddq = forward dynamics") {
  const auto& robot = icra_robot();
  const laws::TorqueMap<double> tm(robot);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double qa = 1.2 * U(rng);
    Eigen::Vector3d q = robots::balance_point(robot, qa, Angle::relative).q;
    q += Eigen::Vector3d(0.1 * U(rng), 0.01 * U(rng), 0.1 * U(rng));
    const Eigen::Vector3d dq(2 * U(rng), 0.3 * U(rng), 3 * U(rng));
    const double lddd = 200 * U(rng);
    const auto r = tm.solve(q, dq, lddd, 0.0);
    REQUIRE(r.fault == Fault::none);
    const auto fd = robot.fixed_dynamics(q, dq);
    Eigen::Vector4d acc(0, r.ddq(0), r.ddq(1), r.ddq(2));
    const Eigen::Vector4d tau(-lddd / robot.params().g, 0.0, robot.spring_force(q(1), dq(1)), r.tau3);
    const Eigen::Vector4d res = fd.H * acc + fd.C - tau;
    CHECK(res.norm() <= 1e-10 * (1 + tau.norm() + fd.C.norm()));
    const Eigen::Vector3d fwd = robot.forward_dynamics_fixed(q, dq, r.tau3);
    CHECK((fwd - r.ddq).norm() <= 1e-9 * (1 + fwd.norm()));
  }
  // Spring force from a signal (an observer): same result when the signal equals the model.
  const laws::TorqueMap<double, robots::SpringyDip<double>, laws::SpringSource::signal> tms(robot);
  const Eigen::Vector3d q = robots::balance_point(robot, 0.2, Angle::relative).q, dq(0.1, 0.2, 0.3);
  const auto a = tm.solve(q, dq, 5.0, 0.0);
  const auto b = tms.solve(q, dq, 5.0, robot.spring_force(q(1), dq(1)));
  CHECK(a.tau3 == doctest::Approx(b.tau3).epsilon(1e-14));
  const auto c = tms.solve(q, dq, 5.0, robot.spring_force(q(1), dq(1)) + 10.0);
  CHECK(std::abs(c.tau3 - a.tau3) > 1e-3);
  // Non-finite input: fault and zero torque.
  const auto bad = tm.solve(q, dq, std::nan(""), 0.0);
  CHECK(bad.fault == Fault::nonfinite_input);
  CHECK(bad.tau3 == 0.0);
}

TEST_CASE("RigidDip: the same law and torque map through the padded eq. (7)") {
  const auto& springy = icra_robot();
  const double q2_lock = robots::balance_point(springy, 0.0, Angle::relative).q(1);
  const robots::RigidDip<double> rigid(springy, q2_lock);
  const laws::TorqueMap<double, robots::RigidDip<double>> tm(rigid);
  const auto bp = robots::balance_point(rigid, 0.4, Angle::relative);
  const Eigen::Vector2d q(bp.q(0) + 0.05, bp.q(2) - 0.02), dq(0.4, -1.0);
  const auto r = tm.solve(q, dq, 30.0, 0.0);
  REQUIRE(r.fault == Fault::none);
  CHECK(r.ddq(1) == 0.0);
  const Eigen::Vector2d fwd = fixed_forward(rigid, q, dq, r.tau3);
  CHECK(fwd(0) == doctest::Approx(r.ddq(0)).epsilon(1e-10));
  CHECK(fwd(1) == doctest::Approx(r.ddq(2)).epsilon(1e-10));
  const auto fd = rigid.fixed_dynamics(q, dq);  // (0, 1, 3)
  CHECK(fd.H(0, 1) * r.ddq(0) + fd.H(0, 2) * r.ddq(2) + fd.C(0) == doctest::Approx(-30.0 / springy.params().g));
  const laws::BalanceLaw<double, Angle::relative, robots::RigidDip<double>> law(rigid, {-20.0, -20.0, -20.0});
  const auto ev = law.evaluate(law.initial_state(), q, dq, 0.0);
  CHECK(ev.L(0) == doctest::Approx(rigid.angular_momentum_fixed(q, dq)).epsilon(1e-12));
  CHECK(ev.ys.safe);
}

TEST_CASE("absolute angle qa = q1 + q3: Y1, Y2 as in the static balance; faults hold the last safe Tc") {
  const auto& robot = icra_robot();
  const laws::BalanceLaw<double, Angle::absolute> law(robot, {-20.0, -20.0, -20.0});
  const auto bp = robots::balance_point(robot, 1.2, Angle::absolute);
  const auto ev = law.evaluate(law.initial_state(), bp.q, Eigen::Vector3d::Zero(), 1.2);
  CHECK(ev.qa == doctest::Approx(1.2));
  CHECK(ev.ys.Y1 == doctest::Approx(bp.Y1).epsilon(1e-12));
  CHECK(ev.ys.Y2 == doctest::Approx(bp.Y2).epsilon(1e-12));
  CHECK(ev.Tc == doctest::Approx(bp.Tc).epsilon(1e-12));
  CHECK(ev.Lddd == doctest::Approx(0.0).epsilon(1e-9));  // at rest, balanced, u = qa
  const auto rel = robots::balance_point(robot, bp.q(2), Angle::relative);
  MESSAGE("balanced at q3 = " << bp.q(2) << ": Tc(absolute) = " << bp.Tc << " s, Tc(relative) = " << rel.Tc << " s");

  // A Tc outside [tc_min, tc_max] is treated as singular: fault, and the held values are used.
  laws::BalanceLawOptions<double> opt;
  opt.tc_max = 0.1;
  const laws::BalanceLaw<double, Angle::relative> strict(robot, {-20.0, -20.0, -20.0}, opt);
  auto st = strict.initial_state();
  const auto e2 = strict.evaluate(st, bp.q, Eigen::Vector3d::Zero(), 0.0);
  CHECK(e2.fault == Fault::singular_configuration);
  CHECK(e2.Tc == doctest::Approx(st.Tc));
  CHECK(std::isfinite(e2.Lddd));
  const auto e3 = strict.evaluate(st, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero(), 0.0);
  CHECK(e3.fault == Fault::nonfinite_input);
  CHECK(e3.Lddd == 0.0);
}

TEST_CASE("tracking the ICRA command on the pinned-foot robots: springy vs rigid vs the linear theory") {
  // Not the paper's experiment (no contact, no landing): the same controller on the
  // fixed-base models, to show the chain balances and tracks, and how close springy and rigid are.
  const auto& springy = icra_robot();
  const double q2_lock = robots::balance_point(springy, 0.0, Angle::relative).q(1);
  const robots::RigidDip<double> rigid(springy, q2_lock);
  const auto sch = laws::icra2021_tracking(1.0);
  const double h = 1e-3, t_end = sch.t_end() + 1.0;
  const laws::BalancePoles<double> poles{-20.0, -20.0, -20.0};
  const Trace ts = simulate<robots::SpringyDip<double>, Angle::relative, 2000>(springy, sch, h, t_end, poles);
  const Trace tr = simulate<robots::RigidDip<double>, Angle::relative, 2000>(rigid, sch, h, t_end, poles);
  CHECK(ts.faults == Fault::none);
  CHECK(tr.faults == Fault::none);
  const double e_s = max_abs_diff(ts.qa, ts.qt), e_r = max_abs_diff(tr.qa, tr.qt), e_sr = max_abs_diff(ts.qa, tr.qa);
  double q2min = 1, q2max = -1, cxmax = 0, taumax = 0, qamin = 9, qamax = -9;
  for (std::size_t k = 0; k < ts.t.size(); ++k) {
    q2min = std::min(q2min, ts.q2[k]);
    q2max = std::max(q2max, ts.q2[k]);
    cxmax = std::max(cxmax, std::abs(ts.cx[k]));
    taumax = std::max(taumax, std::abs(ts.tau3[k]));
    qamin = std::min(qamin, ts.qa[k]);
    qamax = std::max(qamax, ts.qa[k]);
  }
  MESSAGE("max |qa - q_t|: springy " << e_s << " rad, rigid " << e_r << " rad; max |qa_springy - qa_rigid| = " << e_sr
                                     << " rad; q2 range " << (q2max - q2min) * 100 << " cm; max |cx| " << cxmax * 100
                                     << " cm; max |tau3| " << taumax << " N m; qa in [" << qamin << ", " << qamax << "]");
  CHECK(e_s < 0.3);   // large, fast motions on a nonlinear plant: errors at ramp corners
  CHECK(e_r < 0.3);
  CHECK(e_sr < 0.1);  // the spring has little effect on the closed loop (the paper's result)
  CHECK(std::abs(ts.qa.back() - ts.qt.back()) < 1e-3);
  CHECK(cxmax < 0.2);
}

TEST_CASE("a robot that cannot balance over the command's range is refused with that said first") {
  auto p = monopod::robots::presets::icra2021();
  p.K = 1e-9;  // the spring cannot hold the robot up: Tc^2 = -Y2/Y1 is not positive
  const monopod::robots::SpringyDip<double> robot{p};
  CHECK_THROWS_WITH_AS((void)monopod::laws::balanced_tc_table(robot, monopod::robots::Angle::relative, -1.3, 1.3),
                       doctest::Contains("the robot cannot balance over the command's range qa in [-1.3, 1.3] rad"),
                       std::invalid_argument);
}
