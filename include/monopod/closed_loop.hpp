// The closed-loop runner: plant, controller and integrator in one copyable value, with
// hybrid events.
//
// ClosedLoop<Plant, Controller, Integrator> holds the plant and controller descriptions and
// the whole mutable state in one struct (State): time, the integrated vector x = (plant
// state, the controller blocks' continuous states z), the plant's mode, the controller's
// discrete state, the signal bus, the integrator with its buffers and step statistics, the
// last StepStatus and the faults. Copy the State to branch or to replay: a copy continues
// bit-identically. Copy the whole loop to run one per thread.
//
// Each call to step() advances one controller tick of length `tick`:
//   1. y = plant outputs at (t, x); the controller evaluates on the bus -> plant inputs u.
//   2. x is integrated over [t, t + tick], one integrator step at a time, the controller
//      evaluated as LoopOptions::evaluation says (ControllerEvaluation):
//        zero_order_hold: u held at its tick-start value (a sampled controller);
//        continuous:      the controller is re-evaluated at every right-hand-side
//                         evaluation on a scratch bus, with its discrete state held
//                         (the papers' continuous controller; discrete parts such as
//                         a preview ring buffer still advance once per tick). The
//                         first stage reuses the tick-start bus, and a stage at the same
//                         t as the one before it (RK4's t + h/2) re-evaluates only the
//                         blocks that read the plant (Chain::time_only: exact).
//      After every accepted step each guard (the plant's guards(), the loop's time events;
//      see hybrid.hpp) is tested across the step and every crossing located on the step's
//      interpolant. In time order: a witness (no reset) is reported and the step stands;
//      the first guard that cuts (a reset, a time event, `cuts = true`) is reported, x is
//      cut back to it, the reset applied, the integrator restarted, and the tick goes on
//      from there (later crossings of that step are found again after it). At most
//      max_events_per_tick events per tick: one more is Fault::event_overflow (a Zeno
//      chatter is an error, not a hang), and the run stops.
//   3. Discrete controller state advances one tick (update), from the tick-start bus.
// The integrator is a stepper (concepts.hpp, integrators/stepper.hpp): an adaptive one steps
// with step(f, t, x, t_limit) up to the tick end and forgets its first-same-as-last
// derivative at each tick (the input may jump); a fixed-step one takes `substeps` equal
// steps per tick. Events are located on the stepper's dense output (last_step()) or, for a
// stepper without one, on the cubic Hermite interpolant through the step's end points.
//
// Steps across ticks (LoopOptions::ticks_per_step = n > 1, run_until only). An adaptive step
// with dense output runs on across up to n ticks instead of ending at each; the integrator is
// not restarted at a tick (its FSAL derivative and step size carry on), and each tick is a
// time event on the accepted step: the discrete update of the tick before it, the tick-start
// bus at x(t_j) from the step's interpolant, the observer, in time order with the guards'
// crossings (a crossing at or before t_j first, as before). The stages of a step read the
// controller state of the last tick event. When that is exact, with continuous evaluation:
//   - a stage at t in a later tick j must see the state of tick j. The springy-leg chain's
//     only discrete state its outputs read (away from faults) is the preview window, a
//     function of the command alone (qc_ahead is time-only), so the state of tick j is known
//     in advance: laws::PreviewFilter with lookahead >= n - 1 gives at t the output of the
//     window of t's tick, to rounding. (BalanceLaw's held (Y1, Y2, Tc) is read only in a
//     singular configuration, which raises Fault::singular_configuration; SampledTorque is
//     a pass-through outside its sampled mode; switch_at switches on t, at a time event.
//     A block whose discrete state enters its output would lag by up to n ticks: not for
//     this mode.)
//   - the right-hand side must be continuous in t at a tick, or a step across it loses its
//     order. At a tick the preview output moves from window k's solution of y - Tc y' = qc
//     to window k + 1's; both solve the same linear ODE and differ only by their far-end
//     values, so the jump is that difference carried back over (N - 2) ticks:
//     exp(-(N - 2) h / Tc) times about h qc' at the far end (preview_filter.hpp), e.g.
//     measured on the ICRA command with N = 2048, h = 1 ms (tests/laws/test_preview_filter.cpp).
//     The old stepping has the same jumps; a step across one spreads it over the step,
//     which the step's error estimate sees.
// With n = 1 (the default) nothing of this runs: every step ends at the tick.
//
// The parts: the wiring checks (wiring.hpp), the guard set (guard_set.hpp), the runner here.
//
// Faults: a non-finite plant input from the controller is replaced by zero and flagged
// (Fault::nonfinite_output); an integrator failure leaves time, plant and controller state
// at the tick start, keeps the StepStatus (last_status()) and is flagged
// (Fault::integrator_failure). Nothing here allocates.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <monopod/compose.hpp>
#include <monopod/concepts.hpp>
#include <monopod/guard_set.hpp>
#include <monopod/hybrid.hpp>
#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>
#include <monopod/plant.hpp>
#include <monopod/type_list.hpp>
#include <monopod/wiring.hpp>

