// `monopod run springy-leg`: the ICRA 2021 experiment (scenarios/springy_leg.hpp), its logs
// (log.csv: springy, rigid.csv: rigid with the theory q_t, events.csv) and the table of the paper's figures beside ours; the
// CLI writes summary.json from the returned SpringyLegSummary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <optional>

#include <monopod/scenarios/springy_leg.hpp>

namespace monopod {


scenarios::Outcome<scenarios::SpringyLegSummary> scenarios::SpringyLeg::run(const SpringyLegParams& o,
                                                                           const std::filesystem::path& out) {
  std::printf("springy-leg: simulating landing, bounce and tracking (springy and rigid)...\n");
  std::fflush(stdout);
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_springy_leg(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = scenarios::summarize(r, o);
  const auto failure = scenarios::springy_leg_failure(r);

  r.springy.write_csv((out / "log.csv").string());
  r.rigid.write_csv((out / "rigid.csv").string());
  r.events.write_csv((out / "events.csv").string());

  const double simulated = r.landing.simulated_s + r.tracking_springy.simulated_s + r.tracking_rigid.simulated_s;
  s.wall_time_s = wall;
  s.real_time_factor = simulated / wall;

  std::printf("springy-leg: the paper's figures (ICRA 2021, Section VI) beside ours\n");
  std::printf("  %-44s %-22s %s\n", "quantity", "paper", "monopod");
  // A figure of a failed run that did not happen says so; it is never a number.
  const char* missing = failure ? "not reached (the run failed)" : "none";
  const auto row = [&](const char* what, const char* paper, std::optional<double> ours, const char* unit) {
    if (ours && std::isfinite(*ours)) std::printf("  %-44s %-22s %.4g %s\n", what, paper, *ours, unit);
    else std::printf("  %-44s %-22s %s\n", what, paper, missing);
  };
  const auto scaled = [](std::optional<double> v, double k) { return v ? std::optional<double>(k * *v) : v; };
  row("first touchdown", "2.374 s", o.t_touchdown, "s (chosen)");
  row("peak spring compression at landing", "about 6 cm", scaled(s.landing_peak_compression_m, 100), "cm");
  row("q3 pushed down to", "about -0.18 rad", s.q3_min_landing_rad, "rad");
  row("q3 rises during the bounce to", "nearly 0.19 rad", s.q3_max_landing_rad, "rad");
  row("bounce lift-off", "2.5091 s", s.bounce_liftoff_s, "s");
  row("bounce second touchdown", "2.7182 s", s.bounce_touchdown_s, "s");
  row("bounce flight time", "0.2091 s", (s.bounce_liftoff_s && s.bounce_touchdown_s) ? std::optional<double>(*s.bounce_touchdown_s - *s.bounce_liftoff_s) : std::nullopt, "s");
  row("bounce max foot height", "5.0973 cm", scaled(s.bounce_max_foot_height_m, 100), "cm");
  if (s.settle_time_s || failure) {
    row("at rest after the second landing within", "about 0.48 s", s.settle_time_s, "s");
  } else {
    std::printf("  %-44s %-22s %s\n", "at rest after the second landing within", "about 0.48 s",
                "not before tracking starts (spring still rings)");
  }
  row("spring range during tracking", "about 2 cm", scaled(s.tracking_spring_range_m, 100), "cm");
  row("Tc min during tracking", "0.2112 s", s.Tc_min_s, "s");
  row("  at qa", "-1.0087 rad", s.qa_at_Tc_min_rad, "rad");
  row("Tc max during tracking", "0.287 s", s.Tc_max_s, "s");
  row("  at qa", "1.1343 rad", s.qa_at_Tc_max_rad, "rad");
  row("tracking RMS springy vs theory", "(figure only)", s.tracking_rms_springy_vs_theory_rad, "rad");
  row("tracking RMS rigid vs theory", "(figure only)", s.tracking_rms_rigid_vs_theory_rad, "rad");
  row("tracking RMS springy vs rigid", "\"very nearly the same\"", s.tracking_rms_springy_vs_rigid_rad, "rad");
  row("tracking max |springy - rigid|", "(figure only)", s.tracking_max_springy_vs_rigid_rad, "rad");
  std::printf("  simulated %.3f s (springy + rigid) in %.3f s wall: %.0fx real time\n", simulated, wall,
              simulated / wall);
  if (failure) std::printf("  FAILED: %s\n", failure->line().c_str());
  return outcome(s, failure);
}

}  // namespace monopod
