// The springy-leg scenario with a sampled controller (controller = sampled): the torque
// held over each loop tick, the preview window at 1 ms, the law and the torque map at
// inner_rate x 1 kHz with the unloaded-tick prediction (docs/modeling.md, "A sampled
// controller at 1 kHz"). The whole command sequence must be tracked without a fall and
// with a tracking RMS against the theory within 10 % of the continuous controller's, at the
// default inner rate (10 kHz) and at the slowest one that tracks (5 kHz).
#include <doctest/doctest.h>

#include <cmath>

#include <scenarios/springy_leg/simulation.hpp>

using namespace monopod;

namespace {
struct Run {
  scenarios::SpringyLegResult r;
  scenarios::SpringyLegSummary s;
};
Run run(const scenarios::SpringyLegParams& o) {
  auto r = scenarios::simulate_springy_leg(o);
  auto s = scenarios::summarize(r, o);
  return {std::move(r), std::move(s)};
}
void check_tracks(const Run& x, const Run& continuous, const scenarios::SpringyLegParams& o) {
  CHECK(x.r.landing.faults == Fault::none);
  CHECK(x.r.tracking_springy.faults == Fault::none);
  CHECK(x.r.tracking_rigid.faults == Fault::none);
  // The whole sequence was run, and the robot stayed up: qa near the command's range, the
  // foot on the ground where it landed.
  CHECK(x.r.tracking_springy.simulated_s == doctest::Approx(x.r.t_end - o.t_track).epsilon(1e-6));
  CHECK(x.r.tracking_rigid.simulated_s == doctest::Approx(x.r.t_end - o.t_track).epsilon(1e-6));
  CHECK(x.s.qa_min_rad == doctest::Approx(continuous.s.qa_min_rad).epsilon(0.05));
  CHECK(x.s.qa_max_rad == doctest::Approx(continuous.s.qa_max_rad).epsilon(0.05));
  CHECK(x.s.tracking_max_springy_vs_theory_rad < 0.5);
  CHECK(x.s.foot_drift_m < 0.01);
  CHECK(std::abs(x.s.tracking_rms_springy_vs_theory_rad - continuous.s.tracking_rms_springy_vs_theory_rad) <=
        0.1 * continuous.s.tracking_rms_springy_vs_theory_rad);
  CHECK(std::abs(x.s.tracking_rms_rigid_vs_theory_rad - continuous.s.tracking_rms_rigid_vs_theory_rad) <=
        0.1 * continuous.s.tracking_rms_rigid_vs_theory_rad);
}
}  // namespace

TEST_CASE("springy-leg, sampled controller: the whole command tracked, RMS within 10 % of the continuous one") {
  const scenarios::SpringyLegParams cont;
  const Run c = run(cont);
  REQUIRE(c.r.tracking_springy.faults == Fault::none);
  for (const int inner : {10, 5}) {
    scenarios::SpringyLegParams o;
    o.controller = scenarios::SpringyLegController::sampled;
    o.inner_rate = inner;
    const Run x = run(o);
    INFO("inner_rate = " << inner);
    MESSAGE("inner rate " << inner << " kHz: RMS springy/theory " << x.s.tracking_rms_springy_vs_theory_rad
                          << " rad (continuous " << c.s.tracking_rms_springy_vs_theory_rad << "), rigid/theory "
                          << x.s.tracking_rms_rigid_vs_theory_rad << " ("
                          << c.s.tracking_rms_rigid_vs_theory_rad << "), max springy/theory "
                          << x.s.tracking_max_springy_vs_theory_rad << ", flights " << x.s.flights.size());
    check_tracks(x, c, o);
  }
}
