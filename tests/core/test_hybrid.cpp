// A toy hybrid plant (a bouncing ball with a restitution reset) and a continuous-state block
// (a first-order observer), added in this file alone: the core's hybrid runner and the
// joined continuous state, against closed forms.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/primitives/constant.hpp>
#include <monopod/monopod.hpp>

namespace {
using namespace monopod;
MONOPOD_SIGNAL_TAG(height, "m", "ball height");
MONOPOD_SIGNAL_TAG(height_hat, "m", "observed height");
using height_sig = signal<height, 1>;
using height_hat_sig = signal<height_hat, 1>;
MONOPOD_SIGNAL_TAG(idle, "-", "output of a block that does nothing");
// A chain needs one block: a ball with no controller gets an idle source.
using Idle = Constant<signal<idle, 1>>;
constexpr double g = 9.81;

// y'' = -g; at y = 0 falling, v -> -e v. Mode counts the impacts (a discrete state that
// only the reset changes). State (y, v). Output: the height.
struct BouncingBall {
  using scalar = double;
  static constexpr int state_size = 2;
  using inputs = signals<>;
  using outputs = signals<height_sig>;
  using X = Vec<double, 2>;
  double restitution = 0.8;

  struct Impact {
    static constexpr const char* name = "impact";
    static constexpr integrators::Direction direction = integrators::Direction::falling;
    double e;
    double value(double, const X& x) const { return x(0); }
    void reset(double, X& x, int& mode) const {
      x(1) = -e * x(1);
      ++mode;
    }
  };
  // A witness: the apex (v crosses 0 going down), located and reported, nothing jumps.
  struct Apex {
    static constexpr const char* name = "apex";
    static constexpr integrators::Direction direction = integrators::Direction::falling;
    double value(double, const X& x) const { return x(1); }
  };
  auto guards() const { return std::tuple{Impact{restitution}, Apex{}}; }

  template <class In>
  void derivative(double, const X& x, int, const In&, X& dx) const {
    dx << x(1), -g;
  }
  template <class Out>
  void output(double, const X& x, int, Out& y) const {
    get<height_sig>(y) = x(0);
  }
};

// z' = a (y - z): a first-order observer of the height, its estimate its continuous state.
struct FirstOrderObserver {
  using scalar = double;
  using inputs = signals<height_sig>;
  using outputs = signals<height_hat_sig>;
  static constexpr bool direct_feedthrough = false;
  static constexpr int continuous_size = 1;
  struct state {};
  double a = 5.0;    // 1/s
  double z0 = 0.0;   // m
  state initial_state() const { return {}; }
  Vec<double, 1> initial_continuous() const { return Vec<double, 1>::Constant(z0); }
  template <class In, class Out>
  void output(const state&, const Vec<double, 1>& z, const In&, Out& out, double) const {
    get<height_hat_sig>(out) = z(0);
  }
  template <class In>
  void derivative(const state&, const Vec<double, 1>& z, const In& in, Vec<double, 1>& dz, double) const {
    dz(0) = a * (get<height_sig>(in) - z(0));
  }
};

// Records every event the loop reports.
struct EventRecorder {
  std::vector<double> t;
  std::vector<std::string> name;
  std::vector<double> v_before, v_after;
  std::vector<int> mode_after;
  template <class L>
  void on_tick(const L&) {}
  template <class L, class E>
  void on_event(const L&, const E& e) {
    t.push_back(e.t);
    name.emplace_back(e.name);
    v_before.push_back(e.x_before(1));
    v_after.push_back(e.x_after(1));
    mode_after.push_back(e.mode_after);
  }
};

// Impact times of a ball dropped from rest at h0: t1 = sqrt(2 h0 / g), then flights of
// 2 v_k / g with v_k = e^k v1.
std::vector<double> impact_times(double h0, double e, int n) {
  std::vector<double> t{std::sqrt(2 * h0 / g)};
  double v = g * t[0];
  for (int k = 1; k < n; ++k) {
    v *= e;
    t.push_back(t.back() + 2 * v / g);
  }
  return t;
}

template <class Integrator>
EventRecorder drop(Integrator integ, double t_end, sim::LoopOptions o = {1e-2, sim::ControllerEvaluation::continuous, 1}) {
  sim::ClosedLoop loop{BouncingBall{}, Idle{}, std::move(integ), o};
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  EventRecorder rec;
  loop.run_until(t_end, rec);
  return rec;
}
}  // namespace

