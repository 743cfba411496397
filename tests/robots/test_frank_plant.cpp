// FrankPlant on the hybrid runner: a drop with the SEA held (no hip current) lands, bounces on the springs
// and takes off; the located touchdown is checked against the closed form of the free fall,
// the take-off against a fine fixed-step reference of the stance phase.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include <monopod/closed_loop.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/robots/frank/plant.hpp>

using namespace monopod;
using robots::Frank;
using robots::FrankPlant;

namespace {
// The SEA held near La = 0 by a PD current law (with no current the ball screw is
// back-driven and the leg collapses: nothing else holds La); no hip current.
Eigen::Vector2d sea_hold(const Frank<double>& r, const Eigen::Matrix<double, 6, 1>& q,
                         const Eigen::Matrix<double, 6, 1>& v) {
  const auto& p = r.params();
  const double force = p.K * r.main_compression(q) - 4000.0 * q(Frank<double>::iLa) - 300.0 * v(Frank<double>::iLa);
  return {force / p.nu, 0.0};
}
struct SeaHold {
  using scalar = double;
  using inputs = signals<sig::q<6>, sig::dq<6>>;
  using outputs = signals<sig::u_leg, sig::u_hip>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  Frank<double> robot;
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const Eigen::Vector2d u = sea_hold(robot, get<sig::q<6>>(in), get<sig::dq<6>>(in));
    get<sig::u_leg>(out) = u(0);
    get<sig::u_hip>(out) = u(1);
  }
};

struct Recorder {
  std::vector<sim::Event<Eigen::Matrix<double, 14, 1>>> events;
  template <class L>
  void on_tick(const L&) {}
  template <class L, class E>
  void on_event(const L&, const E& e) {
    events.push_back(e);
  }
};
using X = Eigen::Matrix<double, 12, 1>;
}  // namespace

TEST_CASE("FrankPlant: touchdown and take-off of a drop located to 1e-6 s") {
  const Frank<double> robot;
  const auto& p = robot.params();
  const FrankPlant<double> plant{robot};
  const double y0 = 0.3;
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero(), v = q;
  q(Frank<double>::iy) = y0;
  q(Frank<double>::iL) = p.l0;
  q(Frank<double>::iLa) = -p.c_main;  // the SEA at rest on the unloaded main spring
  integrators::AdaptiveOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  sim::ClosedLoop loop{plant, SeaHold{robot}, integrators::DormandPrince54<14>{o}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, FrankPlant<double>::pack(q, v), robots::frank_flight);
  Recorder rec;
  const Fault f = loop.run_until(0.6, rec);
  CHECK(!any(f));
  REQUIRE(rec.events.size() >= 2);
  const auto& td = rec.events[0];
  const auto& to = rec.events[1];
  CHECK(std::string(td.name) == "touchdown");
  CHECK(std::string(to.name) == "takeoff");
  CHECK(td.mode_after == robots::frank_stance);
  CHECK(to.mode_after == robots::frank_flight);
  const double t_fall = std::sqrt(2.0 * y0 / p.g);
  MESSAGE("touchdown " << td.t << " s, closed form " << t_fall << " s, difference " << td.t - t_fall << " s");
  CHECK(std::abs(td.t - t_fall) < 1e-6);

  // Reference take-off: RK4 at 1 us from the post-touchdown state, L crossing l0 located by
  // linear interpolation between steps (its error ~ h^2 L''/L' << 1e-9 s).
  auto stance = [&](double, const X& x, X& dx) {
    dx.head<6>() = x.tail<6>();
    dx.tail<6>() = robot.stance_acceleration(x.head<6>(), x.tail<6>(), sea_hold(robot, x.head<6>(), x.tail<6>()));
  };
  integrators::Rk4<12> rk4;
  X x = td.x_after.head<12>();
  double t = td.t, t_ref = NAN;
  const double h = 1e-6;
  for (int k = 0; k < 2'000'000 && std::isnan(t_ref); ++k) {
    const double g0 = x(Frank<double>::iL) - p.l0;
    const double ta = t;
    REQUIRE(rk4.step(stance, t, x, h) == integrators::StepStatus::ok);
    const double g1 = x(Frank<double>::iL) - p.l0;
    if (k > 10 && g0 < 0.0 && g1 >= 0.0) t_ref = ta + h * (-g0) / (g1 - g0);
  }
  REQUIRE(!std::isnan(t_ref));
  MESSAGE("take-off " << to.t << " s, fixed-step reference " << t_ref << " s, difference " << to.t - t_ref << " s");
  CHECK(std::abs(to.t - t_ref) < 1e-6);
  // After take-off the foot rises and the leg is on its stop.
  CHECK(to.x_after(6 + Frank<double>::iy) > 0.0);
  CHECK(to.x_after(Frank<double>::iL) == p.l0);
  CHECK(td.x_after(FrankPlant<double>::iLtd) == td.x_after(6 + Frank<double>::iL));  // latched L' at touchdown
  CHECK(to.x_before(FrankPlant<double>::iclock) == doctest::Approx(to.t - td.t).epsilon(1e-12));  // stance clock
  CHECK(to.x_after(6 + Frank<double>::iL) == 0.0);
}
