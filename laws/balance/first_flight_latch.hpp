// FirstFlightLatch: 0 until the first located lift-off, 1 from then on. It tells a landing
// law's stance branch whether the stance is the first one (the landing that the take-off law
// ends with a spin-free lift-off) or a later one (every landing after a flight).
//
//     after_first_flight(t) = latched || airborne(t),   latched <- latched || airborne (each tick)
//
// The output is 1 from the located lift-off itself (direct feedthrough of sig::airborne, a
// plant output of robots::ContactPhasePlant whose mode changes at located events), so a Switch
// on it changes branch exactly at the lift-off, never inside an integrator step; the latch
// keeps it at 1 after the next touchdown.
//
// Ports
//   inputs   sig::airborne             [-] 1 in flight (ContactPhasePlant)
//   outputs  sig::after_first_flight   [-] 1 from the first lift-off on
//   direct feedthrough: yes. Discrete state: the latch. No allocation.
#pragma once

#include <string_view>

#include <monopod/block.hpp>
#include <monopod/robots/contact/contact_phase_plant.hpp>  // sig::airborne
#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(after_first_flight, "-", "1 from the first located lift-off on (latched), else 0");
}  // namespace tag
namespace sig {
using after_first_flight = signal<tag::after_first_flight, 1>;
}  // namespace sig

namespace laws {

struct FirstFlightLatch {
  static constexpr std::string_view name = "first_flight_latch";
  using scalar = double;
  using inputs = signals<sig::airborne>;
  using outputs = signals<sig::after_first_flight>;
  static constexpr bool direct_feedthrough = true;
  struct state {
    bool latched = false;
  };
  state initial_state() const { return {}; }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double) const {
    get<sig::after_first_flight>(out) = (s.latched || get<sig::airborne>(in) != 0.0) ? 1.0 : 0.0;
  }
  template <class In>
  void update(state& s, const In& in, double, double) const {
    s.latched = s.latched || get<sig::airborne>(in) != 0.0;
  }
};

}  // namespace laws
}  // namespace monopod
