// Signal tags of the double-inverted-pendulum family (SpringyDip, RigidDip) and of its
// balance controller (Gamba & Featherstone, ICRA 2021): the quantities of that robot and
// that law, not of every robot, so they live here and not in <monopod/signal.hpp>.
// The names stay in monopod::sig / monopod::tag, so wiring reads get<sig::tau3>(...) as before.
//
//   sig::qa        1  rad        actuated angle the law controls: q3 or q1 + q3
//   sig::qc        1  rad        commanded qa;  sig::qc_rate rad/s, sig::qc_accel rad/s^2
//   sig::q_t       1  rad        the linear theory's qa for the command (laws::LagReference)
//   sig::af        3  rad, rad/s, rad/s^2   acausal-filter output (y, y', y'')
//   sig::u         1  rad        balance-law input after zero insertion
//   sig::tc        1  s          toppling time constant Tc
//   sig::L         3  N m s, N m, N m/s     angular momentum about the foot (L, L', L'')
//   sig::Lddd      1  N m/s^2    L''' commanded by the balance law
//   sig::tau3      1  N m        hip torque (the DIP's single actuator)
//   sig::tau_s     1  N          leg spring force on joint 2 (measured or estimated)
//   sig::spring_hat 2 N/m, N s/m estimated spring stiffness and damping
//   sig::dip_q<n>, sig::dip_dq<n>, sig::dip_tau<n>: the joints' q, dq, tau of the family,
//                  with a name and unit per joint: (q1 [rad], q2 [m], q3 [rad]) springy,
//                  (q1 [rad], q3 [rad]) rigid (joint 2 locked). Same tags as sig::q<n> ...,
//                  so they connect to every port that reads q.
#pragma once

#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(qa, "rad", "actuated-joint angle the balance law controls (q3 or q1+q3)");
MONOPOD_SIGNAL_TAG(qc, "rad", "commanded qa");
MONOPOD_SIGNAL_TAG(qc_rate, "rad/s", "time derivative of the command");
MONOPOD_SIGNAL_TAG(qc_accel, "rad/s^2", "second time derivative of the command");
MONOPOD_SIGNAL_TAG(q_t, "rad", "linear-theory response to qc: the closed loop 1/(1 - s/lambda1)");
MONOPOD_SIGNAL_PARTS(af, "rad", "acausal-filter output y and its derivatives (y, y', y'')", {"y", "rad"},
                     {"y'", "rad/s"}, {"y''", "rad/s^2"});
MONOPOD_SIGNAL_TAG(u, "rad", "balance-law input after zero insertion");
MONOPOD_SIGNAL_TAG(tc, "s", "toppling time constant Tc used by the filter and the law");
MONOPOD_SIGNAL_PARTS(L, "N m s", "angular momentum about the support point and its derivatives", {"L", "N m s"},
                     {"L'", "N m"}, {"L''", "N m/s"});
MONOPOD_SIGNAL_TAG(Lddd, "N m/s^2", "third derivative of L commanded by the balance law");
MONOPOD_SIGNAL_TAG(tau3, "N m", "torque at the actuated joint 3");
MONOPOD_SIGNAL_TAG(tau_s, "N", "spring force on joint 2 (measured or estimated)");
MONOPOD_SIGNAL_PARTS(spring_hat, "N/m, N s/m", "estimated spring stiffness and damping", {"Ks_hat", "N/m"},
                     {"Ds_hat", "N s/m"});
}  // namespace tag

// The joints of the family, n = 3 springy (q1, q2, q3), 2 rigid (q1, q3).
namespace dip_parts {
template <int n>
struct q;
template <int n>
struct dq;
template <int n>
struct tau;
template <>
struct q<3> {
  static constexpr std::array parts = std::to_array<part>({{"q1", "rad"}, {"q2", "m"}, {"q3", "rad"}});
};
template <>
struct dq<3> {
  static constexpr std::array parts = std::to_array<part>({{"dq1", "rad/s"}, {"dq2", "m/s"}, {"dq3", "rad/s"}});
};
template <>
struct tau<3> {
  static constexpr std::array parts = std::to_array<part>({{"tau1", "N m"}, {"tau2", "N"}, {"tau3", "N m"}});
};
template <>
struct q<2> {
  static constexpr std::array parts = std::to_array<part>({{"q1", "rad"}, {"q3", "rad"}});
};
template <>
struct dq<2> {
  static constexpr std::array parts = std::to_array<part>({{"dq1", "rad/s"}, {"dq3", "rad/s"}});
};
template <>
struct tau<2> {
  static constexpr std::array parts = std::to_array<part>({{"tau1", "N m"}, {"tau3", "N m"}});
};
}  // namespace dip_parts

namespace sig {
using qa = signal<tag::qa, 1>;
using qc = signal<tag::qc, 1>;
using qc_rate = signal<tag::qc_rate, 1>;
using qc_accel = signal<tag::qc_accel, 1>;
using q_t = signal<tag::q_t, 1>;
using af = signal<tag::af, 3>;
using u = signal<tag::u, 1>;
using tc = signal<tag::tc, 1>;
using L = signal<tag::L, 3>;  // (L, L', L'')
using Lddd = signal<tag::Lddd, 1>;
using tau3 = signal<tag::tau3, 1>;
using tau_s = signal<tag::tau_s, 1>;
using spring_hat = signal<tag::spring_hat, 2>;
template <int n>
using dip_q = parts_signal<tag::q, n, dip_parts::q<n>>;
template <int n>
using dip_dq = parts_signal<tag::dq, n, dip_parts::dq<n>>;
template <int n>
using dip_tau = parts_signal<tag::tau, n, dip_parts::tau<n>>;
}  // namespace sig
}  // namespace monopod
