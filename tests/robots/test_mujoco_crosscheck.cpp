// Cross-check of SpringyDip's H and C against MuJoCo 2.2.2 (label crosscheck).
//
// The MJCF model (tests/support/springy_dip_mjcf.hpp, shared with bench/) is the same robot
// planar in MuJoCo's x-z plane, with no contact, armature, damping or springs, so
// mj_fullM(qM) = H and qfrc_bias = C (velocity products + gravity).
#include <doctest/doctest.h>

#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "sdip_reference.hpp"
#include <monopod_support/springy_dip_mjcf.hpp>

using monopod::robots::SpringyDip;
using namespace sdip_test;

namespace {

std::string mjcf(const Params& p) { return monopod::testing::springy_dip_mjcf(p); }

using monopod::testing::MjDeleter;

std::unique_ptr<mjModel, MjDeleter> load(const std::string& xml) {
  std::string err;
  auto m = monopod::testing::load_mjcf(xml, err);
  INFO("MuJoCo: " << err);
  REQUIRE(m != nullptr);
  REQUIRE(m->nv == 5);
  return m;
}

struct Worst {
  double H = 0, C = 0, H0 = 0, C0 = 0;
};

void compare(const SpringyDip<double>& robot, const mjModel* m, mjData* d, const State& s,
             Worst& w) {
  for (int i = 0; i < 5; ++i) {
    d->qpos[i] = s.q(i);
    d->qvel[i] = s.dq(i);
  }
  mj_forward(m, d);
  Eigen::Matrix<double, 5, 5, Eigen::RowMajor> Hmj;
  mj_fullM(m, Hmj.data(), d->qM);
  const Vec5 Cmj = Eigen::Map<const Vec5>(d->qfrc_bias);
  const double dH = rel_diff(robot.mass_matrix(s.q), Hmj);
  const double dC = rel_diff(robot.bias(s.q, s.dq), Cmj);
  CHECK(dH <= 1e-12);
  CHECK(dC <= 1e-12);
  w.H = std::max(w.H, dH);
  w.C = std::max(w.C, dC);

  // Fixed base with joint 0: the same model with the foot at rest, rows (x, q1, q2, q3).
  d->qvel[0] = d->qvel[1] = 0;
  mj_forward(m, d);
  mj_fullM(m, Hmj.data(), d->qM);
  const auto fd = robot.fixed_dynamics(s.q.tail<3>(), s.dq.tail<3>());
  const int keep[4] = {0, 2, 3, 4};
  Eigen::Matrix4d H0;
  Eigen::Vector4d C0;
  for (int i = 0; i < 4; ++i) {
    C0(i) = d->qfrc_bias[keep[i]];
    for (int j = 0; j < 4; ++j) H0(i, j) = Hmj(keep[i], keep[j]);
  }
  const double dH0 = rel_diff(fd.H, H0);
  const double dC0 = rel_diff(fd.C, C0);
  CHECK(dH0 <= 1e-12);
  CHECK(dC0 <= 1e-12);
  w.H0 = std::max(w.H0, dH0);
  w.C0 = std::max(w.C0, dC0);
}

}  // namespace

TEST_CASE("H and C match MuJoCo 2.2.2: ICRA preset, 1000 random states") {
  const Params p = monopod::robots::presets::icra2021();
  const SpringyDip<double> robot(p);
  const auto m = load(mjcf(p));
  std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
  std::mt19937 rng(1);
  Worst w;
  for (int k = 0; k < 1000; ++k) compare(robot, m.get(), d.get(), random_state(rng), w);
  MESSAGE("worst rel. diff vs MuJoCo (ICRA): H " << w.H << ", C " << w.C << ", H0 " << w.H0
                                                 << ", C0 " << w.C0);
}

TEST_CASE("H and C match MuJoCo 2.2.2: 1000 random parameter sets, each at a random state") {
  std::mt19937 rng(2);
  const Params bases[] = {monopod::robots::presets::icra2021(),
                          monopod::robots::presets::hosm()};
  Worst w;
  for (int k = 0; k < 1000; ++k) {
    const Params p = random_params(rng, bases[k % 2]);
    const SpringyDip<double> robot(p);
    const auto m = load(mjcf(p));
    std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
    compare(robot, m.get(), d.get(), random_state(rng), w);
  }
  MESSAGE("worst rel. diff vs MuJoCo (random parameters): H " << w.H << ", C " << w.C
                                                              << ", H0 " << w.H0 << ", C0 "
                                                              << w.C0);
}

// The comparison must be able to fail: a 1e-9 change of one parameter is detected.
TEST_CASE("the MuJoCo comparison detects a 1e-9 relative parameter change") {
  Params p = monopod::robots::presets::icra2021();
  const auto m = load(mjcf(p));
  std::unique_ptr<mjData, MjDeleter> d(mj_makeData(m.get()));
  p.c3 *= 1 + 1e-9;
  const SpringyDip<double> robot(p);
  std::mt19937 rng(3);
  const State s = random_state(rng);
  for (int i = 0; i < 5; ++i) {
    d->qpos[i] = s.q(i);
    d->qvel[i] = s.dq(i);
  }
  mj_forward(m.get(), d.get());
  Eigen::Matrix<double, 5, 5, Eigen::RowMajor> Hmj;
  mj_fullM(m.get(), Hmj.data(), d->qM);
  CHECK(rel_diff(robot.mass_matrix(s.q), Hmj) > 1e-12);
}
