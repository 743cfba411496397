// RigidDip is SpringyDip with joint 2's row and column deleted; parameter validation,
// --set names and presets.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>

#include "sdip_reference.hpp"

using monopod::robots::RigidDip;
using monopod::robots::SpringyDip;
using namespace sdip_test;

TEST_CASE("rigid dynamics = springy dynamics with joint 2 deleted at the locked q2") {
  std::mt19937 rng(7);
  for (int k = 0; k < 100; ++k) {
    const Params p = random_params(rng, monopod::robots::presets::icra2021());
    const double q2 = -0.01 * (k % 5);
    const SpringyDip<double> s(p);
    const RigidDip<double> r(s, q2);
    const State st = random_state(rng);
    Eigen::Vector4d q, dq;
    q << st.q(0), st.q(1), st.q(2), st.q(4);
    dq << st.dq(0), st.dq(1), st.dq(2), st.dq(4);
    Vec5 q5 = st.q, dq5 = st.dq;
    q5(3) = q2;
    dq5(3) = 0;
    const Mat5 H5 = s.mass_matrix(q5);
    const Vec5 C5 = s.bias(q5, dq5);
    const Eigen::Matrix4d H4 = r.mass_matrix(q);
    const Eigen::Vector4d C4 = r.bias(q, dq);
    const int keep[4] = {0, 1, 2, 4};
    for (int i = 0; i < 4; ++i) {
      CHECK(C4(i) == C5(keep[i]));
      for (int j = 0; j < 4; ++j) CHECK(H4(i, j) == H5(keep[i], keep[j]));
    }
    // fixed base and joint 0
    const Eigen::Vector2d qf(q(2), q(3)), dqf(dq(2), dq(3));
    const auto fd4 = s.fixed_dynamics(Vec3(q(2), q2, q(3)), Vec3(dq(2), 0, dq(3)));
    const auto fd3 = r.fixed_dynamics(qf, dqf);
    const int keepf[3] = {0, 1, 3};
    for (int i = 0; i < 3; ++i) {
      CHECK(fd3.C(i) == fd4.C(keepf[i]));
      for (int j = 0; j < 3; ++j) CHECK(fd3.H(i, j) == fd4.H(keepf[i], keepf[j]));
    }
    const Eigen::Matrix2d Hf = r.mass_matrix_fixed(qf);
    CHECK(Hf(0, 0) == fd4.H(1, 1));
    CHECK(Hf(0, 1) == fd4.H(1, 3));
    CHECK(Hf(1, 1) == fd4.H(3, 3));
    CHECK(r.bias_fixed(qf, dqf)(1) == fd4.C(3));
    // forward dynamics solves the reduced equation; ddq2 = 0 is then consistent with
    // the springy equation only with the lock's constraint force on row 2 (not checked).
    const Eigen::Vector2d f(3.0, 40.0);
    const Eigen::Vector4d ddq = r.forward_dynamics(q, dq, 1.5, f);
    Eigen::Vector4d tau;
    tau << f, 0, 1.5;
    CHECK((H4 * ddq + C4 - tau).norm() < 1e-10 * (1 + tau.norm()));
    CHECK(r.angular_momentum_about_foot(q, dq) ==
          doctest::Approx(s.angular_momentum_about_foot(q5, dq5)));
    CHECK((r.com(q) - s.com(q5)).norm() == 0.0);
  }
}

TEST_CASE("bad parameter values throw, naming the value") {
  auto p = monopod::robots::presets::icra2021();
  p.m1 = -1;
  CHECK_THROWS_WITH_AS(SpringyDip<double>{p}, "m1 = -1 (kg), should be > 0",
                       std::invalid_argument);
  p = monopod::robots::presets::icra2021();
  p.I3 = 0;
  CHECK_THROWS_WITH_AS(SpringyDip<double>{p}, "I3 = 0 (kg m^2), should be > 0",
                       std::invalid_argument);
  p = monopod::robots::presets::icra2021();
  p.K = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(SpringyDip<double>{p}, std::invalid_argument);
  p = monopod::robots::presets::icra2021();
  p.D = -0.5;
  CHECK_THROWS_WITH_AS(SpringyDip<double>{p}, "D = -0.5 (N s/m), should be >= 0",
                       std::invalid_argument);
  p = monopod::robots::presets::icra2021();
  p.c2 = 0.4;
  CHECK_THROWS_WITH_AS(SpringyDip<double>{p}, "c2 = 0.4 (m), should be in [0, l2 = 0.3]",
                       std::invalid_argument);
  p = monopod::robots::presets::icra2021();
  p.D = 0;  // an undamped spring is legal
  CHECK_NOTHROW(SpringyDip<double>{p});
  p = monopod::robots::presets::icra2021();
  p.g = -9.81;  // g is a positive magnitude; gravity points to -y
  CHECK_THROWS_WITH_AS((RigidDip<double>{p, 0.0}), "g = -9.81 (m/s^2), should be > 0",
                       std::invalid_argument);
}

TEST_CASE("params::set by symbol; unknown names are rejected with the accepted list") {
  namespace params = monopod::params;
  auto p = monopod::robots::presets::icra2021();
  params::set(p, "K", "1234.5");
  CHECK(p.K == 1234.5);
  params::set(p, "I2", "0.02");
  CHECK(p.I2 == 0.02);
  CHECK(params::get(p, "I2") == "0.02");
  try {
    params::set(p, "k", "1");  // symbols are case-sensitive: "K"
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    CHECK(msg.find("'k'") != std::string::npos);
    CHECK(msg.find("m1, m2, m3, l1, l2, l3, c1, c2, c3, I1, I2, I3, K, D, g") != std::string::npos);
  }
}

TEST_CASE("presets") {
  using namespace monopod::robots::presets;
  const auto a = icra2021();
  CHECK(a.m3 == 2.0);
  CHECK(a.c3 == 0.33);
  CHECK(a.I1 == 0.0027);
  CHECK(a.K == 2000.0);
  CHECK(a.D == 15.0);
  const auto h = hosm();
  CHECK(h.m2 == 0.5);
  CHECK(h.I3 == doctest::Approx(2.0 * 0.25 / 12));
  CHECK(h.c2 == 0.15);
  CHECK(h.D == 16.0);
  const auto f = hosm_failed();
  CHECK(f.K == 1000.0);
  CHECK(f.D == 8.0);
  CHECK(by_name("hosm-failed").K == 1000.0);
  CHECK(by_name("icra2021").l3 == 0.5);
  CHECK_THROWS_WITH_AS((void)by_name("icra"), "unknown preset 'icra', accepted: icra2021, hosm, hosm-failed",
                       std::invalid_argument);
  for (auto n : names) CHECK_NOTHROW(SpringyDip<double>{by_name(n)});
}

TEST_CASE("float instantiation agrees with double") {
  const SpringyDip<double> d(monopod::robots::presets::icra2021());
  const SpringyDip<float> f(monopod::robots::presets::icra2021<float>());
  Vec5 q, dq;
  q << 0.1, 0.0, 0.5, -0.01, -0.3;
  dq << 0.2, -1.0, 1.5, 0.3, -2.0;
  const Eigen::Matrix<float, 5, 1> qf = q.cast<float>(), dqf = dq.cast<float>();
  CHECK(rel_diff(f.mass_matrix(qf).cast<double>(), d.mass_matrix(q)) < 1e-5);
  CHECK(rel_diff(f.bias(qf, dqf).cast<double>(), d.bias(q, dq)) < 1e-5);
}
