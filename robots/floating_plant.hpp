// FloatingPlant<Robot>: the name under which the DIP family's floating plant has always been
// used; it is the generic ContactPlant (robots/contact_plant.hpp) over the robot's model.
//
// For SpringyDip (q = (x, y, q1, q2, q3), n = 3 joints) and RigidDip (q = (x, y, q1, q3),
// n = 2), state x = (q, dq, w), size 2 nq + 1, w the foot's tangential contact deformation [m];
//   H(q) dq' + C(q, dq) = (fx, fy, 0, tau_s, tau3)   (springy-leg-balance eq. 3 with the foot
//   freed; the spring row only for SpringyDip), w' from the contact law.
// Ports (no direct feedthrough):
//   in   sig::tau3          N m    hip torque
//   out  sig::q<n>          rad, m the joint sensors (q1, q2, q3) springy, (q1, q3) rigid;
//                                  q1 is absolute (an IMU)
//        sig::dq<n>         rad/s, m/s
//        sig::foot          m, m/s foot (x, y, dx, dy)
//        sig::foot_force    N      ground force on the foot (fx, fy); zero in flight
// `robots::FloatingPlant plant{robot, ground}` deduces the robot type (C++20 alias CTAD).
#pragma once

#include <monopod/robots/contact_plant.hpp>
#include <monopod/robots/rigid_dip.hpp>
#include <monopod/robots/springy_dip.hpp>

namespace monopod::robots {

template <class Robot>
using FloatingPlant = ContactPlant<Robot>;

}  // namespace monopod::robots
