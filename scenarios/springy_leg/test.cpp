// The springy-leg scenario (ICRA 2021, Section VI) end to end, against the paper's figures.
// Tolerances and why:
//   - Tc range: the paper prints Tc at two balanced configurations; ours are computed from
//     Table I at the qa the run reaches, so 1 % (the static-balance test pins the values).
//   - bounce: the touchdown speed (1.9 m/s) was chosen so that the flight time of the
//     bounce matches the paper's 0.209 s; lift-off time, foot height and peak compression
//     are then predictions, held to the paper's figures within the spread we saw over
//     touchdown speeds 1.7-2.2 m/s (docs/modeling.md): 20 ms, 1 cm, 1.5 cm.
//   - tracking: the paper shows figures only; it says springy and rigid are "very nearly
//     the same" and the spring moves in "about a 2 cm range". We hold RMS springy vs rigid
//     below 0.05 rad (we get 0.028), each RMS against the theory below 0.12 rad (0.082,
//     0.076), and the spring range within [1, 3.5] cm (2.75).
#include <doctest/doctest.h>

#include <cmath>

#include <scenarios/springy_leg/simulation.hpp>

using namespace monopod;

TEST_CASE("springy-leg: landing, bounce and tracking reproduce the paper within stated tolerances") {
  const scenarios::SpringyLegParams o;
  const auto r = scenarios::simulate_springy_leg(o);
  const auto s = scenarios::summarize(r, o);
  MESSAGE("lift-off " << s.bounce_liftoff_s.value_or(NAN) << " s, touchdown " << s.bounce_touchdown_s.value_or(NAN)
                      << " s, foot height " << s.bounce_max_foot_height_m.value_or(NAN) << " m, compression " << s.landing_peak_compression_m
                      << " m, spring range " << s.tracking_spring_range_m << " m, RMS springy/theory "
                      << s.tracking_rms_springy_vs_theory_rad << ", rigid/theory " << s.tracking_rms_rigid_vs_theory_rad
                      << ", springy/rigid " << s.tracking_rms_springy_vs_rigid_rad << ", Tc " << s.Tc_min_s << " .. "
                      << s.Tc_max_s);
  CHECK(r.landing.faults == Fault::none);
  CHECK(r.tracking_springy.faults == Fault::none);
  CHECK(r.tracking_rigid.faults == Fault::none);
  CHECK(r.tracking_springy.simulated_s == doctest::Approx(r.t_end - o.t_track).epsilon(1e-6));

  REQUIRE(s.bounce_liftoff_s);
  REQUIRE(s.bounce_touchdown_s);
  REQUIRE(s.bounce_max_foot_height_m);
  CHECK(*s.bounce_liftoff_s == doctest::Approx(2.5091).epsilon(0.02 / 2.5091));
  CHECK(*s.bounce_touchdown_s - *s.bounce_liftoff_s == doctest::Approx(0.2091).epsilon(0.15));
  CHECK(*s.bounce_max_foot_height_m == doctest::Approx(0.051).epsilon(0.01 / 0.051));
  // docs/modeling.md: the spring still rings when tracking starts, so there is no settle time.
  CHECK_FALSE(s.settle_time_s);
  CHECK(s.landing_peak_compression_m == doctest::Approx(0.06).epsilon(0.015 / 0.06));

  CHECK(s.Tc_min_s == doctest::Approx(0.2112).epsilon(0.01));
  CHECK(s.Tc_max_s == doctest::Approx(0.287).epsilon(0.01));
  CHECK(s.tracking_rms_springy_vs_rigid_rad < 0.05);
  CHECK(s.tracking_rms_springy_vs_theory_rad < 0.12);
  CHECK(s.tracking_rms_rigid_vs_theory_rad < 0.12);
  CHECK(s.tracking_spring_range_m > 0.01);
  CHECK(s.tracking_spring_range_m < 0.035);
  CHECK(s.foot_drift_m < 0.01);  // the foot may creep, not slide away
}

