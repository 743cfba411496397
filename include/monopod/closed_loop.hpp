// The closed-loop runner: plant, controller and integrator in one copyable value.
//
// ClosedLoop<Plant, Controller, Integrator> holds the plant and controller descriptions,
// the integrator (with its stage buffers and step statistics) and the whole mutable state
// (time, plant state x including any contact state, controller state, the signal bus).
// Copy it to branch a simulation, or run one copy per thread.
//
// Each call to step() advances one controller tick of length `tick`:
//   1. y = plant outputs at (t, x); the controller evaluates on the bus -> plant inputs u.
//   2. The plant is integrated over [t, t + tick]:
//        Mode::zero_order_hold: u held at its tick-start value (a sampled controller);
//        Mode::continuous:      the controller is re-evaluated at every right-hand-side
//                               evaluation on a scratch bus, with its discrete state held
//                               (the papers' continuous controller; discrete parts such as
//                               a preview ring buffer still advance once per tick).
//   3. Discrete controller state advances one tick (update), from the tick-start bus.
// Adaptive integrators are asked to land exactly on the tick boundary (advance_to) and
// forget their first-same-as-last derivative there (the input may jump); fixed-step
// integrators take `substeps` equal steps per tick.
//
// Faults: a non-finite plant input from the controller is replaced by zero and flagged
// (Fault::nonfinite_output); an integrator failure leaves time, plant and controller state
// at the tick start and is flagged (Fault::integrator_failure). Nothing here allocates.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <monopod/compose.hpp>
#include <monopod/plant.hpp>

namespace monopod::sim {

enum class Mode { zero_order_hold, continuous };

struct LoopOptions {
  double tick = 1e-3;  // controller period, s
  Mode mode = Mode::zero_order_hold;
  int substeps = 1;    // fixed-step integrators: steps per tick
  void validate() const {
    if (!(tick > 0.0) || !std::isfinite(tick))
      throw std::invalid_argument("tick = " + std::to_string(tick) + ", should be a finite number > 0 (s)");
    if (substeps < 1)
      throw std::invalid_argument("substeps = " + std::to_string(substeps) + ", should be >= 1");
  }
};

namespace detail {
template <class List, class Extra>
struct append_list;
template <class... A, class X>
struct append_list<signals<A...>, X> {
  using type = signals<A..., X>;
};

template <class S, class List>
struct loop_bus;
template <class S, class... Sigs>
struct loop_bus<S, signals<Sigs...>> {
  using type = bus<S, Sigs...>;
};

// A block input must come from the chain or from the plant's outputs (or be time).
template <class Block, class Sig, class ChainOutputs, class PlantOutputs>
constexpr bool check_provided() {
  using Tag = typename Sig::tag;
  constexpr bool from_plant = monopod::detail::list_has_tag<Tag, PlantOutputs>::value;
  constexpr bool ok = std::is_same_v<Tag, tag::t> || from_plant ||
                      monopod::detail::list_has_tag<Tag, ChainOutputs>::value;
  static_assert(ok || check::signal_is_provided<Block, Sig>::value,
                "monopod: missing signal: a block reads a signal that neither the plant nor a block provides");
  if constexpr (from_plant) {
    using Found = typename monopod::detail::signal_with_tag<Tag, PlantOutputs>::type;
    static_assert(Found::size == Sig::size || check::signal_sizes_agree<Block, Sig, Found>::value,
                  "monopod: size mismatch: a block's port and the signal it connects to differ in size");
    return Found::size == Sig::size;
  } else {
    return ok;
  }
}
template <class Block, class ChainOutputs, class PlantOutputs, class... Ins>
constexpr bool check_block_provided(signals<Ins...>) {
  return (check_provided<Block, Ins, ChainOutputs, PlantOutputs>() && ...);
}
template <class ChainT, class PlantOutputs, class... Bs>
constexpr bool check_all_provided(const std::tuple<Bs...>*) {
  return (check_block_provided<Bs, typename ChainT::outputs, PlantOutputs>(typename Bs::inputs{}) && ...);
}
template <class PlantT, class ChainOutputs, class... Ins>
constexpr bool check_plant_inputs(signals<Ins...>) {
  return (check_provided<PlantT, Ins, ChainOutputs, signals<>>() && ...);
}

template <class T>
bool all_finite(const T& v) {
  if constexpr (std::is_arithmetic_v<T>) {
    return std::isfinite(v);
  } else if constexpr (std::is_enum_v<T>) {
    return true;
  } else {
    return v.allFinite();
  }
}
template <class T>
void set_zero(T& v) {
  if constexpr (std::is_arithmetic_v<T>) {
    v = T(0);
  } else if constexpr (!std::is_enum_v<T>) {
    v.setZero();
  }
}
}  // namespace detail

template <class Integ, class F, class X>
concept AdaptiveIntegrator = requires(Integ& i, F& f, double& t, X& x) {
  i.advance_to(f, t, x, t);
};

template <Plant P, Block Controller, class Integrator>
class ClosedLoop {
 public:
  using chain_type = decltype(as_chain(std::declval<Controller>()));
  using scalar = typename P::scalar;
  using vector = plant_vector<P>;
  // The bus carries time, the plant's outputs and every controller output.
  // (Deduplicated by tag: a wiring error is reported by its own check, not by the bus.)
  using signal_list = typename monopod::detail::subtract_unique<
      typename monopod::detail::concat<signals<sig::t>, typename P::outputs,
                                       typename chain_type::outputs>::type,
      signals<>>::type;
  using bus_type = typename detail::loop_bus<scalar, signal_list>::type;

