// TakeoffSpinNull (laws/balance/takeoff_spin_null.hpp) against the robot's pinned-foot dynamics:
//   - eq. (4): the spring force it infers from the ground force is the spring force that
//     produced that ground force (pinned foot, any hip torque);
//   - its torque, applied on the pinned robot with that spring force, realises the commanded
//     horizontal ground force and H_c' = cy fx - cx fy = -k H_c (the design equation), with H_c
//     checked body by body from the geometry; the friction clamp holds |fx| <= mu fy;
//   - bad parameters are refused by name, bad inputs give a fault and zero torque.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <string>

#include <monopod/laws/balance/takeoff_spin_null.hpp>
#include <monopod/robots/dip/presets.hpp>

using namespace monopod;

namespace {
using Law = laws::TakeoffSpinNull<>;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec3 = Eigen::Vector3d;
const robots::SpringyDip<double> robot{robots::presets::hosm()};

// The pinned-foot robot (foot at the origin, at rest) with hip torque tau3 and spring force
// tau_s: rows q1, q2, q3 of H v' + C = (fx, fy, 0, tau_s, tau3) give the joint accelerations,
// rows x, y then the ground force.
struct Pinned {
  Vec3 acc;
  Eigen::Vector2d f;
};
Pinned pinned(const Vec3& q, const Vec3& dq, double tau3, double tau_s) {
  Vec5 q5, v5;
  q5 << 0, 0, q;
  v5 << 0, 0, dq;
  const Eigen::Matrix<double, 5, 5> H = robot.mass_matrix(q5);
  const Vec5 C = robot.bias(q5, v5);
  const Eigen::Matrix3d J = H.bottomRightCorner<3, 3>();
  const Vec3 rhs(-C(2), tau_s - C(3), tau3 - C(4));
  Pinned p;
  p.acc = J.ldlt().solve(rhs);
  p.f = H.block<2, 3>(0, 2) * p.acc + C.head<2>();
  return p;
}
// H_c body by body from the geometry (not from H): sum m_i (r_i - c) x (r_i' - c') + I_i w_i.
double Hc_of(const Vec3& qj, const Vec3& dq) {
  const auto& P = robot.params();
  using V2 = Eigen::Vector2d;
  const auto cross = [](const V2& a, const V2& b) { return a(0) * b(1) - a(1) * b(0); };
  const double q1 = qj(0), q2 = qj(1), qa = qj(0) + qj(2);
  const V2 e1(-std::sin(q1), std::cos(q1)), n1(-std::cos(q1), -std::sin(q1));
  const V2 e3(std::cos(qa), std::sin(qa)), n3(-std::sin(qa), std::cos(qa));
  const double w1 = dq(0), w3 = dq(0) + dq(2);
  const V2 r[3] = {P.c1 * e1, (P.l1 + q2 + P.c2) * e1, (P.l1 + P.l2 + q2) * e1 + P.c3 * e3};
  const V2 dr[3] = {P.c1 * w1 * n1, dq(1) * e1 + (P.l1 + q2 + P.c2) * w1 * n1,
                    dq(1) * e1 + (P.l1 + P.l2 + q2) * w1 * n1 + P.c3 * w3 * n3};
  const double ms[3] = {P.m1, P.m2, P.m3}, m = P.m1 + P.m2 + P.m3;
  const V2 c = (ms[0] * r[0] + ms[1] * r[1] + ms[2] * r[2]) / m;
  const V2 dc = (ms[0] * dr[0] + ms[1] * dr[1] + ms[2] * dr[2]) / m;
  double H = (P.I1 + P.I2) * w1 + P.I3 * w3;
  for (int i = 0; i < 3; ++i) H += ms[i] * cross(r[i] - c, dr[i] - dc);
  return H;
}
struct Sample {
  Vec3 q, dq;
  double tau3, tau_s;
};
Sample sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Sample s;
  s.q = Vec3(0.45 + 0.15 * u(rng), -0.1 + 0.05 * u(rng), -0.5 + 0.2 * u(rng));
  s.dq = Vec3(2.0 * u(rng), 2.0 * u(rng), 2.0 * u(rng));
  s.tau3 = 10.0 * u(rng);
  s.tau_s = 200.0 + 100.0 * u(rng);  // a compressed spring: the foot loaded
  return s;
}
}  // namespace

