// Named signals: the ports by which blocks connect.
//
// A signal is a type `signal<Tag, N>`: Tag names the quantity (q, dq, tau3, ...), N is its
// size. Ports connect by tag; two blocks that disagree on the size of the same tag fail to
// compile with "size mismatch" (see <monopod/compose.hpp>). The value carried for a scalar
// type S is S when N == 1 and Eigen::Matrix<S, N, 1> otherwise.
//
// A `bus<S, Sigs...>` holds one value per signal, flat (no heap, no Hana in the hot path):
// get<sig::q<3>>(bus) returns a reference. Any tag may be defined by users with
// MONOPOD_SIGNAL_TAG(name, "unit", "description").
#pragma once

#include <cstdint>
#include <type_traits>

#include <Eigen/Core>

namespace monopod {

// Faults reported by blocks and the runner through the status signal (a bit set).
enum class Fault : std::uint32_t {
  none = 0,
  nonfinite_input = 1u << 0,      // a NaN/Inf arrived at a block input
  singular_configuration = 1u << 1,  // e.g. D or Y1 of the balance law near zero
  nonfinite_output = 1u << 2,     // a computed output was not finite; a safe value was used
  integrator_failure = 1u << 3,   // the integrator refused the step (see its StepStatus)
  preview_underrun = 1u << 4,     // the preview window ran short of command samples
  event_overflow = 1u << 5,       // more guard crossings in one tick than the runner allows (Zeno)
};
constexpr Fault operator|(Fault a, Fault b) noexcept {
  return static_cast<Fault>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
constexpr Fault& operator|=(Fault& a, Fault b) noexcept { return a = a | b; }
constexpr bool any(Fault f) noexcept { return f != Fault::none; }

template <class Tag, int N>
struct signal {
  static_assert(N >= 1, "monopod: a signal has size >= 1");
  using tag = Tag;
  static constexpr int size = N;
  template <class S>
  using value_type = std::conditional_t<N == 1, S, Eigen::Matrix<S, N, 1>>;
};

// A signal whose value is a Fault bit set whatever the scalar type.
template <class Tag>
struct fault_signal {
  using tag = Tag;
  static constexpr int size = 1;
  template <class S>
  using value_type = Fault;
};

template <class Sig>
concept Signal = requires {
  typename Sig::tag;
  { Sig::size } -> std::convertible_to<int>;
};

template <class Sig, class S>
using value_t = typename Sig::template value_type<S>;

// A compile-time list of signals (a block's inputs or outputs).
template <Signal... Sigs>
struct signals {
  static constexpr int count = sizeof...(Sigs);
};

#define MONOPOD_SIGNAL_TAG(NAME, UNIT, WHAT)      \
  struct NAME {                                   \
    static constexpr const char* label = #NAME;   \
    static constexpr const char* unit = UNIT;     \
    static constexpr const char* description = WHAT; \
  }

// The standard tags. Angles in rad, lengths in m, time in s.
namespace tag {
MONOPOD_SIGNAL_TAG(t, "s", "time");
MONOPOD_SIGNAL_TAG(q, "m|rad", "joint positions (floating: x, y, q1, q2, q3; fixed: q1, q2, q3)");
MONOPOD_SIGNAL_TAG(dq, "m/s|rad/s", "joint velocities, same order as q");
MONOPOD_SIGNAL_TAG(qa, "rad", "actuated-joint angle the balance law controls (q3 or q1+q3)");
MONOPOD_SIGNAL_TAG(qc, "rad", "commanded qa");
MONOPOD_SIGNAL_TAG(qc_rate, "rad/s", "time derivative of the command");
MONOPOD_SIGNAL_TAG(qc_accel, "rad/s^2", "second time derivative of the command");
MONOPOD_SIGNAL_TAG(af, "rad", "acausal-filter output y and its derivatives (y, y', y'')");
MONOPOD_SIGNAL_TAG(u, "rad", "balance-law input after zero insertion");
MONOPOD_SIGNAL_TAG(tc, "s", "toppling time constant Tc used by the filter and the law");
MONOPOD_SIGNAL_TAG(L, "N m s", "angular momentum about the support point and its derivatives");
MONOPOD_SIGNAL_TAG(Lddd, "N m/s", "third derivative of L commanded by the balance law");
MONOPOD_SIGNAL_TAG(tau, "N|N m", "generalised actuator forces");
MONOPOD_SIGNAL_TAG(tau3, "N m", "torque at the actuated joint 3");
MONOPOD_SIGNAL_TAG(tau_s, "N", "spring force on joint 2 (measured or estimated)");
MONOPOD_SIGNAL_TAG(spring_hat, "N/m, N s/m", "estimated spring stiffness and damping");
MONOPOD_SIGNAL_TAG(ddq, "m/s^2|rad/s^2", "joint accelerations");
MONOPOD_SIGNAL_TAG(foot_force, "N", "ground force on the foot (fx, fy)");
MONOPOD_SIGNAL_TAG(status, "-", "fault bits");
}  // namespace tag

namespace sig {
using t = signal<tag::t, 1>;
template <int N>
using q = signal<tag::q, N>;
template <int N>
using dq = signal<tag::dq, N>;
template <int N>
using ddq = signal<tag::ddq, N>;
template <int N>
using tau = signal<tag::tau, N>;
using qa = signal<tag::qa, 1>;
using qc = signal<tag::qc, 1>;
using qc_rate = signal<tag::qc_rate, 1>;
using qc_accel = signal<tag::qc_accel, 1>;
using af = signal<tag::af, 3>;
using u = signal<tag::u, 1>;
using tc = signal<tag::tc, 1>;
using L = signal<tag::L, 3>;  // (L, L', L'')
using Lddd = signal<tag::Lddd, 1>;
using tau3 = signal<tag::tau3, 1>;
using tau_s = signal<tag::tau_s, 1>;
using spring_hat = signal<tag::spring_hat, 2>;
using foot_force = signal<tag::foot_force, 2>;
using status = fault_signal<tag::status>;
}  // namespace sig

}  // namespace monopod
