// PassiveFailurePlant (robots/dip/passive_failure.hpp): the leg spring of the HOSM robot fails
// (K, D -> 50 %) the first time the compression reaches 70 mm after a 5 m/s vertical
// landing. The failure is a located guard with a reset of the hybrid runner; its time is
// checked against a fine fixed-step RK4 reference (h = 1 us, crossing by linear
// interpolation: error O(h^2 q2''/q2') ~ 1e-12 s), and the motion after it against the
// reference continued from the crossing with the failed spring.
#include <doctest/doctest.h>

#include <cmath>
#include <string_view>

#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/primitives/constant.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/dip/passive_failure.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

using namespace monopod;
using Robot = robots::SpringyDip<double>;
using FailPlant = robots::PassiveFailurePlant<Robot>;
using X = FailPlant::vector;

namespace {
FailPlant make_plant(bool enabled = true) {
  robots::PassiveFailure f;  // q2 falls through -0.07 m, fraction 0.5
  f.enabled = enabled;
  return FailPlant{Robot{robots::presets::hosm()}, contact::Compliant{}, f};
}

// Vertical landing at 5 m/s in the balanced pose (qa = q1 + q3 = 0), spring at rest length.
X touchdown(const Robot& robot) {
  const auto bp = robots::balance_point(robot, 0.0, robots::Angle::absolute);
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, 0.0, bp.q(0), 0.0, bp.q(2);
  dq << 0.0, -5.0, 0.0, 0.0, 0.0;
  return FailPlant::pack(q, dq);
}

struct Passive {  // zero hip torque
  const FailPlant& plant;
  void operator()(double t, const X& x, X& dx) const {
    const bus<double, sig::tau3> zero_torque;
    const port_view<FailPlant, const bus<double, sig::tau3>, FailPlant::inputs, false> u{zero_torque};
    plant.derivative(t, x, u, dx);
  }
};

struct Recorder {
  double t_fail = NAN;
  int failures = 0;
  X before = X::Zero(), after = X::Zero();
  int mode_after = -1;
  template <class L, class E>
  void on_event(const L&, const E& e) {
    if (std::string_view(e.name) == "spring_failure") {
      ++failures;
      t_fail = e.t;
      before = e.x_before;
      after = e.x_after;
      mode_after = e.mode_after;
    }
  }
  template <class L>
  void on_tick(const L&) {}
};
}  // namespace