  struct State {
    double t = 0.0;
    vector x = vector::Zero();
    typename chain_type::state controller{};
    bus_type bus{};  // values at the start of the current tick
    Fault faults = Fault::none;
    long ticks = 0;
  };

  // Every controller input is provided, every plant input is produced, sizes agree, and
  // the chain's own joins passed. Evaluation code is instantiated only when true, so a
  // wiring error gives its one static_assert and nothing else.
  static constexpr bool wiring_ok =
      chain_type::wiring_ok &&
      detail::check_all_provided<chain_type, typename P::outputs>(
          static_cast<const typename chain_type::blocks_type*>(nullptr)) &&
      detail::check_plant_inputs<P, typename chain_type::outputs>(typename P::inputs{});

  ClosedLoop(P plant, Controller controller, Integrator integrator, LoopOptions options = {})
      : plant_{std::move(plant)},
        controller_{as_chain(std::move(controller))},
        integrator_{std::move(integrator)},
        options_{options} {
    options_.validate();
    state_.controller = controller_.initial_state();
  }

  void reset(double t0, const vector& x0) {
    state_ = State{};
    state_.t = t0;
    state_.x = x0;
    state_.controller = controller_.initial_state();
    if constexpr (requires { integrator_.reset(); }) integrator_.reset();
    refresh_outputs();
  }

  // Advances one tick. Returns the faults raised during it (Fault::none when clean).
  Fault step() {
    auto nothing = [](const ClosedLoop&) {};
    return advance(nothing);
  }

  // Steps until t >= t_end (within half a tick). Each tick, `observe(loop)` is called
  // with the tick-start bus filled in, before the plant moves (use it to log). Stops
  // early on an integrator failure.
  template <class Observer>
  Fault run_until(double t_end, Observer&& observe) {
    Fault all = Fault::none;
    while (state_.t < t_end - 0.5 * options_.tick) {
      const Fault f = advance(observe);
      all |= f;
      if ((static_cast<std::uint32_t>(f) & static_cast<std::uint32_t>(Fault::integrator_failure)) != 0u) break;
    }
    refresh_outputs();
    return all;
  }
  Fault run_until(double t_end) {
    return run_until(t_end, [](const ClosedLoop&) {});
  }