TEST_CASE("springy-leg: the implicit trapezoidal rule and Dormand-Prince 5(4) agree") {
  scenarios::SpringyLegParams trap;
  trap.integrator = scenarios::SpringyLegIntegrator::trapezoidal;
  scenarios::SpringyLegParams dp = trap;
  dp.integrator = scenarios::SpringyLegIntegrator::dormand_prince54;
  dp.atol = 1e-9;
  const auto a = scenarios::summarize(scenarios::simulate_springy_leg(trap), trap);
  const auto b = scenarios::summarize(scenarios::simulate_springy_leg(dp), dp);
  // Two integrators of different families and orders, each at rtol 1e-6: the figures the
  // paper reports agree far below the tolerances held against the paper.
  REQUIRE((a.bounce_liftoff_s && b.bounce_liftoff_s && a.bounce_touchdown_s && b.bounce_touchdown_s));
  REQUIRE((a.bounce_max_foot_height_m && b.bounce_max_foot_height_m));
  CHECK(*a.bounce_liftoff_s == doctest::Approx(*b.bounce_liftoff_s).epsilon(1e-4));
  CHECK(*a.bounce_touchdown_s == doctest::Approx(*b.bounce_touchdown_s).epsilon(1e-4));
  CHECK(*a.bounce_max_foot_height_m == doctest::Approx(*b.bounce_max_foot_height_m).epsilon(1e-3));
  CHECK(a.landing_peak_compression_m == doctest::Approx(b.landing_peak_compression_m).epsilon(1e-3));
  CHECK(a.tracking_rms_springy_vs_theory_rad == doctest::Approx(b.tracking_rms_springy_vs_theory_rad).epsilon(1e-3));
  CHECK(a.tracking_rms_rigid_vs_theory_rad == doctest::Approx(b.tracking_rms_rigid_vs_theory_rad).epsilon(1e-3));
  CHECK(a.tracking_spring_range_m == doctest::Approx(b.tracking_spring_range_m).epsilon(1e-3));
}

TEST_CASE("springy-leg: touchdowns, lift-offs and the pole switch are located events of one hybrid run") {
  const scenarios::SpringyLegParams o;
  const auto r = scenarios::simulate_springy_leg(o);
  const auto s = scenarios::summarize(r, o);
  REQUIRE(s.pole_switch_s);
  CHECK(std::abs(*s.pole_switch_s - o.t_track) < 1e-12);
  REQUIRE(s.flights.size() >= 1);
  // Flights alternate lift-off / touchdown in time order and the bounce is the first.
  double last = o.t_touchdown;
  for (const auto& f : s.flights) {
    CHECK(f.liftoff_s > last);
    REQUIRE(f.touchdown_s);
    CHECK(*f.touchdown_s > f.liftoff_s);
    last = *f.touchdown_s;
  }
  CHECK(*s.bounce_liftoff_s == s.flights.front().liftoff_s);
  // At each located event the foot height (x(1)) is on the ground to the locator's
  // tolerance: the interpolant's height at t* is 0 within what 1e-12 s of motion moves it.
  for (const auto& e : r.events.entries()) {
    const std::string_view name = e.name;
    if (name == "touchdown" || name == "liftoff") CHECK(std::abs(e.x_before(1)) < 1e-9);
  }
  CHECK(r.events.dropped() == 0);
}

