// The DIP family's fixed-base model: what the balance law and the torque map read, for
// SpringyDip and RigidDip alike. It belongs to this robot family (the eq. (7) system with the
// fictitious joint 0 exists only for the double inverted pendulum), not to the generic model
// concept of <monopod/robots/model.hpp>.
//
// Both laws work on the eq. (7) system of the ICRA paper over joints (0, 1, 2, 3): joint 0 the
// fictitious x slider at the foot, 1 the foot pivot, 2 the leg spring, 3 the hip. A robot
// model supplies it through its `fixed_dynamics(q, dq)` (SpringyDip: 4x4 over (0,1,2,3),
// q = (q1, q2, q3)), whose cx comes from the same trigonometry as H and C. The rigid-leg
// robot (RigidDip, q = (q1, q3), joint 2 locked, 3x3 over (0, 1, 3)) is padded to the same 4x4 form with
//     H22 = 1, H2j = Hj2 = 0 (j != 2), C2 = 0, q2' = 0, tau_s = 0,
// which leaves every other row unchanged and makes the joint-2 row read q2'' = 0. So one
// law serves both robots: its L, L', L'' lose the q2' terms (q2' = 0) and the torque map's
// 4x4 solve decouples joint 2. Selected by Robot::fixed_dofs (3 springy, 2 rigid).
#pragma once

#include <Eigen/Core>

namespace monopod::robots::dip {

template <class S>
struct FixedModel {
  Eigen::Matrix<S, 4, 4> H;  // eq. (7), joints (0, 1, 2, 3)
  Eigen::Matrix<S, 4, 1> C;  // velocity products and gravity, same order
  Eigen::Matrix<S, 3, 1> q;   // (q1, q2, q3) it was evaluated at, q2 = 0 for the rigid leg
  Eigen::Matrix<S, 3, 1> dq;  // (q1', q2', q3'), q2' = 0 for the rigid leg
  S cx;                      // CoM x relative to the foot [m]
  S q1, q3;
  bool valid;                // false: not evaluated (bad inputs); every number above is 0

  static FixedModel Zero() {
    return FixedModel{Eigen::Matrix<S, 4, 4>::Zero(), Eigen::Matrix<S, 4, 1>::Zero(), Eigen::Matrix<S, 3, 1>::Zero(),
                      Eigen::Matrix<S, 3, 1>::Zero(), S(0), S(0), S(0), false};
  }
};

// (q1, q2, q3) of a DIP-family joint vector, q2 = 0 for the rigid leg (2 joints).
template <class S, class Q>
Eigen::Matrix<S, 3, 1> padded_joints(const Q& q) {
  if constexpr (Q::RowsAtCompileTime == 3) {
    return q;
  } else {
    return {q(0), S(0), q(1)};
  }
}

// Whether model m was evaluated at exactly (q, dq): a shared evaluation is used only then
// (same numbers bit for bit, so the result cannot differ from evaluating anew).
template <class S, class Q>
bool evaluated_at(const FixedModel<S>& m, const Q& q, const Q& dq) {
  return m.valid && m.q == padded_joints<S>(q) && m.dq == padded_joints<S>(dq);
}
template <class S, class Q>
bool evaluated_at(const FixedModel<S>& m, const Q& q) {
  return m.valid && m.q == padded_joints<S>(q);
}

// A member of the DIP family: a robot with the eq. (7) fixed-base form over 3 (springy leg)
// or 2 (rigid leg) joints.
template <class Robot>
concept DipFamily = requires { Robot::fixed_dofs; } && (Robot::fixed_dofs == 3 || Robot::fixed_dofs == 2);

// Writes the model of robot at (q, dq) into m (in place: a bus slot, no copy).
template <class S, class Robot, class Q>
void fixed_model_into(const Robot& robot, const Q& q, const Q& dq, FixedModel<S>& m) {
  static_assert(DipFamily<Robot>,
                "monopod: the balance laws need a DIP-family robot (SpringyDip or RigidDip)");
  if constexpr (Robot::fixed_dofs == 3) {
    if constexpr (requires { robot.fixed_dynamics_into(q, dq, m.H, m.C, m.cx); }) {
      robot.fixed_dynamics_into(q, dq, m.H, m.C, m.cx);  // straight into the bus slot
    } else {
      const auto fd = robot.fixed_dynamics(q, dq);
      m.H = fd.H;
      m.C = fd.C;
      m.cx = fd.cx;
    }
    m.q = q;
    m.dq = dq;
    m.q1 = q(0);
    m.q3 = q(2);
  } else {
    const auto fd = robot.fixed_dynamics(q, dq);  // 3x3 over (0, 1, 3)
    constexpr int map[3] = {0, 1, 3};
    m.H.setZero();
    m.C.setZero();
    for (int i = 0; i < 3; ++i) {
      m.C(map[i]) = fd.C(i);
      for (int j = 0; j < 3; ++j) m.H(map[i], map[j]) = fd.H(i, j);
    }
    m.H(2, 2) = S(1);
    m.q << q(0), S(0), q(1);
    m.dq << dq(0), S(0), dq(1);
    m.cx = fd.cx;
    m.q1 = q(0);
    m.q3 = q(1);
  }
  m.valid = true;
}

template <class S, class Robot, class Q>
FixedModel<S> fixed_model(const Robot& robot, const Q& q, const Q& dq) {
  FixedModel<S> m;
  fixed_model_into<S>(robot, q, dq, m);
  return m;
}

}  // namespace monopod::robots::dip
