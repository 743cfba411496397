// FRANK's H and C against MuJoCo 2.2.2 (label crosscheck), free-floating, in stance (foot at
// rest) and in flight (leg on its stop), at random states and random parameter sets.
// The MJCF (support/monopod_support/frank_mjcf.hpp) is the same robot in MuJoCo's x-z plane;
// its joint coordinates are q_mj = T q, so H = T^T H_mj T and C = T^T C_mj.
#include <doctest/doctest.h>

#include <mujoco/mujoco.h>

#include <random>
#include <string>

#include <monopod/robots/frank/frank.hpp>
#include <monopod_support/frank_mjcf.hpp>
#include <monopod_support/springy_dip_mjcf.hpp>

#include "frank_fixtures.hpp"

using monopod::robots::Frank;
using monopod::robots::FrankParams;
using namespace frank_test;

namespace {
struct Worst {
  double H = 0, C = 0;
};

void check_against_mujoco(const FrankParams& p, std::mt19937& rng, int states, Worst& w) {
  std::string err;
  auto m = monopod::testing::load_mjcf(monopod::testing::frank_mjcf(p), err);
  INFO("MuJoCo: " << err);
  REQUIRE(m != nullptr);
  REQUIRE(m->nv == 6);
  monopod::testing::MjDataPtr d{mj_makeData(m.get())};
  const Frank<double> robot{p};
  const Eigen::Matrix<double, 6, 6> T = monopod::testing::frank_mj_map();
  for (int k = 0; k < states; ++k) {
    State s = random_state(rng, p);
    const int mode = k % 3;  // 0 free, 1 stance (foot at rest), 2 flight (on the stop)
    if (mode == 1) s.v(0) = s.v(1) = 0.0;
    if (mode == 2) {
      s.q(Frank<double>::iL) = p.l0;
      s.v(Frank<double>::iL) = 0.0;
    }
    const Vec6 qmj = T * s.q, vmj = T * s.v;
    for (int i = 0; i < 6; ++i) {
      d->qpos[i] = qmj(i);
      d->qvel[i] = vmj(i);
    }
    mj_forward(m.get(), d.get());
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> Hmj;
    mj_fullM(m.get(), Hmj.data(), d->qM);
    const Vec6 Cmj = Eigen::Map<const Vec6>(d->qfrc_bias);
    const Eigen::Matrix<double, 6, 6> H_ref = T.transpose() * Hmj * T;
    const Vec6 C_ref = T.transpose() * Cmj;
    const double dH = rel_diff(robot.mass_matrix(s.q), H_ref);
    const double dC = rel_diff(robot.bias(s.q, s.v), C_ref);
    CHECK(dH <= 1e-12);
    CHECK(dC <= 1e-12);
    w.H = std::max(w.H, dH);
    w.C = std::max(w.C, dC);
  }
}
}  // namespace

TEST_CASE("Frank: H and C equal MuJoCo's at random states (Table I), free, stance and flight") {
  std::mt19937 rng(2024);
  Worst w;
  check_against_mujoco(FrankParams{}, rng, 1200, w);
  MESSAGE("worst relative difference: H " << w.H << ", C " << w.C);
}

TEST_CASE("Frank: H and C equal MuJoCo's for random parameter sets") {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> f(0.5, 1.5);
  Worst w;
  for (int k = 0; k < 50; ++k) {
    FrankParams p;
    p.mB *= f(rng);
    p.ml *= f(rng);
    p.me *= f(rng);
    p.Jl *= f(rng);
    p.JB *= f(rng);
    p.l0 *= f(rng);
    p.l1 *= f(rng);
    p.d_leg = p.l0 * (f(rng) - 0.45) / 1.05;  // in (0.05, 1] l0
    p.g *= f(rng);
    check_against_mujoco(p, rng, 20, w);
  }
  MESSAGE("worst relative difference over 50 parameter sets: H " << w.H << ", C " << w.C);
}