TEST_CASE("spring failure: located to 1e-6 s against a fine fixed-step reference, applied once") {
  const FailPlant plant = make_plant();
  const X x0 = touchdown(plant.model());

  // The runner: implicit trapezoidal rule at the scenario's tolerances, zero torque.
  integrators::AdaptiveOptions io;
  io.rtol = 1e-6;
  io.atol = 1e-7;
  sim::ClosedLoop loop{plant, as_chain(Constant<sig::tau3>{}), integrators::ImplicitTrapezoidal<FailPlant::state_size>{io},
                       {1e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, x0);
  Recorder rec;
  loop.run_until(0.04, rec);
  REQUIRE(rec.failures == 1);
  const double t_after = 0.04;
  const X x_loop = loop.state().x;
  loop.run_until(0.6, rec);
  CHECK(rec.failures == 1);  // mode 1: the guard is not watched again
  CHECK(rec.mode_after == 1);
  CHECK(rec.before(3) == doctest::Approx(-0.07).epsilon(1e-9));
  CHECK(rec.before(FailPlant::scale_index) == 1.0);
  CHECK(rec.after(FailPlant::scale_index) == 0.5);

  // The reference: RK4 at 1 us on the intact plant to the crossing, then on with s = 0.5.
  const Passive f{plant};
  integrators::Rk4<FailPlant::state_size> rk4;
  X x = x0;
  double t = 0.0, t_ref = NAN;
  constexpr double h = 1e-6;
  while (t < t_after) {
    const X xs = x;
    const double ts = t;
    REQUIRE(rk4.step(f, t, x, h) == integrators::StepStatus::ok);
    if (std::isnan(t_ref) && xs(3) > -0.07 && x(3) <= -0.07) {
      t_ref = ts + h * (xs(3) + 0.07) / (xs(3) - x(3));
      x = xs;  // redo the step up to the crossing, then fail the spring
      t = ts;
      REQUIRE(rk4.step(f, t, x, t_ref - ts) == integrators::StepStatus::ok);
      x(FailPlant::scale_index) = 0.5;
    }
    if (t + h > t_after) {
      REQUIRE(rk4.step(f, t, x, t_after - t) == integrators::StepStatus::ok);
      break;
    }
  }
  MESSAGE("failure at " << rec.t_fail << " s (runner), " << t_ref << " s (RK4, 1 us); difference "
                        << rec.t_fail - t_ref << " s; q2 at 40 ms " << x_loop(3) << " vs " << x(3));
  CHECK(std::abs(rec.t_fail - t_ref) < 1e-6);
  // After the failure: the trajectories agree at 40 ms (the trapezoidal rule's global error
  // at rtol 1e-6 over ~30 ms of impact is of order 1e-6 m here).
  CHECK(x_loop(FailPlant::scale_index) == 0.5);
  CHECK(std::abs(x_loop(3) - x(3)) < 1e-5);
  CHECK(std::abs(x_loop(8) - x(8)) < 1e-3);
}

TEST_CASE("spring failure: disabled, the plant is the contact plant exactly") {
  const FailPlant off = make_plant(false);
  const X x0 = touchdown(off.model());
  const bus<double, sig::tau3> zero_torque;
  const port_view<FailPlant, const bus<double, sig::tau3>, FailPlant::inputs, false> u{zero_torque};
  X dx;
  off.derivative(0.0, x0, u, dx);
  FailPlant::inner_vector dxc;
  const port_view<FailPlant::inner_type, const bus<double, sig::tau3>, FailPlant::inner_type::inputs, false> ui{zero_torque};
  off.contact_plant().derivative(0.0, FailPlant::contact_state(x0).eval(), ui, dxc);
  CHECK(dx.head<FailPlant::inner_size>() == dxc);
  CHECK(dx(FailPlant::scale_index) == 0.0);
  // And with s = 1 set by hand the generic path (used for s != 1) agrees with the fast path.
  X xs = x0;
  xs(3) = -0.02;
  xs(8) = -3.0;
  xs(FailPlant::scale_index) = 1.0 - 1e-15;  // forces the generic solve
  X dg, df;
  off.derivative(0.0, xs, u, dg);
  xs(FailPlant::scale_index) = 1.0;
  off.derivative(0.0, xs, u, df);
  CHECK((dg - df).norm() < 1e-9 * df.norm());
  // The failed robot as a model of its own: the same derivative after the failure, by its
  // fast path; a failed model that is not the scaled intact one is refused.
  auto failed = robots::presets::hosm();
  failed.K *= 0.5;
  failed.D *= 0.5;
  const FailPlant fast{Robot{robots::presets::hosm()}, Robot{failed}, contact::Compliant{}, robots::PassiveFailure{}};
  const FailPlant slow = make_plant();
  xs(FailPlant::scale_index) = 0.5;
  X d_fast, d_slow;
  fast.derivative(0.0, xs, u, d_fast);
  slow.derivative(0.0, xs, u, d_slow);
  CHECK((d_fast - d_slow).norm() < 1e-9 * d_slow.norm());
  auto wrong = failed;
  wrong.m3 = 1.9;
  CHECK_THROWS_AS(FailPlant(Robot{robots::presets::hosm()}, Robot{wrong}, contact::Compliant{}, robots::PassiveFailure{}),
                  std::invalid_argument);
  CHECK_THROWS_WITH_AS(FailPlant(Robot{robots::presets::hosm()}, contact::Compliant{}, robots::PassiveFailure{7}),
                       "dof = 7, should be in [0, 5)", std::invalid_argument);
}