TEST_CASE("a bouncing ball: impacts located to round-off and reset by restitution") {
  // Free flight is quadratic in t: the cubic Hermite interpolant and RK4 are exact, so the
  // located times agree with the closed form to the root finder's tolerance.
  const auto exact = impact_times(1.0, 0.8, 4);
  for (int which = 0; which < 2; ++which) {
    const EventRecorder rec = which == 0 ? drop(integrators::Rk4<2>{}, 2.5) : drop(integrators::DormandPrince54<2>{}, 2.5);
    std::vector<double> impacts;
    for (std::size_t i = 0; i < rec.t.size(); ++i)
      if (rec.name[i] == "impact") {
        impacts.push_back(rec.t[i]);
        CHECK(rec.v_after[i] == doctest::Approx(-0.8 * rec.v_before[i]).epsilon(1e-12));
        CHECK(rec.mode_after[i] == static_cast<int>(impacts.size()));
      }
    REQUIRE(impacts.size() >= 4);
    for (int k = 0; k < 4; ++k) CHECK(std::abs(impacts[static_cast<std::size_t>(k)] - exact[static_cast<std::size_t>(k)]) < 1e-10);
  }
}

// DormandPrince54 without its dense output: an adaptive stepper that keeps no record of
// its last step, so the loop builds the cubic Hermite one from the step's end points.
struct WithoutDenseOutput {
  static constexpr bool adaptive = true;
  static constexpr int size = 2;
  integrators::DormandPrince54<2> inner;
  template <class F>
  integrators::StepStatus step(F& f, double& t, Vec<double, 2>& x, double t_limit) {
    return inner.step(f, t, x, t_limit);
  }
  void reset() { inner.reset(); }
};
static_assert(integrators::AdaptiveStepper<WithoutDenseOutput, Vec<double, 2>>);
static_assert(!integrators::DenseOutputStepper<WithoutDenseOutput>);

TEST_CASE("an adaptive stepper without dense output gets its events located on the same interpolant") {
  const EventRecorder with = drop(integrators::DormandPrince54<2>{}, 2.5);
  const EventRecorder without = drop(WithoutDenseOutput{}, 2.5);
  REQUIRE(with.t.size() >= 4);
  REQUIRE(without.t.size() == with.t.size());
  const auto exact = impact_times(1.0, 0.8, 4);
  int impacts = 0;
  for (std::size_t i = 0; i < with.t.size(); ++i) {
    CHECK(without.name[i] == with.name[i]);
    CHECK(std::abs(without.t[i] - with.t[i]) < 1e-12);
    if (with.name[i] == "impact" && impacts < 4)
      CHECK(std::abs(without.t[i] - exact[static_cast<std::size_t>(impacts++)]) < 1e-10);
  }
  CHECK(impacts == 4);
}

TEST_CASE("a witness guard is reported and changes nothing") {
  const EventRecorder rec = drop(integrators::DormandPrince54<2>{}, 1.0);
  // After the first impact (v1 = g t1) the apex comes v1 e / g later.
  const double t1 = std::sqrt(2 / g), apex = t1 + 0.8 * g * t1 / g;
  bool seen = false;
  for (std::size_t i = 0; i < rec.t.size(); ++i)
    if (rec.name[i] == "apex") {
      seen = true;
      CHECK(rec.t[i] == doctest::Approx(apex).epsilon(1e-10));
      CHECK(rec.v_after[i] == rec.v_before[i]);
    }
  CHECK(seen);
}

TEST_CASE("a Zeno ball ends in event_overflow, not a hang") {
  // The impacts accumulate at t1 (1 + e) / (1 - e) = 4.07 s for e = 0.8; one tick of 0.5 s
  // around it holds more than max_events_per_tick impacts.
  sim::LoopOptions o{0.5, sim::ControllerEvaluation::continuous, 1};
  o.max_events_per_tick = 8;
  integrators::AdaptiveOptions io;
  io.h_min = 1e-14;
  sim::ClosedLoop loop{BouncingBall{}, Idle{}, integrators::DormandPrince54<2>{io}, o};
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  const Fault f = loop.run_until(10.0);
  CHECK((static_cast<unsigned>(f) & static_cast<unsigned>(Fault::event_overflow | Fault::integrator_failure)) != 0u);
  CHECK(loop.state().t < 4.1);  // stopped at the accumulation point, state left at a tick start
  CHECK(loop.state().x.allFinite());
}

TEST_CASE("time events are located like guards and reported with their name") {
  sim::ClosedLoop loop{BouncingBall{}, Idle{}, integrators::DormandPrince54<2>{}, {1e-2, sim::ControllerEvaluation::continuous, 1}};
  loop.add_time_event("switch", 0.123456789);
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  EventRecorder rec;
  loop.run_until(0.3, rec);
  REQUIRE(rec.name.size() == 1);
  CHECK(rec.name[0] == "switch");
  CHECK(rec.t[0] == doctest::Approx(0.123456789).epsilon(1e-12));
}