TEST_CASE("take-off law: eq. (4) gives back the spring force behind the ground force") {
  const Law law{robot, {}};
  std::mt19937 rng(7);
  for (int k = 0; k < 50; ++k) {
    const Sample s = sample(rng);
    const Pinned p = pinned(s.q, s.dq, s.tau3, s.tau_s);
    const auto r = law.solve(s.q, s.dq, Eigen::Vector4d::Zero(), p.f);
    REQUIRE(r.fault == Fault::none);
    CHECK(r.tau_s == doctest::Approx(s.tau_s).epsilon(1e-9));
  }
}

TEST_CASE("take-off law: the torque realises fx* and H_c' = -k H_c on the pinned robot") {
  int unclamped = 0, clamped = 0;
  for (const double mu : {1.0, 0.01}) {  // a ground with friction, and one on which the clamp acts
    laws::TakeoffSpinNullParams prm;
    prm.rate = 40.0;
    prm.mu = mu;
    const Law law{robot, prm};
    std::mt19937 rng(11);
    for (int k = 0; k < 100; ++k) {
      Sample s = sample(rng);
      s.dq *= 0.2;
      const Pinned sensed = pinned(s.q, s.dq, s.tau3, s.tau_s);  // the force the sensor reads now
      if (!(sensed.f(1) > 20.0)) continue;
      const auto r = law.solve(s.q, s.dq, Eigen::Vector4d::Zero(), sensed.f);
      REQUIRE(r.fault == Fault::none);
      CHECK(r.H_c == doctest::Approx(Hc_of(s.q, s.dq)).epsilon(1e-9));
      // the robot under the law's torque, with the spring force of (4)
      const Pinned next = pinned(s.q, s.dq, r.tau3, r.tau_s);
      CHECK(next.f(0) == doctest::Approx(r.fx).epsilon(1e-8).scale(1e-6));
      CHECK(std::abs(r.fx) <= prm.mu * sensed.f(1) * (1 + 1e-12));
      const Eigen::Vector2d c = robot.com_fixed(s.q);
      // fx* is built with the sensed fy; the design equation holds with that fy
      const double dHc = c(1) * r.fx - c(0) * sensed.f(1);
      const double fx_free = (c(0) * sensed.f(1) - prm.rate * r.H_c) / c(1);
      if (std::abs(fx_free) < prm.mu * sensed.f(1)) {
        ++unclamped;
        CHECK(dHc == doctest::Approx(-prm.rate * r.H_c).epsilon(1e-8).scale(1e-6));
      } else {
        ++clamped;
        CHECK(std::abs(r.fx) == doctest::Approx(prm.mu * sensed.f(1)).epsilon(1e-12));
      }
    }
  }
  MESSAGE("unclamped " << unclamped << ", clamped " << clamped);
  CHECK(unclamped > 20);
  CHECK(clamped > 20);
}

TEST_CASE("take-off law: bad parameters and inputs") {
  laws::TakeoffSpinNullParams p;
  p.rate = 0.0;
  try {
    Law{robot, p};
    FAIL("rate = 0 accepted");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("rate = 0") != std::string::npos);
  }
  p = {};
  p.mu = -1.0;
  CHECK_THROWS_AS(Law(robot, p), std::invalid_argument);
  const Law law{robot, {}};
  const auto r = law.solve(Vec3(0.4, NAN, -0.4), Vec3::Zero(), Eigen::Vector4d::Zero(), Eigen::Vector2d(0, 100));
  CHECK(any(r.fault & Fault::nonfinite_input));
  CHECK(r.tau3 == 0.0);
  // no ground force: no horizontal force commanded (the clamp), the torque still finite
  const auto z = law.solve(Vec3(0.45, -0.02, -0.45), Vec3(0.5, 0.0, -0.5), Eigen::Vector4d::Zero(),
                           Eigen::Vector2d(0.0, 0.0));
  CHECK(z.fx == 0.0);
  CHECK(std::isfinite(z.tau3));
}