namespace monopod::sim {

// How the controller is evaluated within a tick: once at its start, the plant inputs held
// (zero_order_hold, a sampled controller as on firmware), or at every right-hand-side
// evaluation of the integrator (continuous, the papers' controller). Not to be confused
// with the plant's hybrid mode (State::mode, an int that guards' resets change).
enum class ControllerEvaluation { zero_order_hold, continuous };

struct LoopOptions {
  double tick = 1e-3;  // controller period, s
  ControllerEvaluation evaluation = ControllerEvaluation::zero_order_hold;
  int substeps = 1;    // fixed-step integrators: steps per tick
  int max_events_per_tick = 16;  // guard crossings located in one tick before event_overflow
  double event_time_tolerance = 1e-12;  // s, bracket width at which an event is located
  // Ticks one adaptive step may span (run_until only). 1: every tick ends a step and
  // restarts the integrator (the default). n > 1: a step runs on across up to n ticks and
  // each tick's discrete update is a time event on the step's dense output; for
  // ControllerEvaluation::continuous with an adaptive stepper that has dense output, and a
  // controller whose outputs can be read up to n - 1 ticks past its state's tick (a
  // laws::PreviewFilter with lookahead >= n - 1; see "Steps across ticks" above).
  int ticks_per_step = 1;
  void validate() const {
    if (!(tick > 0.0) || !std::isfinite(tick))
      throw std::invalid_argument("tick = " + std::to_string(tick) + ", should be a finite number > 0 (s)");
    if (substeps < 1)
      throw std::invalid_argument("substeps = " + std::to_string(substeps) + ", should be >= 1");
    if (max_events_per_tick < 1)
      throw std::invalid_argument("max_events_per_tick = " + std::to_string(max_events_per_tick) + ", should be >= 1");
    if (!(event_time_tolerance > 0.0) || !std::isfinite(event_time_tolerance))
      throw std::invalid_argument("event_time_tolerance = " + std::to_string(event_time_tolerance) +
                                  ", should be a finite number > 0 (s)");
    if (ticks_per_step < 1)
      throw std::invalid_argument("ticks_per_step = " + std::to_string(ticks_per_step) + ", should be >= 1");
    if (ticks_per_step > 1 && evaluation != ControllerEvaluation::continuous)
      throw std::invalid_argument("ticks_per_step = " + std::to_string(ticks_per_step) +
                                  ", should be 1 with a zero-order-hold controller (its input jumps at every tick)");
  }
};

namespace detail {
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

// The size of the vector a loop integrates: the plant's state plus the controller blocks'
// continuous states. Size an integrator with it: DormandPrince54<sim::state_size<P, C>>.
template <class P, class Controller>
inline constexpr int state_size = P::state_size + decltype(as_chain(std::declval<Controller>()))::continuous_size;

template <class P, class Controller, class Integrator>
class ClosedLoop {
 public:
  using chain_type = decltype(as_chain(std::declval<Controller>()));
  using wiring = LoopWiring<P, chain_type, Integrator>;
  static constexpr bool wiring_ok = wiring::ok;
  using scalar = typename P::scalar;
  static constexpr int plant_size = wiring::plant_size;
  static constexpr int continuous_size = chain_type::continuous_size;
  static constexpr int size = plant_size + continuous_size;
  using vector = Vec<scalar, size>;          // what the integrator advances: (x_plant, z)
  using plant_vector_type = Vec<scalar, plant_size>;  // plant_vector<P> once the plant's check passes
  using event_type = Event<plant_vector_type>;
  static constexpr int max_time_events = 8;
  static constexpr int max_breakpoints = 64;
  // Times at which the controller's outputs may jump in t (a command's corners): with
  // ticks_per_step > 1 a step ends at each and the integrator restarts there, as it does at
  // every tick otherwise. Sorted; nothing is reported there.
  struct Breakpoints {
    std::array<double, max_breakpoints> t{};
    int count = 0;
  };
  using guard_set_type = GuardSet<P, size, max_time_events>;
  using time_events_type = typename guard_set_type::time_events_type;
  // The bus carries time, the plant's outputs and every controller output.
  // (Deduplicated by tag: a wiring error is reported by its own check, not by the bus.)
  using signal_list = typename monopod::detail::subtract_unique<
      typename monopod::detail::concat<signals<sig::t>, typename P::outputs,
                                       typename chain_type::outputs>::type,
      signals<>>::type;
  using bus_type = bus_of<scalar, signal_list>;