  const State& state() const noexcept { return state_; }
  State& state() noexcept { return state_; }
  const bus_type& bus() const noexcept { return state_.bus; }
  const P& plant() const noexcept { return plant_; }
  const chain_type& controller() const noexcept { return controller_; }
  const Integrator& integrator() const noexcept { return integrator_; }
  Integrator& integrator() noexcept { return integrator_; }
  const LoopOptions& options() const noexcept { return options_; }

 private:
  template <class Observer>
  Fault advance(Observer& observe) {
    Fault raised = refresh_outputs();
    observe(static_cast<const ClosedLoop&>(*this));
    const double t0 = state_.t;
    const double t1 = t0 + options_.tick;
    const vector x_start = state_.x;
    if (!integrate(t0, t1, x_start)) {
      // Nothing moves: plant state, time and controller stay at the tick start.
      state_.x = x_start;
      raised |= Fault::integrator_failure;
      state_.faults |= raised;
      return raised;
    }
    controller_.update(state_.controller, state_.bus, t0, options_.tick);
    state_.t = t1;
    ++state_.ticks;
    state_.faults |= raised;
    return raised;
  }

  // Recomputes the tick-start bus from (t, x) and the controller state.
  Fault refresh_outputs() { return evaluate_on(state_.bus, state_.t, state_.x); }

  Fault evaluate_on(bus_type& b, double t, const vector& x) const {
    if constexpr (wiring_ok) {
      get<sig::t>(b) = t;
      const port_view<P, bus_type, typename P::outputs, true> y{b};
      plant_.output(t, x, y);
      controller_.evaluate(state_.controller, b, t);
      return sanitize_plant_inputs(b, typename P::inputs{});
    } else {
      return Fault::none;
    }
  }

  template <class... Ins>
  static Fault sanitize_plant_inputs(bus_type& b, signals<Ins...>) {
    Fault f = Fault::none;
    (
        [&] {
          auto& v = get<Ins>(b);
          if (!detail::all_finite(v)) {
            detail::set_zero(v);
            f |= Fault::nonfinite_output;
          }
        }(),
        ...);
    return f;
  }

  bool integrate(double t0, double t1, const vector& x_start) {
    if constexpr (!wiring_ok) {
      return false;
    } else {
      return integrate_checked(t0, t1, x_start);
    }
  }
  bool integrate_checked(double t0, double t1, const vector& x_start) {
    auto rhs = [this, t0, &x_start](double t, const vector& x, vector& dx) {
      if (options_.mode == Mode::continuous) {
        // The first stage of a tick is the point the tick-start bus was computed at.
        const bool at_tick_start = t == t0 && x == x_start;
        if (!at_tick_start) evaluate_on(scratch_, t, x);
        const port_view<P, bus_type, typename P::inputs, false> u{at_tick_start ? state_.bus : scratch_};
        plant_.derivative(t, x, u, dx);
      } else {
        const port_view<P, bus_type, typename P::inputs, false> u{state_.bus};
        plant_.derivative(t, x, u, dx);
      }
    };
    double t = t0;
    if constexpr (AdaptiveIntegrator<Integrator, decltype(rhs), vector>) {
      if constexpr (requires { integrator_.reset(); }) integrator_.reset();
      const auto status = integrator_.advance_to(rhs, t, state_.x, t1);
      return static_cast<int>(status) == 0;
    } else {
      const double h = (t1 - t0) / options_.substeps;
      for (int k = 0; k < options_.substeps; ++k) {
        const auto status = integrator_.step(rhs, t, state_.x, h);
        if (static_cast<int>(status) != 0) return false;
      }
      return true;
    }
  }

  P plant_;
  chain_type controller_;
  Integrator integrator_;
  LoopOptions options_;
  State state_{};
  mutable bus_type scratch_{};
};

}  // namespace monopod::sim
