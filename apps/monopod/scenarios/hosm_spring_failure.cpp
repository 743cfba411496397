// `monopod run hosm-spring-failure`: the HOSM paper's experiment (scenarios/hosm_spring_failure.hpp),
// its logs (hosm.csv, unbroken.csv, measured.csv: one per spring-force variant; rigid.csv with
// the theory q_t; events.csv) and the table of the paper's figures beside ours; the CLI writes
// summary.json from the returned summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <monopod/scenarios/hosm_spring_failure.hpp>

namespace monopod {

scenarios::Outcome<scenarios::HosmSpringFailureSummary> scenarios::HosmSpringFailure::run(
    const HosmSpringFailureParams& o, const std::filesystem::path& out) {
  std::fprintf(stderr, "hosm-spring-failure: simulating the landing, failure, hop and tracking (3 variants, rigid)...\n");
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = simulate_hosm_spring_failure(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = summarize(r, o);
  s.wall_time_s = wall;
  s.real_time_factor = s.simulated_s / wall;

  write_hosm_csv(r.hosm, (out / "hosm.csv").string());
  write_hosm_csv(r.unbroken, (out / "unbroken.csv").string());
  write_hosm_csv(r.measured, (out / "measured.csv").string());
  write_rigid_csv(r.rigid, (out / "rigid.csv").string());
  write_events_csv(r, (out / "events.csv").string());

  using opt = std::optional<double>;
  const auto row = [](const char* what, const char* paper, opt ours, const char* unit) {
    if (ours) std::printf("  %-46s %-26s %.4g %s\n", what, paper, *ours, unit);
    else std::printf("  %-46s %-26s %s\n", what, paper, "none");
  };
  const auto k = [](opt v, double f) { return v ? opt(f * *v) : v; };
  std::printf("hosm-spring-failure: the paper's figures (Section VI) beside ours (hosm variant)\n");
  std::printf("  %-46s %-26s %s\n", "quantity", "paper", "monopod");
  row("spring at touchdown", "(not given)", 1000 * s.touchdown_q2_m, "mm (chosen)");
  row("spring failure (70 mm compression)", "0.0114 s", s.spring_failure_time_s, "s");
  row("peak compression, first landing", "164 mm (also 16.7 cm)", 1000 * s.landing_max_compression_m, "mm");
  row("hop lift-off", "0.1456 s", s.hop_liftoff_s, "s");
  row("hop touchdown", "0.7510 s", s.hop_touchdown_s, "s");
  row("hop max foot height", "0.45 m", s.hop_max_foot_height_m, "m");
  row("second landing compression", "62 mm", k(s.second_landing_max_compression_m, 1000), "mm");
  if (s.settle_time_s) row("at rest after the second landing within", "about 1 s", s.settle_time_s, "s");
  else std::printf("  %-46s %-26s %s\n", "at rest after the second landing within", "about 1 s", "not before tracking");
  row("Ks_hat at the end", "near 1000 N/m", s.Ks_hat_final, "N/m");
  row("Ds_hat at the end", "(8 N s/m true)", s.Ds_hat_final, "N s/m");
  row("Tc min during tracking", "0.1562 s (qa = -0.6)", s.Tc_min_s, "s");
  row("Tc max during tracking", "0.2507 s (qa = 0.8)", s.Tc_max_s, "s");
  row("spring range during tracking", "5.5 cm", k(s.tracking_spring_range_m, 100), "cm");
  row("tracking RMS springy vs theory", "(figure only)", s.tracking_rms_vs_theory_rad, "rad");
  row("tracking RMS springy vs rigid", "\"almost the same\"", s.tracking_rms_springy_vs_rigid_rad, "rad");
  const auto variant = [](const char* name, const HosmVariantSummary& v) {
    std::printf("  variant %-9s %s", name, v.fell ? "FELL" : "stays up");
    if (v.fell_time_s) std::printf(" at %.3f s", *v.fell_time_s);
    if (v.hop_max_foot_height_m) std::printf(", hop %.3f m", *v.hop_max_foot_height_m);
    if (v.tracking_rms_vs_theory_rad) std::printf(", tracking RMS vs theory %.4f rad", *v.tracking_rms_vs_theory_rad);
    std::printf("\n");
  };
  variant("hosm", s.variants.hosm);
  variant("unbroken", s.variants.unbroken);
  variant("measured", s.variants.measured);
  std::printf("  simulated %.3f s (3 variants + rigid) in %.3f s wall: %.0fx real time; %ld steps, faults %u\n",
              s.simulated_s, wall, s.simulated_s / wall, s.steps_total, s.faults);
  return {s, s.faults == 0 ? Status::ok : Status::failed};
}

}  // namespace monopod