  struct State {
    double t = 0.0;
    vector x = vector::Zero();  // (plant state, controller continuous states)
    int mode = 0;               // the plant's discrete mode (0 for a plant without modes)
    typename chain_type::state controller{};
    bus_type bus{};             // values at the start of the current tick
    Integrator integrator;      // its buffers and statistics: a copied State replays exactly
    integrators::StepStatus status = integrators::StepStatus::ok;  // last integrator outcome
    Fault faults = Fault::none;
    long ticks = 0;
    double t_start = 0.0;       // s, the reset time: tick k starts at t_start + k tick (no drift)
    long events = 0;            // events located since reset
    time_events_type time_events{};
    Breakpoints breakpoints{};
  };

  ClosedLoop(P plant, Controller controller, Integrator integrator, LoopOptions options = {})
      : plant_{std::move(plant)},
        guards_{plant_},
        controller_{as_chain(std::move(controller))},
        options_{options},
        state_{State{0.0, vector::Zero(), 0, {}, {}, std::move(integrator)}} {
    options_.validate();
    if (options_.ticks_per_step > 1 && !steps_across_ticks)
      throw std::invalid_argument("ticks_per_step = " + std::to_string(options_.ticks_per_step) +
                                  ", should be 1 with a stepper that is not adaptive or has no dense output");
    state_.controller = controller_.initial_state();
  }

  // Starts a run at (t0, x0, mode): the controller's discrete and continuous states are
  // initialised and its plant-independent part (command, preview window) primed for t0
  // (Chain::prime), the integrator restarted, the time events kept.
  void reset(double t0, const plant_vector_type& x0, int mode = 0) {
    Integrator integ = std::move(state_.integrator);
    const time_events_type events = state_.time_events;
    const Breakpoints breakpoints = state_.breakpoints;
    state_ = State{t0, vector::Zero(), mode, controller_.initial_state(), {}, std::move(integ)};
    state_.time_events = events;
    state_.breakpoints = breakpoints;
    state_.t_start = t0;
    state_.x.template head<plant_size>() = x0;
    if constexpr (continuous_size > 0) state_.x.template tail<continuous_size>() = controller_.initial_continuous();
    integrators::restart(state_.integrator);
    controller_.prime(state_.controller, state_.bus, t0, options_.tick);
    refresh_outputs();
  }