TEST_CASE("a continuous-state block is joined to the plant's state and integrated with it") {
  // The observer watches the ball from z(0) = 0: between impacts y is quadratic, so check
  // against an independent integration of the same three-state system (fine fixed-step RK4
  // by hand, with the impact times from the closed form).
  sim::ClosedLoop loop{BouncingBall{}, FirstOrderObserver{}, integrators::DormandPrince54<3>{}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  static_assert(decltype(loop)::size == 3 && sim::state_size<BouncingBall, FirstOrderObserver> == 3);
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  loop.run_until(1.0);
  const double zhat = loop.continuous_state()(0);
  CHECK(get<height_hat_sig>(loop.bus()) == zhat);

  // Reference: y(t) in closed form (one impact before 1 s), z' = a (y - z) by RK4, h = 1e-5.
  const double t1 = std::sqrt(2 / g), v1 = g * t1 * 0.8;
  const auto y = [&](double t) { return t < t1 ? 1 - 0.5 * g * t * t : v1 * (t - t1) - 0.5 * g * (t - t1) * (t - t1); };
  double z = 0, t = 0;
  const double h = 1e-5, a = 5.0;
  for (int k = 0; k < 100000; ++k, t = k * h) {
    const auto f = [&](double s, double zz) { return a * (y(s) - zz); };
    const double k1 = f(t, z), k2 = f(t + h / 2, z + h / 2 * k1), k3 = f(t + h / 2, z + h / 2 * k2), k4 = f(t + h, z + h * k3);
    z += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  MESSAGE("observer estimate at 1 s: " << zhat << " (reference " << z << ")");
  CHECK(zhat == doctest::Approx(z).epsilon(1e-6));
  CHECK(loop.state().mode == 1);  // one impact
}

TEST_CASE("a copied state continues bit-identically, integrator buffers included") {
  sim::ClosedLoop loop{BouncingBall{}, FirstOrderObserver{}, integrators::ImplicitTrapezoidal<3>{}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  loop.run_until(0.3);
  const auto saved = loop.state();
  loop.run_until(0.9);
  const auto first = loop.state().x;
  const long steps = loop.integrator().stats().accepted;
  loop.state() = saved;
  loop.run_until(0.9);
  CHECK(loop.state().x == first);  // exactly
  CHECK(loop.integrator().stats().accepted == steps);
}

TEST_CASE("an EventLog keeps every event, bounded by its capacity") {
  sim::ClosedLoop loop{BouncingBall{}, Idle{}, integrators::DormandPrince54<2>{}, {1e-2, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  sim::EventLog<Vec<double, 2>> log{3};
  struct {
    sim::EventLog<Vec<double, 2>>* log;
    void on_tick(const decltype(loop)&) {}
    void on_event(const decltype(loop)&, const decltype(loop)::event_type& e) { log->record(e); }
  } observer{&log};
  loop.run_until(2.5, observer);
  CHECK(log.size() == 3);
  CHECK(log.dropped() > 0);
  const auto impacts = log.times("impact");
  REQUIRE(!impacts.empty());
  CHECK(impacts[0] == doctest::Approx(std::sqrt(2 / g)).epsilon(1e-12));
  CHECK(loop.state().events == static_cast<long>(log.size() + log.dropped()));
}

TEST_CASE_TEMPLATE("steps across ticks: impacts located to 1e-10 s as with a step per tick", Integrator,
                   integrators::DormandPrince54<2>, integrators::ImplicitTrapezoidal<2>) {
  // Free flight is quadratic in t: both steppers and the step's cubic Hermite are exact, so
  // steps spanning up to 16 ticks of 1 ms still locate every impact to the root finder's
  // tolerance, and each impact's reset restarts the integration from there.
  const auto exact = impact_times(1.0, 0.8, 4);
  sim::LoopOptions o{1e-3, sim::ControllerEvaluation::continuous, 1};
  o.ticks_per_step = 16;
  sim::ClosedLoop loop{BouncingBall{}, Idle{}, Integrator{}, o};
  loop.reset(0.0, Vec<double, 2>(1.0, 0.0));
  EventRecorder rec;
  loop.run_until(2.5, rec);
  std::vector<double> impacts;
  for (std::size_t i = 0; i < rec.t.size(); ++i)
    if (rec.name[i] == "impact") {
      impacts.push_back(rec.t[i]);
      CHECK(rec.v_after[i] == doctest::Approx(-0.8 * rec.v_before[i]).epsilon(1e-12));
    }
  REQUIRE(impacts.size() >= 4);
  for (int k = 0; k < 4; ++k) CHECK(std::abs(impacts[static_cast<std::size_t>(k)] - exact[static_cast<std::size_t>(k)]) < 1e-10);
  CHECK(loop.state().ticks == 2500);
  CHECK(loop.integrator().stats().accepted < 2500);  // steps span ticks
}
