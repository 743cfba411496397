// FloatingPlant<Robot>: a springy (or rigid) double inverted pendulum with a free foot on
// compliant ground, as a plant block for the closed-loop runner.
//
// State x = (q, dq, u), size 2n + 1, with q = (x, y, q1, q2, q3) for SpringyDip (n = 5)
// or (x, y, q1, q3) for RigidDip (n = 4); (x, y) is the foot point and u the tangential
// deformation of the contact (m), see integrators/compliant_contact.hpp.
//   q' = dq,  H(q) dq' + C(q, dq) = (fx, fy, 0, tau_s, tau3)   (springy-leg-balance eq. 3
//   with the foot freed; the spring row only for SpringyDip),  u' from the contact law.
// Ports (no direct feedthrough: the contact force depends on the state only):
//   in   sig::tau3          N m   hip torque
//   out  sig::q<n>          rad,m the joint sensors: (q1, q2, q3) springy (n = 3),
//                                 (q1, q3) rigid (n = 2); q1 is absolute (an IMU)
//        sig::dq<n>         rad/s, m/s
//        sig::foot<4>       m, m/s foot (x, y, dx, dy)
//        sig::foot_force<2> N     ground force on the foot (fx, fy); zero in flight
#pragma once

#include <type_traits>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/integrators/compliant_contact.hpp>
#include <monopod/robots/rigid_dip.hpp>
#include <monopod/robots/springy_dip.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(foot, "m, m/s", "foot point position and velocity (x, y, dx, dy)");
}
namespace sig {
using foot = signal<tag::foot, 4>;
}
}  // namespace monopod

namespace monopod::robots {

template <class Robot>
class FloatingPlant {
 public:
  using scalar = typename Robot::Scalar;
  using S = scalar;
  static constexpr int dofs = Robot::floating_dofs;
  static constexpr int state_size = 2 * dofs + 1;
  static constexpr bool is_springy = dofs == 5;
  using inputs = signals<sig::tau3>;
  static constexpr int joints_size = Robot::fixed_dofs;
  using outputs = signals<sig::q<joints_size>, sig::dq<joints_size>, sig::foot, sig::foot_force>;
  using vector = Eigen::Matrix<S, state_size, 1>;
  using qvector = Eigen::Matrix<S, dofs, 1>;

  FloatingPlant(Robot robot, contact::Compliant ground) : robot_{std::move(robot)}, ground_{ground} {}

  const Robot& robot() const noexcept { return robot_; }
  const contact::Compliant& ground() const noexcept { return ground_; }

  // Packs a state from floating-base q, dq and the contact deformation u.
  static vector pack(const qvector& q, const qvector& dq, S u = S(0)) {
    vector x;
    x << q, dq, u;
    return x;
  }
  static auto positions(const vector& x) { return x.template head<dofs>(); }
  static auto velocities(const vector& x) { return x.template segment<dofs>(dofs); }

  contact::ContactForce<S> contact_force(const vector& x) const {
    return ground_.force(x(1), x(dofs), x(dofs + 1), x(2 * dofs));
  }

  template <class In>
  void derivative(S, const vector& x, const In& in, vector& dx) const {
    const qvector q = positions(x);
    const qvector dq = velocities(x);
    const auto f = contact_force(x);
    dx.template head<dofs>() = dq;
    dx.template segment<dofs>(dofs) =
        robot_.forward_dynamics(q, dq, S(get<sig::tau3>(in)), Eigen::Matrix<S, 2, 1>(f.fx, f.fy));
    dx(2 * dofs) = f.du;
  }

  template <class Out>
  void output(S, const vector& x, Out& y) const {
    get<sig::q<joints_size>>(y) = joints(positions(x));
    get<sig::dq<joints_size>>(y) = joint_rates(velocities(x));
    get<sig::foot>(y) << x(0), x(1), x(dofs), x(dofs + 1);
    const auto f = contact_force(x);
    get<sig::foot_force>(y) << f.fx, f.fy;
  }

  // The joint coordinates of a floating-base vector: (q1, q2, q3), or (q1, q3) rigid.
  Eigen::Matrix<S, joints_size, 1> joints(const qvector& q) const { return q.template tail<joints_size>(); }
  Eigen::Matrix<S, joints_size, 1> joint_rates(const qvector& dq) const { return dq.template tail<joints_size>(); }

  // Total mechanical energy (kinetic + gravity + leg spring), J; the contact's elastic
  // energy is not included.
  S energy(const vector& x) const {
    const qvector q = positions(x), dq = velocities(x);
    return robot_.kinetic_energy(q, dq) + robot_.potential_energy(q);
  }

 private:
  Robot robot_;
  contact::Compliant ground_;
};

template <class S>
FloatingPlant(SpringyDip<S>, contact::Compliant) -> FloatingPlant<SpringyDip<S>>;
template <class S>
FloatingPlant(RigidDip<S>, contact::Compliant) -> FloatingPlant<RigidDip<S>>;

}  // namespace monopod::robots
