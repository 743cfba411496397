// FlightFootPlacement (laws/balance/flight_foot_placement.hpp) against closed forms and the robot's own
// forward dynamics:
//   - the torque it returns, applied in free flight (the model's forward_dynamics, no ground
//     force), gives cx'' = -wn^2 (cx - cx*) - 2 zeta wn cx' (the design equation) exactly, and
//     the CoM's horizontal acceleration is zero (the flight premise);
//   - cx' and H_c against finite differences and conservation along a closed-loop free flight
//     (RK4); cx converges to cx* at the chosen poles;
//   - the zero-momentum target zeroes eq. (1), L_td = H_c + m (cx* vy_td - cy vx);
//   - bad parameters are refused by name, bad inputs give a fault and zero torque.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <monopod/laws/balance/flight_foot_placement.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/robots/dip/presets.hpp>

using namespace monopod;

namespace {
using Law = laws::FlightFootPlacement<laws::SpringSource::model>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
const robots::SpringyDip<double> robot{robots::presets::hosm()};

Law::Solution solve(const Law& law, const Vec5& q, const Vec5& v) {
  return law.solve(q.tail<3>(), v.tail<3>(), Eigen::Vector4d(q(0), q(1), v(0), v(1)), 0.0);
}
double cx_of(const Vec5& q) { return robot.com(q)(0) - q(0); }
// H_c body by body from the geometry of docs/modeling.md (not from H): sum of
// m_i (r_i - c) x (r_i' - c') + I_i w_i.
double Hc_of(const Vec5& q, const Vec5& v) {
  const auto& P = robot.params();
  using V2 = Eigen::Vector2d;
  const auto cross = [](const V2& a, const V2& b) { return a(0) * b(1) - a(1) * b(0); };
  const double q1 = q(2), q2 = q(3), qa = q(2) + q(4);
  const V2 p = q.head<2>(), dp = v.head<2>();
  const V2 e1(-std::sin(q1), std::cos(q1)), n1(-std::cos(q1), -std::sin(q1));
  const V2 e3(std::cos(qa), std::sin(qa)), n3(-std::sin(qa), std::cos(qa));
  const double w1 = v(2), w3 = v(2) + v(4);
  const V2 r[3] = {p + P.c1 * e1, p + (P.l1 + q2 + P.c2) * e1, p + (P.l1 + P.l2 + q2) * e1 + P.c3 * e3};
  const V2 dr[3] = {dp + P.c1 * w1 * n1, dp + v(3) * e1 + (P.l1 + q2 + P.c2) * w1 * n1,
                    dp + v(3) * e1 + (P.l1 + P.l2 + q2) * w1 * n1 + P.c3 * w3 * n3};
  const double ms[3] = {P.m1, P.m2, P.m3}, m = P.m1 + P.m2 + P.m3;
  const V2 c = (ms[0] * r[0] + ms[1] * r[1] + ms[2] * r[2]) / m;
  const V2 dc = (ms[0] * dr[0] + ms[1] * dr[1] + ms[2] * dr[2]) / m;
  double H = (P.I1 + P.I2) * w1 + P.I3 * w3;
  for (int i = 0; i < 3; ++i) H += ms[i] * cross(r[i] - c, dr[i] - dc);
  return H;
}
}  // namespace

