// Cross-check of SpringyDip's H and C against MuJoCo 2.2.2 (label crosscheck).
//
// The MJCF model is the same robot planar in MuJoCo's x-z plane: our y is MuJoCo's z,
// gravity -z. Joints in MuJoCo's dof order = ours: slide x, slide z (the foot point), hinge
// q1 about (0, -1, 0) (counter-clockwise seen with x right, z up), slide q2 along the leg,
// hinge q3 about (0, -1, 0). Inertias are diagonal with I_i on the hinge axis (y); the two
// off-plane values never enter planar motion, but MuJoCo requires A + B >= C, so they are
// set to I_i as well (a "small positive" value would be rejected). No contact, armature,
// damping or springs, so mj_fullM(qM) = H and qfrc_bias = C (velocity products + gravity).
#include <doctest/doctest.h>

#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <monopod/robots/presets.hpp>
#include <monopod/robots/springy_dip.hpp>

#include "sdip_reference.hpp"

using monopod::robots::SpringyDip;
using namespace sdip_test;

namespace {

std::string mjcf(const Params& p) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, R"(<mujoco model="sdip">
  <option gravity="0 0 %.17g" integrator="Euler"><flag contact="disable"/></option>
  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 0 1"/>
      <joint name="q1" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      <body name="link2" pos="0 0 %.17g">
        <joint name="q2" type="slide" axis="0 0 1"/>
        <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
        <body name="link3" pos="0 0 %.17g">
          <joint name="q3" type="hinge" axis="0 -1 0"/>
          <inertial pos="%.17g 0 0" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
)",
                -p.g, p.c1, p.m1, p.I1, p.I1, p.I1, p.l1, p.c2, p.m2, p.I2, p.I2, p.I2, p.l2,
                p.c3, p.m3, p.I3, p.I3, p.I3);
  return buf;
}

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};

// Loads an MJCF string through a virtual file system (no temp files).
std::unique_ptr<mjModel, MjDeleter> load(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  REQUIRE(mj_makeEmptyFileVFS(vfs.get(), "sdip.xml", static_cast<int>(xml.size())) == 0);
  const int i = mj_findFileVFS(vfs.get(), "sdip.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML("sdip.xml", vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  INFO("MuJoCo: " << err);
  REQUIRE(m != nullptr);
  REQUIRE(m->nv == 5);
  return std::unique_ptr<mjModel, MjDeleter>(m);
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
