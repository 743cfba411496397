// Composition: signal lists of a chain, evaluation order, unit delay, bus access.
#include <doctest/doctest.h>

#include <type_traits>

#include <monopod/monopod.hpp>

#include <monopod/robots/toy/damped_oscillator.hpp>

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