TEST_CASE("flight foot placement: the torque realises the design cx'' in free flight") {
  laws::FlightFootPlacementParams p;
  p.wn = 30.0;
  p.zeta = 0.8;
  const Law law{robot, p};
  const double m = robot.total_mass();
  for (int k = 0; k < 50; ++k) {
    Vec5 q, v;
    q << 0.1 * k, 0.05 + 0.01 * k, 0.2 + 0.3 * std::sin(k), -0.01 * (k % 5), -0.4 + 0.5 * std::cos(1.3 * k);
    v << 0.3 * std::sin(2.0 * k), 1.0 - 0.1 * k, 0.7 * std::cos(k), 0.2 * std::sin(3.0 * k), -0.5 + 0.02 * k;
    const auto r = solve(law, q, v);
    REQUIRE(r.fault == Fault::none);
    const Vec5 a = robot.forward_dynamics(q, v, r.tau3, Eigen::Vector2d::Zero());
    // m c_x'' = H(x,:) v' + C(x) (eq. 8 differentiated), and the foot's x'' = a(0)
    const Eigen::Matrix<double, 5, 5> H = robot.mass_matrix(q);
    const double cddx = (H.row(0).dot(a) + robot.bias(q, v)(0)) / m;
    CHECK(std::abs(cddx) < 1e-10);
    const double ydd = cddx - a(0);
    const double want = -p.wn * p.wn * (r.cx - r.cx_target) - 2.0 * p.zeta * p.wn * r.dcx;
    CHECK(ydd == doctest::Approx(want).epsilon(1e-9).scale(1.0));
    CHECK((a.tail<3>() - r.ddq).norm() < 1e-9 * (1.0 + a.norm()));
    CHECK(r.cx == doctest::Approx(cx_of(q)).epsilon(1e-12));
    CHECK(r.H_c == doctest::Approx(Hc_of(q, v)).epsilon(1e-12));
    // eq. (1) vanishes at the (unclamped) zero-momentum target
    const Eigen::Vector2d c = robot.com(q) - q.head<2>();
    const Eigen::Vector2d vc = robot.com_velocity(q, v);
    if (std::abs(r.cx_target) < p.cx_limit)
      CHECK(std::abs(r.H_c + m * (r.cx_target * r.vy_td - c(1) * vc(0))) < 1e-12);
  }
}

TEST_CASE("flight foot placement: closed-loop free flight conserves H_c and settles cx on cx*") {
  laws::FlightFootPlacementParams p;
  p.wn = 25.0;
  const Law law{robot, p};
  Vec5 q, v;
  q << 0.0, 0.3, 0.44, -0.005, -0.3;  // a hop's early flight: spring ringing, torso turning
  v << 0.02, 2.5, -0.1, 0.3, 0.7;
  const double h = 1e-4;
  const auto f = [&](const Vec5& qq, const Vec5& vv, Vec5& dq, Vec5& dv) {
    dq = vv;
    dv = robot.forward_dynamics(qq, vv, solve(law, qq, vv).tau3, Eigen::Vector2d::Zero());
  };
  const double Hc0 = Hc_of(q, v);
  const double target0 = solve(law, q, v).cx_target;
  const double e0 = std::abs(cx_of(q) - target0);
  double worst_fd = 0.0, worst_H = 0.0, target_rate = 0.0, target_prev = target0;
  for (int k = 0; k < 3000; ++k) {  // 0.3 s
    Vec5 k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
    f(q, v, k1q, k1v);
    f(q + 0.5 * h * k1q, v + 0.5 * h * k1v, k2q, k2v);
    f(q + 0.5 * h * k2q, v + 0.5 * h * k2v, k3q, k3v);
    f(q + h * k3q, v + h * k3v, k4q, k4v);
    const Vec5 qn = q + h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    const Vec5 vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // central difference of cx against the law's cx' at the midpoint (second order)
    const double fd = (cx_of(qn) - cx_of(q)) / h;
    const Vec5 qm = 0.5 * (q + qn), vm = 0.5 * (v + vn);
    worst_fd = std::max(worst_fd, std::abs(fd - solve(law, qm, vm).dcx));
    q = qn;
    v = vn;
    worst_H = std::max(worst_H, std::abs(Hc_of(q, v) - Hc0));
    const double tg = solve(law, q, v).cx_target;  // drifts with cy (the spring rings, the shape moves)
    if (k >= 1500) target_rate = std::max(target_rate, std::abs(tg - target_prev) / h);
    target_prev = tg;
  }
  MESSAGE("cx' residual " << worst_fd << " m/s, H_c drift " << worst_H << " N m s, target rate " << target_rate
                           << " m/s");
  CHECK(worst_fd < 1e-4);
  CHECK(worst_H < 1e-9);
  const auto r = solve(law, q, v);
  // double pole at -25 rad/s: after 0.3 s the start error is down to (1 + 7.5) e^-7.5 < 5e-3 of
  // itself; a target moving at rate r leaves the ramp lag 2 zeta r / wn (cx* is taken constant)
  const double lag = 2.0 * p.zeta * target_rate / p.wn;
  CHECK(std::abs(r.cx - r.cx_target) < 5e-3 * e0 + lag);
}

