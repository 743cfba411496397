// A valid run that fails (a touchdown at 50 m/s: the contact is too stiff for the
// integrator's smallest step): the failure names what, when and where; the figures of the
// phases that did not complete are empty, not numbers; the logs keep every tick up to the
// failure and hold no NaN; later phases do not run.
#include <doctest/doctest.h>

#include <cmath>

#include <scenarios/springy_leg/simulation.hpp>

using namespace monopod;

TEST_CASE("springy-leg at touchdown_speed 50 m/s fails in the landing phase and says so") {
  scenarios::SpringyLegParams o;
  o.touchdown_speed = 50.0;
  const auto r = scenarios::simulate_springy_leg(o);
  const auto s = scenarios::summarize(r, o);
  const auto f = scenarios::springy_leg_failure(r);
  REQUIRE(f.has_value());
  CHECK(f->phase == "landing");
  CHECK(f->reason.find("the integrator refused the step (") == 0);
  CHECK(f->t_s > o.t_touchdown);
  CHECK(f->t_s < o.t_track);
  CHECK(f->line().find("in the landing phase") != std::string::npos);
  CHECK(r.landing.status != integrators::StepStatus::ok);
  CHECK(!r.tracking_springy.ran);
  CHECK(!r.tracking_rigid.ran);
  CHECK(s.steps_landing.integrator_status == r.landing.status);

  // Figures of phases that did not complete are empty (JSON null), never a number.
  CHECK(std::isnan(s.landing_peak_compression_m));
  CHECK(std::isnan(s.q3_min_landing_rad));
  CHECK(std::isnan(s.q3_max_landing_rad));
  CHECK(!s.settle_time_s);
  CHECK(std::isnan(s.tracking_rms_springy_vs_theory_rad));
  CHECK(std::isnan(s.Tc_min_s));
  CHECK(std::isnan(s.rigid_q2_locked_m));

  // The log keeps every tick up to the failure, and all of it is finite.
  const auto& L = r.springy;
  REQUIRE(L.rows() > 0);
  CHECK(L.value<sig::t>(L.rows() - 1) <= f->t_s + 1e-12);
  CHECK(L.value<sig::t>(L.rows() - 1) >= f->t_s - o.tick - 1e-12);
  for (std::size_t k = 0; k < L.rows(); ++k) {
    for (int i = 0; i < 3; ++i) {
      REQUIRE(std::isfinite(L.value<sig::q<3>>(k, i)));
      REQUIRE(std::isfinite(L.value<sig::dq<3>>(k, i)));
    }
    REQUIRE(std::isfinite(L.value<sig::u>(k)));
  }
}

TEST_CASE("fault_reason names every fault raised, with the integrator's status") {
  using scenarios::fault_reason;
  CHECK(fault_reason(Fault::none) == "no fault");
  CHECK(fault_reason(Fault::integrator_failure, integrators::StepStatus::newton_failed) ==
        "the integrator refused the step (newton_failed)");
  CHECK(fault_reason(Fault::singular_configuration | Fault::nonfinite_output) ==
        "the balance law met a singular configuration; a block computed a non-finite output");
}
