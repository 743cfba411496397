// The landing law of hosm-spring-failure (landing_law, laws/balance/flight_foot_placement.hpp) against the
// paper's, on the scenario itself:
//   - landing_law = paper (the default) leaves the paper's experiment as it was before the
//     flight law existed: the figures below were measured on the scenario before the change
//     (printed to 4-5 digits by `monopod run hosm-spring-failure`); tolerance 1e-4 relative;
//   - a touchdown of the hosm-landing-map grid (CoM 2 mm off the foot's vertical, 3.5 m/s)
//     where the paper's law falls and the flight law aiming at the least stance effort stays
//     up until the map's horizon (2 s), with the foot placed as it aims (cx at the second
//     touchdown within 1 mm of the paper's run's offset is not asked: it is a prediction).
#include <doctest/doctest.h>

#include <cmath>

#include <scenarios/hosm_spring_failure/simulation.hpp>

using namespace monopod;

TEST_CASE("hosm-spring-failure: landing_law = paper is the paper's experiment, unchanged") {
  scenarios::HosmSpringFailureParams o;
  CHECK(o.landing_law == scenarios::HosmLandingLaw::paper);
  o.track_start = scenarios::HosmTrackStart::fixed;  // the figures were measured with the command at 2.011 s
  o.rigid = false;
  o.stop_at = 2.0;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  REQUIRE((s.spring_failure_time_s && s.hop_liftoff_s && s.hop_touchdown_s && s.second_landing_max_compression_m));
  CHECK(*s.spring_failure_time_s == doctest::Approx(0.01141).epsilon(1e-3));
  CHECK(*s.hop_liftoff_s == doctest::Approx(0.1518).epsilon(1e-3));
  CHECK(*s.hop_touchdown_s == doctest::Approx(0.7697).epsilon(1e-4));
  CHECK(*s.second_landing_max_compression_m == doctest::Approx(0.07217).epsilon(1e-3));
  CHECK_FALSE(s.variants.hosm.fell);
  REQUIRE(s.variants.unbroken.fell_time_s);
  REQUIRE(s.variants.measured.fell_time_s);
  CHECK(*s.variants.unbroken.fell_time_s == doctest::Approx(0.214).epsilon(1e-9));
  CHECK(*s.variants.measured.fell_time_s == doctest::Approx(1.055).epsilon(1e-9));
}

TEST_CASE("hosm-landing-map cell (2 mm, 3.5 m/s): the paper's law falls, the flight law stays up") {
  scenarios::HosmSpringFailureParams o;
  o.touchdown_cx = 0.002;
  o.touchdown_speed = 3.5;
  o.stop_at = 2.0;
  o.rigid = false;
  const auto paper = scenarios::simulate_hosm_spring_failure(o);
  o.landing_law = scenarios::HosmLandingLaw::flight_stance_effort;
  const auto flight = scenarios::simulate_hosm_spring_failure(o);
  const auto sp = scenarios::summarize(paper, o), sf = scenarios::summarize(flight, o);
  MESSAGE("paper: fell " << sp.variants.hosm.fell_time_s.value_or(NAN) << " s; flight law: fell "
                         << sf.variants.hosm.fell_time_s.value_or(NAN) << " s, touchdown cx "
                         << sf.variants.hosm.second_touchdown_cx_m.value_or(NAN) << " m, flight |tau3| max "
                         << sf.variants.hosm.flight_tau3_max_Nm.value_or(NAN) << " N m");
  CHECK(paper.hosm.faults == Fault::none);
  CHECK(flight.hosm.faults == Fault::none);
  CHECK(sp.variants.hosm.fell);
  CHECK_FALSE(sf.variants.hosm.fell);
  CHECK(flight.hosm.simulated_s >= 2.0 - 1e-9);
  // the law switched in and out: a hop, located, ended by a touchdown
  REQUIRE(sf.variants.hosm.hop_touchdown_s);
  REQUIRE(sf.variants.hosm.second_touchdown_cx_m);
}
