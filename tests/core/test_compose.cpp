// Composition: signal lists of a chain, evaluation order, unit delay, bus access.
#include <doctest/doctest.h>

#include <type_traits>

#include <monopod/laws/primitives.hpp>
#include <monopod/monopod.hpp>

#include <monopod/robots/toy/damped_oscillator.hpp>

#include "euler.hpp"

namespace {
using namespace monopod;
MONOPOD_SIGNAL_TAG(doubled, "-", "twice the input");
MONOPOD_SIGNAL_TAG(source, "-", "a counter");
using doubled_sig = signal<doubled, 1>;
using source_sig = signal<source, 1>;

// Counts ticks; output is its state (no feedthrough).
struct Counter {
  using scalar = double;
  using inputs = signals<>;
  using outputs = signals<source_sig>;
  static constexpr bool direct_feedthrough = false;
  struct state {
    double n = 0;
  };
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state& s, const In&, Out& out, double) const {
    get<source_sig>(out) = s.n;
  }
  template <class In>
  void update(state& s, const In&, double, double) const {
    s.n += 1;
  }
};
// Doubles the delayed torque: reads a signal produced by a later, stateful block.
struct Doubler {
  using scalar = double;
  using inputs = signals<source_sig>;
  using outputs = signals<doubled_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<doubled_sig>(out) = 2 * get<source_sig>(in);
  }
};
}  // namespace

TEST_CASE("a chain's outputs are every block output and its inputs the rest, once each") {
  auto c = toy::PdLaw{} | UnitDelay<sig::tau<1>>{};
  using C = decltype(c);
  static_assert(std::is_same_v<C::outputs, signals<sig::tau<1>, UnitDelay<sig::tau<1>>::delayed_signal>>);
  static_assert(std::is_same_v<C::inputs, signals<sig::q<1>, sig::dq<1>>>);
  CHECK(C::size == 2);
  auto c3 = c | Counter{};
  CHECK(decltype(c3)::size == 3);  // flat, not nested
}

TEST_CASE("a block may read a later block's output when that block has no feedthrough") {
  // Doubler comes first but reads Counter's output: Counter is evaluated in the first pass.
  auto c = Doubler{} | Counter{};
  auto s = c.initial_state();
  bus<double, source_sig, doubled_sig> b;
  for (int k = 0; k < 3; ++k) {
    c.evaluate(s, b, 0.0);
    CHECK(get<source_sig>(b) == doctest::Approx(k));
    CHECK(get<doubled_sig>(b) == doctest::Approx(2 * k));
    c.update(s, b, 0.0, 1.0);
  }
}

TEST_CASE("UnitDelay outputs the previous tick's input") {
  auto c = toy::PdLaw{} | UnitDelay<sig::tau<1>>{};
  auto s = c.initial_state();
  using D = UnitDelay<sig::tau<1>>::delayed_signal;
  bus<double, sig::q<1>, sig::dq<1>, sig::tau<1>, D> b;
  get<sig::dq<1>>(b) = 0.0;
  double previous = 0.0;
  for (int k = 0; k < 4; ++k) {
    get<sig::q<1>>(b) = 0.1 * k;
    c.evaluate(s, b, 0.0);
    CHECK(get<D>(b) == doctest::Approx(previous));
    previous = get<sig::tau<1>>(b);
    CHECK(previous == doctest::Approx(12.0 * (1.0 - 0.1 * k)));
    c.update(s, b, 0.0, 1.0);
  }
}

TEST_CASE("bus values are reached by tag and default to zero") {
  bus<double, sig::q<3>, sig::tau<1>> b;
  CHECK(get<sig::q<3>>(b).norm() == 0.0);
  get<sig::q<3>>(b) << 1, 2, 3;
  get<sig::tau<1>>(b) = 4;
  const auto& cb = b;
  CHECK(get<sig::q<3>>(cb)(2) == 3.0);
  CHECK(get<sig::tau<1>>(cb) == 4.0);
  static_assert(decltype(b)::has<sig::tau<1>> && !decltype(b)::has<sig::dq<3>>);
}

TEST_CASE("Constant publishes its value and reads nothing") {
  auto c = as_chain(Constant<sig::q<3>>{Eigen::Vector3d(1, 2, 3)});
  auto s = c.initial_state();
  bus<double, sig::q<3>> b;
  c.evaluate(s, b, 0.0);
  CHECK(get<sig::q<3>>(b) == Eigen::Vector3d(1, 2, 3));
  static_assert(decltype(c)::inputs::count == 0 && !decltype(c)::direct_feedthrough);
}

