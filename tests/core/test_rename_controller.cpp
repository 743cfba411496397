// Inserting a block on a signal with rename<>, blocks reached by type, Chain::prime and the
// embeddable Controller.
#include <doctest/doctest.h>

#include <monopod/integrators/rk4.hpp>
#include <monopod/laws/primitives.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace {
using namespace monopod;
MONOPOD_SIGNAL_TAG(tau_raw, "N", "torque before the limit");
using tau_raw_sig = signal<tau_raw, 1>;
MONOPOD_SIGNAL_TAG(source, "-", "a counter");
MONOPOD_SIGNAL_TAG(window_sum, "-", "sum of the last three source values");
using source_sig = signal<source, 1>;
using sum_sig = signal<window_sum, 1>;

// Publishes t (a plant-independent source).
struct Clock {
  using scalar = double;
  using inputs = signals<sig::t>;
  using outputs = signals<source_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<source_sig>(out) = get<sig::t>(in);
  }
};
// Sums a window of the last three inputs; asks for three ticks of warm-up.
struct Window3 {
  static constexpr std::string_view name = "window3";
  using scalar = double;
  using inputs = signals<source_sig>;
  using outputs = signals<sum_sig>;
  static constexpr bool direct_feedthrough = false;
  struct state {
    double w[3] = {0, 0, 0};
    int n = 0;
  };
  state initial_state() const { return {}; }
  int preroll_ticks() const { return 3; }
  template <class In, class Out>
  void output(const state& s, const In&, Out& out, double) const {
    get<sum_sig>(out) = s.w[0] + s.w[1] + s.w[2];
  }
  template <class In>
  void update(state& s, const In& in, double, double) const {
    s.w[s.n % 3] = get<source_sig>(in);
    ++s.n;
  }
};
// Reads the plant: must be left alone by prime().
struct TickCounter {
  using scalar = double;
  using inputs = signals<sig::q<1>>;
  using outputs = signals<>;
  static constexpr bool direct_feedthrough = true;
  struct state {
    int n = 0;
  };
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In&, Out&, double) const {}
  template <class In>
  void update(state& s, const In&, double, double) const {
    ++s.n;
  }
};
inline auto laws_free_chain() { return Clock{} | Window3{} | TickCounter{}; }
}  // namespace