  // A time event: a guard g = t - T located like any other (e.g. a pole switch). Not for
  // the hot loop; throws std::length_error when max_time_events are already set.
  void add_time_event(const char* name, double t) { state_.time_events.add(name, t); }
  // A breakpoint (see Breakpoints; used when steps span ticks). Not for the hot loop; throws
  // std::length_error when max_breakpoints are set, std::invalid_argument for a non-finite t.
  void add_breakpoint(double t) {
    auto& b = state_.breakpoints;
    if (!std::isfinite(t)) throw std::invalid_argument("breakpoint t = " + std::to_string(t) + ", should be finite (s)");
    if (b.count >= max_breakpoints)
      throw std::length_error("breakpoints = " + std::to_string(b.count + 1) + ", should be <= " +
                              std::to_string(max_breakpoints));
    int i = b.count++;
    for (; i > 0 && b.t[static_cast<std::size_t>(i - 1)] > t; --i) b.t[static_cast<std::size_t>(i)] = b.t[static_cast<std::size_t>(i - 1)];
    b.t[static_cast<std::size_t>(i)] = t;
  }

  // Advances one tick. Returns the faults raised during it (Fault::none when clean).
  Fault step() {
    auto nothing = [](const ClosedLoop&) {};
    return advance(nothing);
  }

