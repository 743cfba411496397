// The closed-loop runner on the toy pipeline: accuracy against the closed form, zero-order
// hold against continuous mode, copy semantics and faults.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/monopod.hpp>

#include <monopod/robots/toy/damped_oscillator.hpp>

namespace {
using namespace monopod;

// Closed form of m x'' + (c + kd) x' + (k + kp) x = kp r from rest at 0.
double exact_position(const toy::DampedOscillator& p, const toy::PdLaw& l, double t) {
  const double c = p.c + l.kd, k = p.k + l.kp;
  const double x_ss = l.kp * l.reference / k;
  const double sigma = c / (2 * p.m), wd = std::sqrt(k / p.m - sigma * sigma);
  return x_ss - x_ss * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
}

auto make_loop(sim::ControllerEvaluation evaluation, double tick, int substeps) {
  sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, integrators::Rk4<2>{}, {tick, evaluation, substeps}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  return loop;
}
}  // namespace

TEST_CASE("continuous mode follows the closed-form closed loop to RK4 accuracy") {
  auto loop = make_loop(sim::ControllerEvaluation::continuous, 1e-3, 1);
  loop.run_until(3.0);
  CHECK(loop.state().t == doctest::Approx(3.0));
  CHECK(loop.state().ticks == 3000);
  const double err = std::abs(loop.state().x(0) - exact_position({}, {}, 3.0));
  MESSAGE("continuous RK4 h=1e-3 error at 3 s: " << err);
  CHECK(err < 1e-9);
}

TEST_CASE("zero-order hold differs from continuous by O(tick) and converges as tick shrinks") {
  auto err_at = [](double tick) {
    auto loop = make_loop(sim::ControllerEvaluation::zero_order_hold, tick, 4);
    loop.run_until(3.0);
    return std::abs(loop.state().x(0) - exact_position({}, {}, 3.0));
  };
  const double e1 = err_at(1e-2), e2 = err_at(5e-3);
  MESSAGE("ZOH errors: tick 1e-2 -> " << e1 << ", 5e-3 -> " << e2);
  CHECK(e1 > 1e-5);              // holding the input is visibly not continuous
  CHECK(e1 / e2 == doctest::Approx(2.0).epsilon(0.15));  // first order in the tick
}

TEST_CASE("a copied loop is an independent simulation") {
  auto a = make_loop(sim::ControllerEvaluation::continuous, 1e-3, 1);
  a.run_until(0.5);
  auto b = a;
  a.run_until(1.0);
  CHECK(b.state().t == doctest::Approx(0.5));
  b.run_until(1.0);
  CHECK(b.state().x(0) == a.state().x(0));
}

TEST_CASE("a non-finite controller output is zeroed and flagged, not passed to the plant") {
  sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{std::numeric_limits<double>::quiet_NaN(), 3.0, 1.0},
                       integrators::Rk4<2>{}, {1e-3, sim::ControllerEvaluation::zero_order_hold, 1}};
  loop.reset(0.0, Vec<double, 2>{0.1, 0.0});
  const Fault f = loop.step();
  CHECK(f == Fault::nonfinite_output);
  CHECK(loop.state().x.allFinite());
  CHECK(get<sig::tau<1>>(loop.bus()) == 0.0);
}

