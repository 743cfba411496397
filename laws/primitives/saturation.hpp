// Saturation<In, Out>: a limit inserted on a signal (with rename(), rename.hpp: a torque
// limit between the torque map and the plant).
//
//   y_i = clamp(x_i, lo, hi),  and y_i = clamp(0, lo, hi) for a NaN x_i
//
// Ports: in In, out Out (same size; the unit of In's tag). Direct feedthrough; stateless.
// A NaN input gives the safe value 0 clamped into [lo, hi]: a NaN is never passed on.
#pragma once

#include <monopod/bus.hpp>
#include <monopod/signal.hpp>

namespace monopod {

template <class In, class Out, class S = double>
struct Saturation {
  static_assert(In::size == Out::size, "monopod: Saturation: input and output sizes differ");
  using scalar = S;
  using inputs = signals<In>;
  using outputs = signals<Out>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  S lo = S(-1), hi = S(1);

  state initial_state() const { return {}; }
  template <class I, class O>
  void output(const state&, const I& in, O& out, double) const {
    const auto& x = get<In>(in);
    auto& y = get<Out>(out);
    const auto clamp1 = [&](const S& v) {
      const S safe = v == v ? v : S(0);
      return safe < lo ? lo : (safe > hi ? hi : safe);
    };
    if constexpr (In::size == 1) {
      y = clamp1(x);
    } else {
      for (int i = 0; i < In::size; ++i) y(i) = clamp1(x(i));
    }
  }
};

}  // namespace monopod
