// The springy double inverted pendulum as an MJCF model for MuJoCo 2.2.2, shared by the
// dynamics cross-check (tests/robots/test_mujoco_crosscheck.cpp) and the speed comparison
// (bench/), so that both measure against one and the same model.
//
// Planar in MuJoCo's x-z plane: our y is MuJoCo's z, gravity -z. Joints in MuJoCo's dof
// order = ours: slide x, slide z (the foot point), hinge q1 about (0, -1, 0)
// (counter-clockwise seen with x right, z up), slide q2 along the leg, hinge q3 about
// (0, -1, 0). Inertias are diagonal with I_i on the hinge axis (y); the two off-plane values
// never enter planar motion, but MuJoCo requires A + B >= C, so they are set to I_i as well
// (a "small positive" value would be rejected). MuJoCo's own contact is always disabled.
//
// With the default options there is no armature, damping, spring or actuator, so
// mj_fullM(qM) = H and qfrc_bias = C (velocity products + gravity). The simulation options
// add what a closed-loop comparison needs:
//   leg_spring      joint 2 gets stiffness K, damping D, springref 0: tau_s = -K q2 - D dq2
//                   in qfrc_passive, as SpringyDip::spring_force;
//   contact_state   one actuator with dyntype "user" and zero gain on joint x: it applies
//                   no force, and its activation act[0] is a state that MuJoCo integrates
//                   with the same scheme as qpos/qvel, with act_dot from mjcb_act_dyn. The
//                   bench keeps the compliant contact's tangential deformation u there.
// Not a hot path: std::string and snprintf are fine here.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::testing {

struct MjcfOptions {
  const char* integrator = "Euler";  // MuJoCo's option/integrator: "Euler" or "RK4"
  double timestep = 0.002;           // [s], MuJoCo's default
  bool leg_spring = false;
  bool contact_state = false;
};

inline std::string springy_dip_mjcf(const robots::SpringyDipParams<double>& p, const MjcfOptions& o = {}) {
  char spring[256] = "";
  if (o.leg_spring)
    std::snprintf(spring, sizeof spring, R"( stiffness="%.17g" damping="%.17g" springref="0")", p.K, p.D);
  const char* actuator = o.contact_state
                             ? "  <actuator>\n    <general name=\"contact_u\" joint=\"x\" dyntype=\"user\" "
                               "gaintype=\"fixed\" gainprm=\"0\" biastype=\"none\" dynprm=\"0\" "
                               "ctrllimited=\"false\" actlimited=\"false\"/>\n  </actuator>\n"
                             : "";
  char buf[8192];
  std::snprintf(buf, sizeof buf, R"(<mujoco model="sdip">
  <option timestep="%.17g" gravity="0 0 %.17g" integrator="%s"><flag contact="disable"/></option>
  <worldbody>
    <body name="link1" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 0 1"/>
      <joint name="q1" type="hinge" axis="0 -1 0"/>
      <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      <body name="link2" pos="0 0 %.17g">
        <joint name="q2" type="slide" axis="0 0 1"%s/>
        <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
        <body name="link3" pos="0 0 %.17g">
          <joint name="q3" type="hinge" axis="0 -1 0"/>
          <inertial pos="%.17g 0 0" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
        </body>
      </body>
    </body>
  </worldbody>
%s</mujoco>
)",
                o.timestep, -p.g, o.integrator, p.c1, p.m1, p.I1, p.I1, p.I1, p.l1, spring, p.c2, p.m2,
                p.I2, p.I2, p.I2, p.l2, p.c3, p.m3, p.I3, p.I3, p.I3, actuator);
  return buf;
}

struct MjDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDeleter>;

// Compiles an MJCF string through a virtual file system (no temp files). Returns null and
// fills `error` when MuJoCo refuses it.
inline MjModelPtr load_mjcf(const std::string& xml, std::string& error) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "sdip.xml", static_cast<int>(xml.size())) != 0) {
    error = "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  const int i = mj_findFileVFS(vfs.get(), "sdip.xml");
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML("sdip.xml", vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  error = err;
  return MjModelPtr(m);
}

}  // namespace monopod::testing