TEST_CASE("bad loop options are rejected with the value named") {
  CHECK_THROWS_WITH_AS(make_loop(sim::ControllerEvaluation::continuous, -1.0, 1), "tick = -1.000000, should be a finite number > 0 (s)",
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(make_loop(sim::ControllerEvaluation::continuous, 1e-3, 0), "substeps = 0, should be >= 1", std::invalid_argument);
}


namespace {
// The oscillator with a derivative that turns NaN from t = 0.0105 s on.
struct FailingPlant : toy::DampedOscillator {
  template <class In>
  void derivative(double t, const Vec<double, 2>& x, const In& u, Vec<double, 2>& dx) const {
    toy::DampedOscillator::derivative(t, x, u, dx);
    if (t > 0.0105) dx(1) = std::numeric_limits<double>::quiet_NaN();
  }
};
}  // namespace

TEST_CASE("an integrator failure stops the run with time, plant and controller at the tick start") {
  sim::ClosedLoop loop{FailingPlant{}, toy::PdLaw{}, integrators::Rk4<2>{}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  const Fault f = loop.run_until(0.1);
  CHECK(f == Fault::integrator_failure);
  CHECK(loop.state().t == doctest::Approx(0.010));  // the tick [0.010, 0.011] failed
  CHECK(loop.state().ticks == 10);
  CHECK(loop.state().x.allFinite());
  CHECK(loop.state().x(0) == doctest::Approx(exact_position({}, {}, 0.010)).epsilon(1e-9));
}

// ---- steps across ticks (LoopOptions::ticks_per_step) ------------------------------------
namespace {
struct TickTimes {
  std::vector<double> t;
  template <class L>
  void on_tick(const L& l) {
    t.push_back(l.state().t);
    CHECK(get<sig::t>(l.bus()) == l.state().t);  // the bus is the tick's, evaluated at its time
  }
};
template <class Integrator>
auto across_loop(Integrator integ, int ticks_per_step) {
  sim::LoopOptions o{1e-3, sim::ControllerEvaluation::continuous, 1};
  o.ticks_per_step = ticks_per_step;
  sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, std::move(integ), o};
  loop.reset(0.0, Vec<double, 2>::Zero());
  return loop;
}
}  // namespace

TEST_CASE_TEMPLATE("steps across ticks: the same closed loop and tick sequence in fewer steps", Integrator,
                   integrators::DormandPrince54<2>, integrators::ImplicitTrapezoidal<2>) {
  integrators::AdaptiveOptions io;
  io.rtol = 1e-8;
  io.atol = 1e-10;
  auto per_tick = across_loop(Integrator{io}, 1);
  auto across = across_loop(Integrator{io}, 16);
  TickTimes a, b;
  per_tick.run_until(3.0, a);
  across.run_until(3.0, b);
  // The run ends where the old stepping ends, at the same tick, with every tick observed at
  // its own time t_start + k tick.
  CHECK(across.state().ticks == per_tick.state().ticks);
  CHECK(across.state().t == per_tick.state().t);
  REQUIRE(b.t.size() == a.t.size());
  for (std::size_t k = 0; k < a.t.size(); ++k) CHECK(b.t[k] == a.t[k]);
  const double exact = exact_position({}, {}, 3.0);
  const double e_tick = std::abs(per_tick.state().x(0) - exact), e_across = std::abs(across.state().x(0) - exact);
  const long n_tick = per_tick.integrator().stats().accepted, n_across = across.integrator().stats().accepted;
  MESSAGE("error at 3 s: per tick " << e_tick << " (" << n_tick << " steps, " << per_tick.integrator().stats().rhs_evals
                                    << " f), across ticks " << e_across << " (" << n_across << " steps, "
                                    << across.integrator().stats().rhs_evals << " f)");
  CHECK(e_across < 1e-6);  // x ~ 0.5: the tolerance's scale
  CHECK(n_across < n_tick);
  // The tick-start bus at the end is the one the old stepping leaves (same t, x to the tolerance).
  CHECK(get<sig::t>(across.bus()) == get<sig::t>(per_tick.bus()));
}

TEST_CASE("steps across ticks: a run split in two continues like one run; a copy replays bit-identically") {
  auto one = across_loop(integrators::DormandPrince54<2>{}, 8);
  one.run_until(1.0);
  auto copy = one;
  one.run_until(2.0);
  copy.run_until(2.0);
  CHECK(copy.state().x == one.state().x);
  CHECK(copy.state().ticks == 2000);
  // step() after a run across ticks advances one tick the old way, from the same invariant.
  const long ticks = one.state().ticks;
  CHECK(one.step() == Fault::none);
  CHECK(one.state().ticks == ticks + 1);
  CHECK(one.state().t == doctest::Approx(2.001).epsilon(1e-14));
}

TEST_CASE("steps across ticks: options are validated") {
  sim::LoopOptions o{1e-3, sim::ControllerEvaluation::continuous, 1};
  o.ticks_per_step = 0;
  CHECK_THROWS_WITH_AS(o.validate(), "ticks_per_step = 0, should be >= 1", std::invalid_argument);
  o.ticks_per_step = 4;
  o.evaluation = sim::ControllerEvaluation::zero_order_hold;
  CHECK_THROWS_WITH_AS(o.validate(),
                       "ticks_per_step = 4, should be 1 with a zero-order-hold controller (its input jumps at every tick)",
                       std::invalid_argument);
  o.evaluation = sim::ControllerEvaluation::continuous;
  CHECK_THROWS_WITH_AS((sim::ClosedLoop{toy::DampedOscillator{}, toy::PdLaw{}, integrators::Rk4<2>{}, o}),
                       "ticks_per_step = 4, should be 1 with a stepper that is not adaptive or has no dense output",
                       std::invalid_argument);
}

TEST_CASE("steps across ticks: a breakpoint ends a step there and restarts the integrator") {
  auto plain = across_loop(integrators::DormandPrince54<2>{}, 16);
  auto with = across_loop(integrators::DormandPrince54<2>{}, 16);
  with.add_breakpoint(0.5005);
  with.add_breakpoint(0.2);
  CHECK_THROWS_AS(with.add_breakpoint(std::numeric_limits<double>::infinity()), std::invalid_argument);
  REQUIRE(with.state().breakpoints.count == 2);
  CHECK(with.state().breakpoints.t[0] == 0.2);  // kept sorted
  plain.run_until(1.0);
  with.run_until(1.0);
  // One step more for each breakpoint at least, and the same closed loop to the tolerance.
  CHECK(with.integrator().stats().accepted >= plain.integrator().stats().accepted + 1);
  CHECK(with.state().x(0) == doctest::Approx(plain.state().x(0)).epsilon(1e-5));
}