  // Steps until t >= t_end (within half a tick). Each tick, the observer sees the loop with
  // the tick-start bus filled in, before the plant moves (use it to log): `observe(loop)`
  // for a callable, or `observe.on_tick(loop)`; an observer with
  // `on_event(loop, const event_type&)` is also told of every event as it is applied.
  // Stops early on an integrator failure or an event overflow.
  template <class Observer>
  Fault run_until(double t_end, Observer&& observe) {
    if constexpr (steps_across_ticks) {
      if (options_.ticks_per_step > 1) {
        const Fault f = run_across_ticks(t_end, observe);
        refresh_outputs();
        return f;
      }
    }
    Fault all = Fault::none;
    while (state_.t < t_end - 0.5 * options_.tick) {
      const Fault f = advance(observe);
      all |= f;
      constexpr auto stop = static_cast<std::uint32_t>(Fault::integrator_failure) |
                            static_cast<std::uint32_t>(Fault::event_overflow);
      if ((static_cast<std::uint32_t>(f) & stop) != 0u) break;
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
  const guard_set_type& guards() const noexcept { return guards_; }
  const Integrator& integrator() const noexcept { return state_.integrator; }
  Integrator& integrator() noexcept { return state_.integrator; }
  const LoopOptions& options() const noexcept { return options_; }
  integrators::StepStatus last_status() const noexcept { return state_.status; }
  // The plant part of the integrated vector, and the controller's continuous part.
  plant_vector_type plant_state() const { return state_.x.template head<plant_size>(); }
  auto continuous_state() const { return state_.x.template tail<continuous_size>(); }

 private:
  using crossing_type = typename guard_set_type::crossing_type;
  using record_type = integrators::StepRecord<size, scalar>;

  template <class Observer>
  static void notify_tick(Observer& o, const ClosedLoop& l) {
    if constexpr (requires { o.on_tick(l); }) {
      o.on_tick(l);
    } else if constexpr (std::is_invocable_v<Observer&, const ClosedLoop&>) {
      o(l);
    }
  }
  template <class Observer>
  static void notify_event(Observer& o, const ClosedLoop& l, const event_type& e) {
    if constexpr (requires { o.on_event(l, e); }) o.on_event(l, e);
  }

  template <class Observer>
  Fault advance(Observer& observe) {
    Fault raised = refresh_outputs();
    notify_tick(observe, static_cast<const ClosedLoop&>(*this));
    const double t0 = state_.t;
    const double t1 = state_.t_start + static_cast<double>(state_.ticks + 1) * options_.tick;
    const vector x_start = state_.x;
    const int mode_start = state_.mode;
    const Fault f = integrate(t0, t1, x_start, observe);
    if (any(f)) {
      // Nothing moves: plant state, mode, time and controller stay at the tick start.
      state_.x = x_start;
      state_.mode = mode_start;
      state_.t = t0;
      raised |= f;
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

  void plant_output(bus_type& b, double t, const plant_vector_type& x) const {
    const port_view<P, bus_type, typename P::outputs, true> y{b};
    if constexpr (requires { plant_.output(t, x, state_.mode, y); }) {
      plant_.output(t, x, state_.mode, y);
    } else {
      plant_.output(t, x, y);
    }
  }

  // reuse_time_only: b already holds the outputs of the chain's time-only blocks
  // (Chain::time_only) at this t and this controller state; only the others are evaluated.
  Fault evaluate_on(bus_type& b, double t, const vector& x, bool reuse_time_only = false) const {
    if constexpr (wiring_ok) {
      get<sig::t>(b) = t;
      if constexpr (continuous_size > 0) {
        const plant_vector_type xp = x.template head<plant_size>();
        plant_output(b, t, xp);
        const typename chain_type::cvector z = x.template tail<continuous_size>();
        controller_.evaluate(state_.controller, z, b, t);
      } else {
        plant_output(b, t, x);  // x is the plant state itself: no copy
        if (reuse_time_only) {
          controller_.evaluate_plant_dependent(state_.controller, b, t);
        } else {
          controller_.evaluate(state_.controller, b, t);
        }
      }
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

  // dx/dt of the joined vector on bus b (inputs read from b).
  void derivative_on(const bus_type& b, double t, const vector& x, vector& dx) const {
    const port_view<P, bus_type, typename P::inputs, false> u{b};
    if constexpr (continuous_size == 0) {
      plant_derivative(t, x, u, dx);  // the joined vector is the plant's: no copies
    } else {
      const plant_vector_type xp = x.template head<plant_size>();
      plant_vector_type dxp;
      plant_derivative(t, xp, u, dxp);
      dx.template head<plant_size>() = dxp;
      const typename chain_type::cvector z = x.template tail<continuous_size>();
      typename chain_type::cvector dz;
      controller_.derivative(state_.controller, z, b, dz, t);
      dx.template tail<continuous_size>() = dz;
    }
  }
  template <class U>
  void plant_derivative(double t, const plant_vector_type& x, const U& u, plant_vector_type& dx) const {
    if constexpr (requires { plant_.derivative(t, x, state_.mode, u, dx); }) {
      plant_.derivative(t, x, state_.mode, u, dx);
    } else {
      plant_.derivative(t, x, u, dx);
    }
  }

  // ---- events ---------------------------------------------------------------------------
  // Reports the crossings of one accepted step in time order, up to and including the
  // first that cuts; that one is applied (x cut back to it, reset, integrator restarted).
  // Returns the number reported, or -1 on overflow; `cut_at` is the time cut back to.
  template <class Observer>
  int handle_step(const record_type& r, int& events, bool& cut, double& cut_at, Observer& observe) {
    std::array<crossing_type, guard_set_type::max_guards> found;
    const int n = guards_.crossings(r, state_.mode, state_.time_events, options_.event_time_tolerance, found);
    cut = false;
    for (int i = 0; i < n; ++i) {
      const crossing_type& c = found[static_cast<std::size_t>(i)];
      if (++events > options_.max_events_per_tick) return -1;
      if (guards_.cuts(c.guard)) {
        apply_event(c, observe);
        cut = true;
        cut_at = c.t;
        return i + 1;
      }
      report_witness(c, observe);
    }
    return n;
  }

  // The event record of crossing c, before any reset (mode and x as they are at c).
  event_type event_at(const crossing_type& c) const {
    event_type e;
    e.t = c.t;
    e.guard = guard_set_type::event_index(c.guard);
    e.name = guards_.name(c.guard, state_.time_events);
    e.mode_before = e.mode_after = state_.mode;
    e.x_before = e.x_after = c.x.template head<plant_size>();
    return e;
  }

  template <class Observer>
  void report_witness(const crossing_type& c, Observer& observe) {
    const event_type e = event_at(c);
    ++state_.events;
    notify_event(observe, static_cast<const ClosedLoop&>(*this), e);
  }

  template <class Observer>
  void apply_event(const crossing_type& c, Observer& observe) {
    event_type e = event_at(c);
    state_.x = c.x;
    plant_vector_type xp = e.x_before;
    int mode = state_.mode;
    guards_.reset(c.guard, c.t, xp, mode);
    state_.x.template head<plant_size>() = xp;
    state_.mode = mode;
    e.x_after = xp;
    e.mode_after = mode;
    ++state_.events;
    integrators::restart(state_.integrator);
    if constexpr (requires { state_.integrator.invalidate_jacobian(); }) {
      if (e.mode_after != e.mode_before || e.x_after != e.x_before) state_.integrator.invalidate_jacobian();
    }
    notify_event(observe, static_cast<const ClosedLoop&>(*this), e);
  }

  // ---- integration over one tick --------------------------------------------------------
  template <class Observer>
  Fault integrate(double t0, double t1, const vector& x_start, Observer& observe) {
    if constexpr (!wiring_ok) {
      return Fault::integrator_failure;
    } else {
      // Within one tick the controller state is fixed, so the chain's time-only blocks
      // (the command, the preview filter, the zero insertion) give the same outputs at
      // the same t: the scratch bus keeps them from one evaluation to the next at an equal
      // t (RK4's second and third stages, both at t0 + h/2), and only the blocks that read
      // the plant are evaluated again there. Exact: the same functions of the same values.
      scratch_time_only_valid_ = false;
      auto rhs = [this, t0, &x_start](double t, const vector& x, vector& dx) {
        if (options_.evaluation == ControllerEvaluation::continuous) {
          // The first stage of a tick is the point the tick-start bus was computed at.
          const bool at_tick_start = t == t0 && x == x_start;
          if (!at_tick_start) {
            const bool reuse = continuous_size == 0 && scratch_time_only_valid_ && t == scratch_t_;
            evaluate_on(scratch_, t, x, reuse);
            scratch_t_ = t;
            scratch_time_only_valid_ = true;
          }
          derivative_on(at_tick_start ? state_.bus : scratch_, t, x, dx);
        } else {
          derivative_on(state_.bus, t, x, dx);
        }
      };
      double t = t0;
      int events = 0;
      auto& integ = state_.integrator;
      const bool has_guards = guards_.count(state_.time_events) > 0;
      if constexpr (integrators::AdaptiveStepper<Integrator, vector>) {
        integrators::restart(integ);
        while (t < t1) {
          [[maybe_unused]] const double ta = t;
          if constexpr (dense_output) {
            const integrators::StepStatus status = integ.step(rhs, t, state_.x, t1);
            state_.status = status;
            if (status != integrators::StepStatus::ok) return Fault::integrator_failure;
            if (!has_guards) continue;
            bool cut = false;
            double cut_at = t;
            if (handle_step(integ.last_step(), events, cut, cut_at, observe) < 0) return Fault::event_overflow;
            if (cut) t = cut_at;
          } else {
            const vector xa = state_.x;
            const integrators::StepStatus status = integ.step(rhs, t, state_.x, t1);
            state_.status = status;
            if (status != integrators::StepStatus::ok) return Fault::integrator_failure;
            if (!has_guards || !guards_.any_crossing(ta, xa, t, state_.x, state_.mode, state_.time_events)) continue;
            bool cut = false;
            double cut_at = t;
            if (handle_step(integrators::step_record(rhs, ta, xa, t, state_.x), events, cut, cut_at, observe) < 0)
              return Fault::event_overflow;
            if (cut) t = cut_at;
          }
        }
        return Fault::none;
      } else {
        const double h = (t1 - t0) / options_.substeps;
        for (int k = 0; k < options_.substeps; ++k) {
          const double tb = k + 1 == options_.substeps ? t1 : t0 + (k + 1) * h;
          // One step to tb; after an event, one more from the event to tb (checked again).
          while (t < tb) {
            const double ta = t;
            const vector xa = state_.x;
            const integrators::StepStatus status = integ.step(rhs, t, state_.x, tb - t);
            if (status != integrators::StepStatus::ok) {
              state_.status = status;
              return Fault::integrator_failure;
            }
            t = tb;
            if (!has_guards || !guards_.any_crossing(ta, xa, t, state_.x, state_.mode, state_.time_events)) continue;
            // A fixed step keeps no record: the Hermite one from the ends (stepper.hpp).
            bool cut = false;
            double cut_at = t;
            if (handle_step(integrators::step_record(rhs, ta, xa, t, state_.x), events, cut, cut_at, observe) < 0)
              return Fault::event_overflow;
            if (cut) t = cut_at;
          }
        }
        return Fault::none;
      }
    }
  }
  static constexpr bool dense_output = integrators::DenseOutputStepper<Integrator>;
  static constexpr bool steps_across_ticks =
      integrators::AdaptiveStepper<Integrator, vector> && integrators::DenseOutputStepper<Integrator>;

  // ---- steps across ticks (LoopOptions::ticks_per_step > 1) -----------------------------
  // The tick times t_j = t_start + j tick, as advance() computes them.
  double tick_time(long j) const { return state_.t_start + static_cast<double>(j) * options_.tick; }

  // run_until's loop when a step may span several ticks. Between tick events the loop holds
  // what advance() holds at a tick start: state_.t = t_j, state_.bus evaluated at (t_j, x_j)
  // with the controller state of tick j, which the stages of every step read (the preview
  // filter reads its window ahead to the stage's tick). The integration time t and x run on;
  // a tick t_j inside an accepted step [ta, tb] is, in time order with the guards' crossings
  // on the same step: the update of tick j - 1 from its tick-start bus (advance()'s), then the
  // bus at (t_j, x(t_j)) from the step's dense output, then the observer. A crossing at or
  // before a tick is handled first (the old order: an event in the tick ending at t_j, then
  // the update). Ends at the tick where run_until's old loop ends, its update done and its
  // bus refreshed, with nothing observed there (as before); a failure puts x, the mode and
  // the bus back at the last tick event, like advance() does at its tick start.
  template <class Observer>
  Fault run_across_ticks(double t_end, Observer& observe) {
    if constexpr (!wiring_ok || !steps_across_ticks) {
      return Fault::integrator_failure;
    } else {
      const double t_last = t_end - 0.5 * options_.tick;
      if (!(state_.t < t_last)) return Fault::none;
      long n = state_.ticks + 1;  // the tick the old loop stops at (bounded by (t_end - t) / tick)
      while (tick_time(n) < t_last) ++n;
      Fault all = refresh_outputs();
      state_.faults |= all;
      notify_tick(observe, static_cast<const ClosedLoop&>(*this));
      x_tick_ = state_.x;
      mode_tick_ = state_.mode;
      scratch_time_only_valid_ = false;
      auto rhs = [this](double ts, const vector& x, vector& dx) {
        if (ts == state_.t && x == x_tick_) {  // the point the tick-start bus was computed at
          derivative_on(state_.bus, ts, x, dx);
          return;
        }
        const bool reuse = continuous_size == 0 && scratch_time_only_valid_ && ts == scratch_t_;
        evaluate_on(scratch_, ts, x, reuse);
        scratch_t_ = ts;
        scratch_time_only_valid_ = true;
        derivative_on(scratch_, ts, x, dx);
      };
      auto& integ = state_.integrator;
      integrators::restart(integ);
      const bool has_guards = guards_.count(state_.time_events) > 0;
      double t = state_.t;
      int events = 0;
      const auto fail = [&](Fault f) {
        state_.x = x_tick_;
        state_.mode = mode_tick_;
        all |= f;
        state_.faults |= f;
        return all;
      };
      const Breakpoints& bps = state_.breakpoints;
      int next_bp = 0;
      while (state_.ticks < n) {
        while (next_bp < bps.count && !(bps.t[static_cast<std::size_t>(next_bp)] > t)) ++next_bp;
        // Blocks of ticks_per_step ticks: the limit stays put until a step reaches it (an
        // implicit stepper divides the block evenly and keeps its factored matrix), and it is
        // never more than ticks_per_step ticks past the state's tick.
        const long per = options_.ticks_per_step;
        double t_limit = tick_time(std::min(n, (state_.ticks / per + 1) * per));
        const bool to_breakpoint = next_bp < bps.count && bps.t[static_cast<std::size_t>(next_bp)] < t_limit;
        if (to_breakpoint) t_limit = bps.t[static_cast<std::size_t>(next_bp)];
        if (!(t_limit > t)) {  // a tick at t still to handle (a step never leaves one behind)
          all |= tick_event(tick_time(state_.ticks + 1), integ.last_step(), t, n, observe);
          events = 0;
          continue;
        }
        const integrators::StepStatus status = integ.step(rhs, t, state_.x, t_limit);
        state_.status = status;
        if (status != integrators::StepStatus::ok) return fail(Fault::integrator_failure);
        if (to_breakpoint && t == t_limit) integrators::restart(integ);
        const record_type& r = integ.last_step();
        std::array<crossing_type, guard_set_type::max_guards> found;
        const int nf = has_guards ? guards_.crossings(r, state_.mode, state_.time_events,
                                                      options_.event_time_tolerance, found)
                                  : 0;
        int i = 0;
        while (state_.ticks < n) {
          const double tj = tick_time(state_.ticks + 1);
          if (tj <= t && (i >= nf || tj < found[static_cast<std::size_t>(i)].t)) {
            all |= tick_event(tj, r, t, n, observe);
            events = 0;
            continue;
          }
          if (i >= nf) break;
          const crossing_type& c = found[static_cast<std::size_t>(i++)];
          if (++events > options_.max_events_per_tick) return fail(Fault::event_overflow);
          if (guards_.cuts(c.guard)) {
            apply_event(c, observe);
            t = c.t;  // the rest of the step is integrated again from t,
            i = nf;   // its later crossings found again; a tick at t is still this step's
            continue;
          }
          report_witness(c, observe);
        }
      }
      return all;
    }
  }

  // The tick event at tj inside (or at the end tb of) the accepted step r.
  template <class Observer>
  Fault tick_event(double tj, const record_type& r, double tb, long n, Observer& observe) {
    controller_.update(state_.controller, state_.bus, state_.t, options_.tick);
    ++state_.ticks;
    const vector x_now = state_.x;
    x_tick_ = tj == tb ? x_now : r.interpolate(tj);
    mode_tick_ = state_.mode;
    state_.t = tj;
    state_.x = x_tick_;
    const Fault f = refresh_outputs();
    state_.faults |= f;
    scratch_time_only_valid_ = false;
    if (state_.ticks < n) notify_tick(observe, static_cast<const ClosedLoop&>(*this));
    state_.x = x_now;
    return f;
  }

  P plant_;
  guard_set_type guards_;  // the plant's guards, built once
  chain_type controller_;
  LoopOptions options_;
  State state_;
  mutable bus_type scratch_{};
  // scratch_ holds the time-only blocks' outputs at scratch_t_ for this tick's controller
  // state (reset at the start of every tick's integration).
  double scratch_t_ = 0.0;
  bool scratch_time_only_valid_ = false;
  // Steps across ticks: x and the mode at the last tick event (where state_.bus was computed).
  vector x_tick_ = vector::Zero();
  int mode_tick_ = 0;
};
}  // namespace monopod::sim
