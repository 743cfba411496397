// Decimated<B>: block B advanced once every `factor` ticks of a faster loop (multi-rate
// chains: a preview window sampled at 1 kHz inside a loop whose law and torque map run at
// factor kHz).
//
// Timing. The loop ticks at h_i; B's own period is h = factor h_i. Ticks are grouped in
// blocks of `factor`, the first at t_k: the wrapper keeps B's inputs of that first tick
// (as the closed loop keeps the tick-start bus for update) and, after the block's last
// tick, calls B.update(state, inputs at t_k, t_k, h): exactly the update B gets in a loop
// of period h. output() passes through at the loop's rate: B must give valid outputs for
// any t in [t_k + h, t_k + 2 h) after that update (laws::PreviewFilter does: its output
// is exact inside the first interval of its window). With factor 1 it is B.
// Warm-up: factor x B's preroll_ticks() ticks of h_i (Chain::prime), so that B's window is
// as full at t0 as in a loop of period h.
//
// Ports, sizes, direct feedthrough and scalar: those of B. Discrete state: B's state, a copy
// of B's inputs (one bus_of), the phase in the block and its start time. No allocation.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <monopod/block.hpp>
#include <monopod/bus.hpp>

namespace monopod {

namespace detail {
template <class... Sigs, class Dst, class Src>
void copy_signals(signals<Sigs...>, Dst& dst, const Src& src) {
  ((get<Sigs>(dst) = get<Sigs>(src)), ...);
}
}  // namespace detail

template <class B>
struct Decimated {
  static constexpr std::string_view name = "decimated";
  using scalar = typename B::scalar;
  using inputs = typename B::inputs;
  using outputs = typename B::outputs;
  static constexpr bool direct_feedthrough = B::direct_feedthrough;

  struct state {
    typename B::state inner;
    bus_of<scalar, inputs> held{};  // B's inputs at the first tick of the block
    int phase = 0;                  // ticks of the block done
    double t_start = 0.0;           // s, first tick of the block
  };

  Decimated(B inner, int factor) : inner_(std::move(inner)), factor_(factor) {
    if (!(factor >= 1))
      throw std::invalid_argument("factor = " + std::to_string(factor) + ", should be an integer >= 1");
  }

  [[nodiscard]] const B& inner() const noexcept { return inner_; }
  [[nodiscard]] int factor() const noexcept { return factor_; }
  [[nodiscard]] int preroll_ticks() const { return factor_ * preroll_ticks_of(inner_); }

  state initial_state() const { return state{inner_.initial_state()}; }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double t) const {
    inner_.output(s.inner, in, out, t);
  }
  template <class In>
  void update(state& s, const In& in, double t, double dt) const {
    if (s.phase == 0) {
      detail::copy_signals(inputs{}, s.held, in);
      s.t_start = t;
    }
    if (++s.phase == factor_) {
      s.phase = 0;
      if constexpr (HasUpdate<B, bus_of<scalar, inputs>>) inner_.update(s.inner, s.held, s.t_start, factor_ * dt);
    }
  }

 private:
  B inner_;
  int factor_;
};

}  // namespace monopod
