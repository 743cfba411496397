// FRANK (robots/frank/frank.hpp) as an MJCF model for MuJoCo 2.2.2, for the dynamics cross-check
// (tests/robots/test_frank_mujoco.cpp).
//
// Planar in MuJoCo's x-z plane: our y is MuJoCo's z, gravity -z. Our angles are clockwise
// from the vertical (toward +x): a right-handed rotation about +y takes z to (sin a, 0, cos a),
// so the hinges turn about (0, 1, 0). Bodies and dofs in MuJoCo's order:
//   leg   slide x, slide z (the foot), hinge theta at the foot; CoM d_leg up the leg
//   body  slide L along the leg (from the foot: the hip), then hinge phi - theta at the hip
//         (MuJoCo's hinge is relative to its parent); CoM l1 along the body axis
//   sea   a separate body sliding along x: the SEA's reflected mass me, no gravity along x,
//         no coupling (Frank's me La'^2 / 2)
// so q_mj = T q with q = (x, y, theta, phi, L, La) and q_mj = (x, z, theta, L, phi - theta, La),
// and H = T^T H_mj T, C = T^T C_mj. Inertias: diagonal, all three values J (MuJoCo demands
// A + B >= C; the off-plane values never enter planar motion). No springs, damping, armature,
// actuator or contact: mj_fullM(qM) = H_mj and qfrc_bias = C_mj (velocity products + gravity).
// Not a hot path.
#pragma once

#include <cstdio>
#include <string>

#include <Eigen/Core>

#include <monopod/robots/frank/params.hpp>

namespace monopod::testing {

inline std::string frank_mjcf(const robots::FrankParams& p) {
  char buf[4096];
  std::snprintf(buf, sizeof buf, R"(<mujoco model="frank">
  <option gravity="0 0 %.17g"><flag contact="disable"/></option>
  <worldbody>
    <body name="leg" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 0 1"/>
      <joint name="theta" type="hinge" axis="0 1 0"/>
      <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      <body name="body" pos="0 0 0">
        <joint name="L" type="slide" axis="0 0 1"/>
        <joint name="phi_rel" type="hinge" axis="0 1 0"/>
        <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
      </body>
    </body>
    <body name="sea" pos="0 0 0">
      <joint name="La" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="%.17g" diaginertia="1 1 1"/>
    </body>
  </worldbody>
</mujoco>
)",
                -p.g, p.d_leg, p.ml, p.Jl, p.Jl, p.Jl, p.l1, p.mB, p.JB, p.JB, p.JB, p.me);
  return buf;
}

// T with q_mj = T q (rows: x, z, theta, L, phi - theta, La).
inline Eigen::Matrix<double, 6, 6> frank_mj_map() {
  Eigen::Matrix<double, 6, 6> T = Eigen::Matrix<double, 6, 6>::Zero();
  T(0, 0) = 1;   // x
  T(1, 1) = 1;   // z = y
  T(2, 2) = 1;   // theta
  T(3, 4) = 1;   // L
  T(4, 3) = 1;   // phi - theta
  T(4, 2) = -1;
  T(5, 5) = 1;   // La
  return T;
}

}  // namespace monopod::testing
