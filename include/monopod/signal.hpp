// Named signals: the ports by which blocks connect.
//
// A signal is a type `signal<Tag, N>`: Tag names the quantity (q, dq, foot, ...), N is its
// size. Ports connect by tag; two blocks that disagree on the size of the same tag fail to
// compile with "size mismatch" (see <monopod/compose.hpp>). The value carried for a scalar
// type S is S when N == 1 and Eigen::Matrix<S, N, 1> otherwise.
//
// A `bus<S, Sigs...>` holds one value per signal, flat (no heap, no Hana in the hot path):
// get<sig::q<3>>(bus) returns a reference. Any tag may be defined by users with
// MONOPOD_SIGNAL_TAG(name, "unit", "description").
//
// Components: each component of a signal has a name and a unit (the CSV column `q2 [m]`,
// the `monopod blocks` table). They are declared once, where the signal is: a tag whose
// size is fixed lists them as `static constexpr std::array<part, N> parts` (see
// MONOPOD_SIGNAL_PARTS), and a signal whose tag is generic (q, dq, tau: every robot has its
// own joints) is declared as parts_signal<tag::q, 3, dip_parts::q<3>> by the robot family
// with its ports. Without either, component i is `label_i` in the
// tag's single unit. Ports connect by tag and size, whatever their parts.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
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
  implausible_input = 1u << 6,    // a finite block input beyond sensor_limit (a sensor fault)
  observer_divergence = 1u << 7,  // an observer's estimate or error left its plausible range
};
// A sensor value beyond this magnitude (in the signal's SI unit: rad, m, rad/s, m/s, N m) is
// a fault, not a measurement: the laws refuse it before computing with it, so their products
// cannot overflow. A robot's joints and rates are many orders of magnitude below.
inline constexpr double sensor_limit = 1e6;
constexpr Fault operator|(Fault a, Fault b) noexcept {
  return static_cast<Fault>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
constexpr Fault& operator|=(Fault& a, Fault b) noexcept { return a = a | b; }
constexpr bool any(Fault f) noexcept { return f != Fault::none; }
constexpr Fault operator&(Fault a, Fault b) noexcept {
  return static_cast<Fault>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
// What one fault bit means, in words (for messages; `faults` lists a set).
[[nodiscard]] constexpr const char* describe(Fault single) noexcept {
  switch (single) {
    case Fault::none: return "no fault";
    case Fault::nonfinite_input: return "a non-finite value reached a block input";
    case Fault::singular_configuration: return "the balance law met a singular configuration";
    case Fault::nonfinite_output: return "a block computed a non-finite output";
    case Fault::integrator_failure: return "the integrator refused the step";
    case Fault::preview_underrun: return "the preview window ran short of command samples";
    case Fault::event_overflow: return "more events in one tick than the runner allows (Zeno)";
    case Fault::implausible_input: return "a block input exceeded the sensor limit (1e6)";
    case Fault::observer_divergence: return "an observer's estimate left its plausible range";
  }
  return "an unknown fault";
}

// One component of a signal: its name and SI unit ("-" for none).
struct part {
  const char* name;
  const char* unit;
};

// A column of a log written outside the hot loop (a plant's state in events.csv): its name
// and SI unit, built at run time ("dq1" from "q1").
struct column {
  std::string name;
  std::string unit;
};

// No per-signal components: the tag's parts, or label_i in the tag's unit.
struct tag_parts {};

template <class Tag, int N>
struct signal {
  static_assert(N >= 1, "monopod: a signal has size >= 1");
  using tag = Tag;
  using parts_type = tag_parts;
  static constexpr int size = N;
  template <class S>
  using value_type = std::conditional_t<N == 1, S, Eigen::Matrix<S, N, 1>>;
};

// A signal whose components are named by Parts (a type with `static constexpr std::array<part,
// N> parts`): same tag, same size and same value as signal<Tag, N>, so it connects wherever
// that does; only its components' names and units differ.
template <class Tag, int N, class Parts>
struct parts_signal : signal<Tag, N> {
  static_assert(Parts::parts.size() == static_cast<std::size_t>(N),
                "monopod: a signal's parts list one name and unit per component");
  using parts_type = Parts;
};

// A signal whose value is a Fault bit set whatever the scalar type.
template <class Tag>
struct fault_signal {
  using tag = Tag;
  static constexpr int size = 1;
  template <class S>
  using value_type = Fault;
};

// A signal whose value is a struct V<S> computed once and read by several blocks (a
// model evaluation: laws::FixedModelEvaluation's sig::dip_model). Size 1: it is one value.
// It is not logged or sanitised like numeric signals; blocks read it by reference.
template <class Tag, template <class> class V>
struct struct_signal {
  using tag = Tag;
  static constexpr int size = 1;
  template <class S>
  using value_type = V<S>;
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

// A tag of fixed size whose components have their own names and units:
//   MONOPOD_SIGNAL_PARTS(foot, "m, m/s", "foot point", {"x", "m"}, {"y", "m"}, {"dx", "m/s"}, {"dy", "m/s"});
// UNIT stays the short summary for prose; the parts are what logs and tables print.
#define MONOPOD_SIGNAL_PARTS(NAME, UNIT, WHAT, ...)                              \
  struct NAME {                                                                 \
    static constexpr const char* label = #NAME;                                 \
    static constexpr const char* unit = UNIT;                                   \
    static constexpr const char* description = WHAT;                            \
    static constexpr std::array parts = std::to_array<::monopod::part>({__VA_ARGS__}); \
  }

// Component i of Sig: name and unit, from the signal's parts, else the tag's, else
// (label_i, the tag's unit); a scalar signal without parts is (label, unit).
template <class Sig>
inline constexpr bool signal_declares_parts = [] {
  if constexpr (requires { typename Sig::parts_type; })
    return !std::is_same_v<typename Sig::parts_type, tag_parts>;
  else
    return false;
}();
template <class Sig>
inline constexpr bool declares_parts = signal_declares_parts<Sig> || requires { Sig::tag::parts; };

template <class Sig>
constexpr part part_of(int i) {
  using Tag = typename Sig::tag;
  if constexpr (signal_declares_parts<Sig>) {
    return Sig::parts_type::parts[static_cast<std::size_t>(i)];
  } else if constexpr (requires { Tag::parts; }) {
    static_assert(Tag::parts.size() == static_cast<std::size_t>(Sig::size),
                  "monopod: the tag's parts list one name and unit per component of this signal");
    return Tag::parts[static_cast<std::size_t>(i)];
  } else {
    return part{Tag::label, Tag::unit};
  }
}

// The core tags: those any robot or runner may use. Angles in rad, lengths in m, time in s.
// Tags of one robot family live with it (the double inverted pendulum's qa, tau3, L, ... in
// <monopod/robots/dip/signals.hpp>).
namespace tag {
MONOPOD_SIGNAL_TAG(t, "s", "time");
MONOPOD_SIGNAL_TAG(q, "m|rad", "joint positions (the robot's sensor order)");
MONOPOD_SIGNAL_TAG(dq, "m/s|rad/s", "joint velocities, same order as q");
MONOPOD_SIGNAL_TAG(tau, "N|N m", "generalised actuator forces");
MONOPOD_SIGNAL_TAG(ddq, "m/s^2|rad/s^2", "joint accelerations");
MONOPOD_SIGNAL_PARTS(foot, "m, m/s", "foot point (contact point 0) position and velocity (x, y, dx, dy)",
                     {"foot_x", "m"}, {"foot_y", "m"}, {"foot_dx", "m/s"}, {"foot_dy", "m/s"});
MONOPOD_SIGNAL_PARTS(foot_force, "N", "ground force on the foot (fx, fy)", {"fx", "N"}, {"fy", "N"});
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
using foot = signal<tag::foot, 4>;
using foot_force = signal<tag::foot_force, 2>;
using status = fault_signal<tag::status>;
}  // namespace sig

}  // namespace monopod