namespace {
MONOPOD_SIGNAL_TAG(scaled, "m", "three times q");
MONOPOD_SIGNAL_TAG(shifted, "m", "scaled q plus one");
MONOPOD_SIGNAL_TAG(summed, "m", "scaled plus shifted");
using scaled_sig = signal<scaled, 1>;
using shifted_sig = signal<shifted, 1>;
using summed_sig = signal<summed, 1>;

// Src: y = 3 q, direct feedthrough (it reads the plant's q).
struct Src {
  using scalar = double;
  using inputs = signals<sig::q<1>>;
  using outputs = signals<scaled_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<scaled_sig>(out) = 3.0 * get<sig::q<1>>(in);
  }
};
// Use: y = x + 1 of Src's output, direct feedthrough.
struct Use {
  using scalar = double;
  using inputs = signals<scaled_sig>;
  using outputs = signals<shifted_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<shifted_sig>(out) = get<scaled_sig>(in) + 1.0;
  }
};
// Sum: reads both, so it must follow Use and Src wherever it is written.
struct Sum {
  using scalar = double;
  using inputs = signals<scaled_sig, shifted_sig>;
  using outputs = signals<summed_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<summed_sig>(out) = get<scaled_sig>(in) + get<shifted_sig>(in);
  }
};

// The oscillator's torque from the pair: tau = -shifted = -(3 q + 1).
struct TorqueFromShifted {
  using scalar = double;
  using inputs = signals<shifted_sig>;
  using outputs = signals<sig::tau<1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::tau<1>>(out) = -get<shifted_sig>(in);
  }
};

template <class Chain>
auto evaluate_at(const Chain& c, double q) {
  bus_of<double, typename detail::concat<signals<sig::q<1>>, typename Chain::outputs>::type> b{};
  get<sig::q<1>>(b) = q;
  // A stale value where each output lands: an evaluation out of order would read it.
  get<scaled_sig>(b) = -100.0;
  get<shifted_sig>(b) = -100.0;
  c.evaluate(c.initial_state(), b, 0.0);
  return b;
}
}  // namespace

TEST_CASE("the chain evaluates a block after the blocks it reads, whatever the written order") {
  const auto written = Src{} | Use{};
  const auto reversed = Use{} | Src{};
  static_assert(decltype(written)::wiring_ok && decltype(reversed)::wiring_ok);
  CHECK(decltype(written)::evaluation_order == std::array<std::size_t, 2>{0, 1});
  CHECK(decltype(reversed)::evaluation_order == std::array<std::size_t, 2>{1, 0});
  for (const double q : {0.0, 0.5, -2.0}) {
    const auto a = evaluate_at(written, q);
    const auto b = evaluate_at(reversed, q);
    CHECK(get<scaled_sig>(b) == get<scaled_sig>(a));
    CHECK(get<shifted_sig>(b) == get<shifted_sig>(a));
    CHECK(get<shifted_sig>(b) == doctest::Approx(3.0 * q + 1.0));
  }
  // Three blocks, written last-first: Sum reads both, Use reads Src.
  const auto three = Sum{} | Use{} | Src{};
  CHECK(decltype(three)::evaluation_order == std::array<std::size_t, 3>{2, 1, 0});
  bus_of<double, typename detail::concat<signals<sig::q<1>>, decltype(three)::outputs>::type> b{};
  get<sig::q<1>>(b) = 2.0;
  three.evaluate(three.initial_state(), b, 0.0);
  CHECK(get<summed_sig>(b) == doctest::Approx(6.0 + 7.0));
}

TEST_CASE("reversed blocks give the same closed loop as the written order") {
  // The oscillator's torque computed from the pair, written in and against its order.
  const auto forward = Src{} | Use{} | TorqueFromShifted{};
  const auto backward = TorqueFromShifted{} | Use{} | Src{};
  sim::ClosedLoop a{toy::DampedOscillator{}, forward, toy::Euler{}, {1e-3, sim::ControllerEvaluation::zero_order_hold, 1}};
  sim::ClosedLoop b{toy::DampedOscillator{}, backward, toy::Euler{}, {1e-3, sim::ControllerEvaluation::zero_order_hold, 1}};
  a.reset(0.0, Vec<double, 2>(0.3, 0.0));
  b.reset(0.0, Vec<double, 2>(0.3, 0.0));
  a.run_until(0.5);
  b.run_until(0.5);
  CHECK(a.plant_state()(0) != doctest::Approx(0.3));  // the torque moved the plant
  CHECK(b.plant_state() == a.plant_state());
  CHECK(get<shifted_sig>(b.bus()) == get<shifted_sig>(a.bus()));
}
