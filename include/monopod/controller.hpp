// Controller<Chain>: a composed chain as a sampled controller, for embedding in a
// real-time loop (firmware) or a simulation of one.
//
//     auto ctrl = monopod::Controller{laws::icra_balance(robot, schedule, tick), tick};
//     ctrl.initialize(t0);                       // states reset, preview window primed
//     each period:
//       ctrl.input<sig::q<3>>() = q;  ctrl.input<sig::dq<3>>() = dq;   // sensors
//       ctrl.tick();                             // evaluate at t, then advance one period
//       apply(ctrl.output<sig::tau3>());        // command computed from this tick's sensors
// or tick(sensors) with any bus holding the inputs. Blocks are reached by type:
// ctrl.block<laws::PreviewFilter<2048>>(), ctrl.state_of<...>(), or by name:
// ctrl.named<"preview_filter">().
//
// What it holds: the chain (immutable), its discrete state, time, the bus of (time, every
// input the chain reads from outside, every output) and the OR of every fault signal the
// chain writes this tick (faults()). Copyable; a copy continues bit-identically. tick() is
// allocation-free, exception-free and bounded. Blocks with continuous state need an
// integrator and belong in sim::ClosedLoop; a sampled controller holds discrete blocks only.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include <monopod/compose.hpp>

namespace monopod {

namespace check {
template <class Chain>
struct sampled_controller_has_no_continuous_state {
  static constexpr bool value = false;
};
template <class Controller, class Sig>
struct controller_reads_signal {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
template <class List>
struct without_time;
template <class... Sigs>
struct without_time<signals<Sigs...>> {
  using type = typename subtract_unique<signals<Sigs...>, signals<sig::t>>::type;
};
template <class S, class List>
struct bus_from;
template <class S, class... Sigs>
struct bus_from<S, signals<Sigs...>> {
  using type = bus<S, Sigs...>;
};
template <class T>
struct is_fault_signal : std::false_type {};
template <class Tag>
struct is_fault_signal<fault_signal<Tag>> : std::true_type {};
}  // namespace detail

template <class ChainOrBlock>
class Controller {
 public:
  using chain_type = decltype(as_chain(std::declval<ChainOrBlock>()));
  using scalar = typename chain_type::scalar;
  static_assert(chain_type::continuous_size == 0 ||
                    check::sampled_controller_has_no_continuous_state<chain_type>::value,
                "monopod: Controller: a sampled controller holds discrete blocks only; run blocks "
                "with continuous state in sim::ClosedLoop");
  // The signals it reads from outside (sensors; time is supplied by the controller).
  using inputs = typename detail::without_time<typename chain_type::inputs>::type;
  using outputs = typename chain_type::outputs;
  using bus_type = typename detail::bus_from<
      scalar, typename monopod::detail::concat<signals<sig::t>, inputs, outputs>::type>::type;

  Controller(ChainOrBlock chain, double tick) : chain_{as_chain(std::move(chain))}, tick_{tick} {
    if (!(tick > 0.0) || !(tick < 1e300))
      throw std::invalid_argument("tick = " + std::to_string(tick) + ", should be a finite number > 0 (s)");
    state_ = chain_.initial_state();
  }

  // Resets every block to its initial state at time t0 and primes the plant-independent
  // part (the command and the preview window: Chain::prime). Not real-time: O(window).
  void initialize(double t0) {
    state_ = chain_.initial_state();
    bus_ = bus_type{};
    t0_ = t0;
    t_ = t0;
    ticks_ = 0;
    faults_ = Fault::none;
    chain_.prime(state_, bus_, t0, tick_);
  }

  // Sensor values for the next tick, by signal.
  template <class Sig>
  value_t<Sig, scalar>& input() noexcept {
    static_assert(monopod::detail::list_has_tag<typename Sig::tag, inputs>::value ||
                      check::controller_reads_signal<Controller, Sig>::value,
                  "monopod: Controller: the chain does not read this signal");
    return get<Sig>(bus_);
  }
  // A value the last tick computed (any chain output).
  template <class Sig>
  const value_t<Sig, scalar>& output() const noexcept {
    return get<Sig>(bus_);
  }

  // Evaluates the chain at the current time on the inputs set, then advances its discrete
  // state by one period. Returns the faults the chain's status signals report this tick.
  Fault tick() noexcept {
    get<sig::t>(bus_) = t_;
    chain_.evaluate(state_, bus_, t_);
    chain_.update(state_, bus_, t_, tick_);
    faults_ = collect_faults(outputs{});
    ++ticks_;
    t_ = tick_start_time(ticks_);
    return faults_;
  }
  // The same, copying the inputs by signal from `sensors` (any bus that holds them).
  template <class Sensors>
  Fault tick(const Sensors& sensors) noexcept {
    copy_inputs(sensors, inputs{});
    return tick();
  }

  [[nodiscard]] double time() const noexcept { return t_; }
  [[nodiscard]] double period() const noexcept { return tick_; }
  [[nodiscard]] long ticks() const noexcept { return ticks_; }
  [[nodiscard]] Fault faults() const noexcept { return faults_; }
  [[nodiscard]] const bus_type& bus() const noexcept { return bus_; }
  [[nodiscard]] const chain_type& chain() const noexcept { return chain_; }
  [[nodiscard]] const typename chain_type::state& state() const noexcept { return state_; }
  template <class B>
  [[nodiscard]] const B& block() const noexcept {
    return chain_.template block<B>();
  }
  template <class B>
  [[nodiscard]] auto& state_of() noexcept {
    return chain_type::template state_of<B>(state_);
  }
  template <fixed_string Name>
  [[nodiscard]] const auto& named() const noexcept {
    return chain_.template named<Name>();
  }

 private:
  // Times are t0 + k tick, not a running sum, so they do not drift over long runs.
  double tick_start_time(long k) const noexcept { return t0_ + static_cast<double>(k) * tick_; }

  template <class... Sigs>
  Fault collect_faults(signals<Sigs...>) const noexcept {
    Fault f = Fault::none;
    (
        [&] {
          if constexpr (detail::is_fault_signal<Sigs>::value) f |= get<Sigs>(bus_);
        }(),
        ...);
    return f;
  }
  template <class Sensors, class... Sigs>
  void copy_inputs(const Sensors& s, signals<Sigs...>) noexcept {
    ((get<Sigs>(bus_) = get<Sigs>(s)), ...);
  }

  chain_type chain_;
  double tick_;
  typename chain_type::state state_{};
  bus_type bus_{};
  double t_ = 0.0, t0_ = 0.0;
  long ticks_ = 0;
  Fault faults_ = Fault::none;
};

}  // namespace monopod