TEST_CASE("flight foot placement: the CoM-over-foot target is zero; faults and parameters") {
  laws::FlightFootPlacementParams p;
  p.target = laws::FlightFootPlacementParams::Target::com_over_foot;
  const Law law{robot, p};
  Vec5 q, v;
  q << 0.0, 0.2, 0.4, 0.0, -0.4;
  v << 0.1, -1.0, 0.3, 0.0, 0.2;
  CHECK(solve(law, q, v).cx_target == 0.0);
  const auto bad = law.solve(Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector4d::Zero(), 0.0);
  CHECK(bad.fault == Fault::nonfinite_input);
  CHECK(bad.tau3 == 0.0);
  laws::FlightFootPlacementParams w;
  w.wn = -1.0;
  try {
    const Law x{robot, w};
    FAIL("accepted wn = -1");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("wn = -1") != std::string::npos);
  }
}

TEST_CASE("flight foot placement: the stance-effort target solves the Lyapunov equation and minimises J") {
  laws::FlightFootPlacementParams p;
  p.target = laws::FlightFootPlacementParams::Target::stance_effort;
  // the HOSM robot's stance plant at qa = 0 (absolute): Y1, Y2 and Tc of docs/modeling.md
  const double Tc = 0.20556, Y2 = -0.02, Y1 = -Y2 / (Tc * Tc);
  const auto k = laws::balance_gains(laws::characteristic_coefficients(-20.0, -20.0, -20.0, -1.0 / Tc), Y1, Y2);
  p.Y1 = Y1, p.Y2 = Y2, p.kdd = k.kdd, p.kd = k.kd, p.kL = k.kL, p.kq = k.kq;
  p.cx_limit = 1.0;
  const Law law{robot, p};
  const Eigen::Matrix4d& P = law.effort_gramian();
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0, 0, 0, 1, 0, k.kL, k.kd, k.kdd, k.kq, Y1, 0, Y2, 0;
  const Eigen::Vector4d kv(k.kL, k.kd, k.kdd, k.kq);
  const Eigen::Matrix4d R = A.transpose() * P + P * A + kv * kv.transpose();
  CHECK(R.cwiseAbs().maxCoeff() < 1e-9 * (kv * kv.transpose()).cwiseAbs().maxCoeff());
  // J = x0^T P x0 against a direct integration of (L''')^2 along the closed loop (RK4)
  const Eigen::Vector4d x0(0.02, -0.1, 0.3, 0.2);
  Eigen::Vector4d x = x0;
  double J = 0.0;
  const double h = 1e-4;
  for (int i = 0; i < 200000; ++i) {  // 20 s, >> 4 Tc
    const auto f = [&](const Eigen::Vector4d& y) { return Eigen::Vector4d(A * y); };
    const auto g = [&](const Eigen::Vector4d& y) { return std::pow(kv.dot(y), 2); };
    const Eigen::Vector4d a1 = f(x), a2 = f(x + 0.5 * h * a1), a3 = f(x + 0.5 * h * a2), a4 = f(x + h * a3);
    J += h / 6 * (g(x) + 2 * g(x + 0.5 * h * a1) + 2 * g(x + 0.5 * h * a2) + g(x + h * a3));
    x += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  }
  CHECK(J == doctest::Approx(x0.dot(P * x0)).epsilon(1e-5));
  // cx* minimises J over the touchdown offset: x0(cx) = a + b cx (laws/balance/flight_foot_placement.hpp)
  Vec5 q, v;
  q << 0.0, 0.2, 0.4, 0.0, -0.3;
  v << 0.05, -1.5, -0.2, 0.0, 0.6;
  const auto r = solve(law, q, v);
  const double m = robot.total_mass(), gg = robot.params().g;
  const Eigen::Vector2d c = robot.com(q) - q.head<2>();
  const Eigen::Vector2d vc = robot.com_velocity(q, v);
  const double t_td = (vc(1) + std::sqrt(vc(1) * vc(1) + 2 * gg * q(1))) / gg;
  const Eigen::Vector4d a(r.H_c - m * c(1) * vc(0), 0.0, -m * gg * vc(0), q(2) + q(4) + (v(2) + v(4)) * t_td);
  const Eigen::Vector4d b(m * r.vy_td, -m * gg, 0.0, 0.0);
  const auto Jof = [&](double cx) { const Eigen::Vector4d y = a + b * cx; return y.dot(P * y); };
  CHECK(Jof(r.cx_target) < Jof(r.cx_target + 1e-3));
  CHECK(Jof(r.cx_target) < Jof(r.cx_target - 1e-3));
}
