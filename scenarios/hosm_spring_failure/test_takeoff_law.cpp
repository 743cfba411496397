// The take-off law (landing_law = takeoff_stance_effort: laws/balance/takeoff_spin_null.hpp in the rebound
// of each landing stance, then the least-stance-effort flight law) on the hosm-spring-failure
// landing, until the landing map's horizon (2 s):
//   - at the paper's own touchdown (0 mm, 5 m/s), where the paper's law stays up, it stays up
//     too, the rebound phase is located between the spring's largest compression and the
//     lift-off, and the hop lands with the torso near upright: the design nulls the spin about
//     the CoM before the lift-off, so qa cannot drift in the flight (the paper's law lands at
//     qa = 0.37 rad);
//   - at a cell of the hosm-landing-map grid where the paper's law falls (CoM 2 mm behind the
//     foot, 4.5 m/s), it stays up.
#include <doctest/doctest.h>

#include <cmath>
#include <string_view>

#include <scenarios/hosm_spring_failure/simulation.hpp>

using namespace monopod;

namespace {
scenarios::HosmSpringFailureParams cell(double cx, double speed) {
  scenarios::HosmSpringFailureParams o;
  o.touchdown_cx = cx;
  o.touchdown_speed = speed;
  o.stop_at = 2.0;
  o.rigid = false;
  return o;
}
}  // namespace

TEST_CASE("take-off law at the paper's touchdown (0 mm, 5 m/s): up, no spin in the hop") {
  auto o = cell(0.0, 5.0);
  o.landing_law = scenarios::HosmLandingLaw::takeoff_stance_effort;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  CHECK(r.hosm.faults == Fault::none);
  CHECK_FALSE(s.variants.hosm.fell);
  CHECK(r.hosm.simulated_s >= 2.0 - 1e-9);
  REQUIRE(s.hop_liftoff_s);
  REQUIRE(s.variants.hosm.second_touchdown_qa_rad);
  // the rebound: after the failure, before the lift-off
  double t_rebound = NAN;
  for (const auto& e : r.hosm.events)
    if (std::string_view(e.name) == "rebound") {
      t_rebound = e.t;
      break;
    }
  REQUIRE(std::isfinite(t_rebound));
  REQUIRE(s.spring_failure_time_s);
  CHECK(t_rebound > *s.spring_failure_time_s);
  CHECK(t_rebound < *s.hop_liftoff_s);
  MESSAGE("rebound " << t_rebound << " s, lift-off " << *s.hop_liftoff_s << " s, qa at the second touchdown "
                     << *s.variants.hosm.second_touchdown_qa_rad << " rad");
  CHECK(std::abs(*s.variants.hosm.second_touchdown_qa_rad) < 0.1);
}

TEST_CASE("take-off law at (-2 mm, 4.5 m/s): the paper's law falls, the take-off law stays up") {
  auto o = cell(-0.002, 4.5);
  const auto paper = scenarios::simulate_hosm_spring_failure(o);
  o.landing_law = scenarios::HosmLandingLaw::takeoff_stance_effort;
  const auto law = scenarios::simulate_hosm_spring_failure(o);
  MESSAGE("paper: fell " << paper.hosm.fell_time_s.value_or(NAN) << " s; take-off law: fell "
                         << law.hosm.fell_time_s.value_or(NAN) << " s");
  CHECK(paper.hosm.faults == Fault::none);
  CHECK(law.hosm.faults == Fault::none);
  CHECK(paper.hosm.fell_time_s.has_value());
  CHECK_FALSE(law.hosm.fell_time_s.has_value());
  CHECK(law.hosm.simulated_s >= 2.0 - 1e-9);
}