TEST_CASE("springy-leg: steps across ticks give the figures of a step per tick") {
  // ticks_per_step > 1: the same continuous controller (the preview window read ahead to
  // the stage's tick), its tick updates time events on the steps' dense output. Held to the
  // tolerances two integrators are held to above, for each integrator (ESDIRK3(2) too, and
  // it against the trapezoidal rule's figures).
  for (const auto integrator : {scenarios::SpringyLegIntegrator::trapezoidal, scenarios::SpringyLegIntegrator::dormand_prince54,
                                 scenarios::SpringyLegIntegrator::esdirk32}) {
    scenarios::SpringyLegParams per_tick;
    per_tick.integrator = integrator;
    scenarios::SpringyLegParams across = per_tick;
    across.ticks_per_step = 16;
    const auto ra = scenarios::simulate_springy_leg(per_tick);
    const auto rb = scenarios::simulate_springy_leg(across);
    const auto a = scenarios::summarize(ra, per_tick);
    const auto b = scenarios::summarize(rb, across);
    CHECK(rb.landing.faults == Fault::none);
    CHECK(rb.tracking_springy.faults == Fault::none);
    CHECK(rb.tracking_rigid.faults == Fault::none);
    CHECK(rb.springy.rows() == ra.springy.rows());
    CHECK(rb.rigid.rows() == ra.rigid.rows());
    REQUIRE((a.bounce_liftoff_s && b.bounce_liftoff_s && a.bounce_touchdown_s && b.bounce_touchdown_s));
    REQUIRE((a.bounce_max_foot_height_m && b.bounce_max_foot_height_m && b.pole_switch_s));
    CHECK(std::abs(*b.pole_switch_s - across.t_track) < 1e-12);
    CHECK(*a.bounce_liftoff_s == doctest::Approx(*b.bounce_liftoff_s).epsilon(1e-4));
    CHECK(*a.bounce_touchdown_s == doctest::Approx(*b.bounce_touchdown_s).epsilon(1e-4));
    CHECK(*a.bounce_max_foot_height_m == doctest::Approx(*b.bounce_max_foot_height_m).epsilon(1e-3));
    CHECK(a.landing_peak_compression_m == doctest::Approx(b.landing_peak_compression_m).epsilon(1e-3));
    CHECK(a.tracking_rms_springy_vs_theory_rad == doctest::Approx(b.tracking_rms_springy_vs_theory_rad).epsilon(1e-3));
    CHECK(a.tracking_rms_rigid_vs_theory_rad == doctest::Approx(b.tracking_rms_rigid_vs_theory_rad).epsilon(1e-3));
    CHECK(a.tracking_rms_springy_vs_rigid_rad == doctest::Approx(b.tracking_rms_springy_vs_rigid_rad).epsilon(1e-3));
    CHECK(a.tracking_spring_range_m == doctest::Approx(b.tracking_spring_range_m).epsilon(1e-3));
    CHECK(a.flights.size() == b.flights.size());
    CHECK(a.events == b.events);
    for (const auto& e : rb.events.entries()) {
      const std::string_view name = e.name;
      if (name == "touchdown" || name == "liftoff") CHECK(std::abs(e.x_before(1)) < 1e-9);
    }
    if (integrator == scenarios::SpringyLegIntegrator::esdirk32) {
      const scenarios::SpringyLegParams trap;
      const auto t = scenarios::summarize(scenarios::simulate_springy_leg(trap), trap);
      REQUIRE((t.bounce_liftoff_s && t.bounce_touchdown_s && t.bounce_max_foot_height_m));
      CHECK(*b.bounce_liftoff_s == doctest::Approx(*t.bounce_liftoff_s).epsilon(1e-4));
      CHECK(*b.bounce_touchdown_s == doctest::Approx(*t.bounce_touchdown_s).epsilon(1e-4));
      CHECK(*b.bounce_max_foot_height_m == doctest::Approx(*t.bounce_max_foot_height_m).epsilon(1e-3));
      CHECK(b.landing_peak_compression_m == doctest::Approx(t.landing_peak_compression_m).epsilon(1e-3));
      CHECK(b.tracking_rms_springy_vs_theory_rad == doctest::Approx(t.tracking_rms_springy_vs_theory_rad).epsilon(1e-3));
      CHECK(b.tracking_rms_rigid_vs_theory_rad == doctest::Approx(t.tracking_rms_rigid_vs_theory_rad).epsilon(1e-3));
      CHECK(b.tracking_spring_range_m == doctest::Approx(t.tracking_spring_range_m).epsilon(1e-3));
    }
    MESSAGE(monopod_choice_names(integrator)[static_cast<std::size_t>(integrator)] << ": accepted steps landing " << a.steps_landing.accepted << " -> "
                                             << b.steps_landing.accepted << ", tracking springy "
                                             << a.steps_tracking_springy.accepted << " -> "
                                             << b.steps_tracking_springy.accepted << "; rhs evals "
                                             << a.steps_landing.rhs_evals + a.steps_tracking_springy.rhs_evals << " -> "
                                             << b.steps_landing.rhs_evals + b.steps_tracking_springy.rhs_evals);
  }
}