TEST_CASE("a torque limit inserted between a law and the plant by renaming the law's output") {
  // Without rename, PdLaw | Saturation<tau, tau> is a duplicate output (a failtest).
  auto controller = rename<sig::tau<1>, tau_raw>(toy::PdLaw{}) | Saturation<tau_raw_sig, sig::tau<1>>{-2.0, 2.0};
  using C = decltype(controller);
  static_assert(std::is_same_v<C::outputs, signals<tau_raw_sig, sig::tau<1>>>);
  sim::ClosedLoop loop{toy::DampedOscillator{}, controller, integrators::Rk4<2>{}, {1e-3, sim::ControllerEvaluation::zero_order_hold, 1}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  loop.step();
  CHECK(get<tau_raw_sig>(loop.bus()) == doctest::Approx(12.0));  // kp (r - q) at rest, r = 1
  CHECK(get<sig::tau<1>>(loop.bus()) == 2.0);                     // the limit
  // The plant moved under 2 N, not 12 N: x = 2 / m * t^2 / 2 to first order.
  CHECK(loop.state().x(0) == doctest::Approx(1e-6).epsilon(1e-3));
}

TEST_CASE("Saturation never passes a NaN on") {
  auto c = as_chain(Saturation<tau_raw_sig, sig::tau<1>>{-2.0, 2.0});
  auto s = c.initial_state();
  bus<double, tau_raw_sig, sig::tau<1>> b;
  get<tau_raw_sig>(b) = std::nan("");
  c.evaluate(s, b, 0.0);
  CHECK(get<sig::tau<1>>(b) == 0.0);
}

TEST_CASE("blocks and their states are reached by type") {
  auto c = Clock{} | Window3{} | TickCounter{};
  auto s = c.initial_state();
  CHECK(c.block<Window3>().preroll_ticks() == 3);
  decltype(c)::state_of<TickCounter>(s).n = 7;
  CHECK(std::get<2>(s.blocks).n == 7);
}

TEST_CASE("blocks and their states are reached by name") {
  auto c = Clock{} | Window3{} | TickCounter{};
  auto s = c.initial_state();
  CHECK(c.named<"window3">().preroll_ticks() == 3);
  decltype(c)::named_state<"window3">(s).n = 5;
  CHECK(std::get<1>(s.blocks).n == 5);
  Controller ctrl{laws_free_chain(), 0.1};
  CHECK(ctrl.named<"window3">().preroll_ticks() == 3);
}

TEST_CASE("prime warms up the plant-independent blocks only, ending at t0") {
  auto c = Clock{} | Window3{} | TickCounter{};
  static_assert(decltype(c)::plant_independent[0] && decltype(c)::plant_independent[1] &&
                !decltype(c)::plant_independent[2]);
  CHECK(c.preroll_ticks() == 3);
  auto s = c.initial_state();
  bus<double, sig::t, sig::q<1>, source_sig, sum_sig> b;
  c.prime(s, b, 1.0, 0.1);
  // Window3 saw t = 0.7, 0.8, 0.9: the window is full at t0 = 1.0.
  CHECK(std::get<1>(s.blocks).n == 3);
  get<sig::t>(b) = 1.0;
  c.evaluate(s, b, 1.0);
  CHECK(get<sum_sig>(b) == doctest::Approx(2.4));
  CHECK(std::get<2>(s.blocks).n == 0);  // reads the plant: untouched
}

TEST_CASE("Controller: initialize primes, tick evaluates then advances, time does not drift") {
  Controller ctrl{Clock{} | Window3{} | TickCounter{}, 0.1};
  ctrl.initialize(1.0);
  ctrl.input<sig::q<1>>() = 0.5;
  ctrl.tick();
  CHECK(ctrl.output<sum_sig>() == doctest::Approx(2.4));
  CHECK(ctrl.time() == doctest::Approx(1.1));
  for (int k = 0; k < 1000000; ++k) ctrl.tick();
  CHECK(ctrl.time() == 1.0 + 1000001 * 0.1);  // t0 + k tick, no running sum
  auto copy = ctrl;
  copy.tick();
  ctrl.tick();
  CHECK(copy.output<sum_sig>() == ctrl.output<sum_sig>());
  CHECK(ctrl.state_of<TickCounter>().n == 1000002);
}

TEST_CASE("Switch: the second branch drives the outputs from its time on, both states advance") {
  auto sw = switch_at(0.5, toy::PdLaw{12.0, 3.0, 1.0} | UnitDelay<sig::tau<1>>{}, toy::PdLaw{12.0, 3.0, 0.0} | UnitDelay<sig::tau<1>>{});
  using Sw = decltype(sw);
  static_assert(std::is_same_v<Sw::inputs, signals<sig::q<1>, sig::dq<1>>> && Sw::direct_feedthrough);
  sim::ClosedLoop loop{toy::DampedOscillator{}, sw, integrators::Rk4<2>{}, {1e-2, sim::ControllerEvaluation::zero_order_hold, 1}};
  loop.add_time_event("switch", 0.5);
  loop.reset(0.0, Vec<double, 2>::Zero());
  loop.run_until(0.5);
  const double q = loop.state().x(0), dq = loop.state().x(1);
  loop.step();  // first tick of the second branch: reference 0
  using D = UnitDelay<sig::tau<1>>::delayed_signal;
  CHECK(get<sig::tau<1>>(loop.bus()) == doctest::Approx(-12.0 * q - 3.0 * dq));
  // The first branch's delay advanced too while the second drove (both states update).
  const auto& st = std::get<0>(loop.state().controller.blocks);
  CHECK(std::get<1>(st.first.blocks).previous == std::get<1>(st.second.blocks).previous);
  CHECK(get<D>(loop.bus()) != 0.0);
}
