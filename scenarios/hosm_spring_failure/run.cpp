// `monopod run hosm-spring-failure`: the HOSM paper's experiment (scenarios/hosm_spring_failure/simulation.hpp),
// its logs (hosm.csv, unbroken.csv, measured.csv: one per spring-force variant; rigid.csv with
// the theory q_t; events.csv) and the table of the paper's figures beside ours (the hosm
// variant); the CLI prints it and writes summary.json from the returned summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include <scenarios/hosm_spring_failure/simulation.hpp>

namespace monopod {

namespace {
// The first run that raised a fault: what, when, where. A fall is a figure (fell), not a
// failure of the run.
std::optional<scenarios::Failure> hosm_failure(const scenarios::HosmSpringFailureResult& r) {
  const std::pair<const scenarios::HosmVariantRun*, const char*> runs[] = {
      {&r.hosm, "hosm variant"}, {&r.unbroken, "unbroken variant"}, {&r.measured, "measured variant"}};
  for (const auto& [run, name] : runs)
    if (any(run->faults)) return scenarios::Failure{scenarios::fault_reason(run->faults), run->simulated_s, name};
  if (any(r.rigid_faults))
    return scenarios::Failure{scenarios::fault_reason(r.rigid_faults), r.rigid_simulated_s, "rigid tracking"};
  return std::nullopt;
}
}  // namespace

scenarios::RunLength scenarios::HosmSpringFailure::run_length(const HosmSpringFailureParams& p) {
  const double t_end = hosm_tracking(p).t_end();
  if (p.stop_at > 0.0 && p.stop_at < t_end) return {p.stop_at, p.tick, {{"stop_at", p.stop_at, "s"}}};
  return {t_end, p.tick, {{"gap", p.gap, "s"}, {"t_track", p.t_track, "s"}}};
}

scenarios::Outcome<scenarios::HosmSpringFailureSummary> scenarios::HosmSpringFailure::run(
    const HosmSpringFailureParams& o, const std::filesystem::path& out) {
  const bool files = !out.empty();  // empty: compute only (sweeps)
  if (files) {
    std::printf("hosm-spring-failure: simulating the landing, failure, hop and tracking (3 variants, rigid)...\n");
    std::fflush(stdout);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = simulate_hosm_spring_failure(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = summarize(r, o);
  if (files && o.survival.enabled) {
    std::printf("hosm-spring-failure: survival over the neighbourhood (%d x %d x %d points)...\n", o.survival.cx_steps,
                o.survival.q2_steps, o.survival.tick_steps);
    std::fflush(stdout);
  }
  s.survival = hosm_survival(o);
  if (!files) s.survival.wall_time_s.reset();  // measured: left out of a sweep's rows
  if (files) {
    s.wall_time_s = wall;  // measured: left out of a sweep's rows, which are reproducible
    s.real_time_factor = s.simulated_s / wall;
    write_hosm_csv(r.hosm, (out / "hosm.csv").string());
    write_hosm_csv(r.unbroken, (out / "unbroken.csv").string());
    write_hosm_csv(r.measured, (out / "measured.csv").string());
    write_rigid_csv(r.rigid, (out / "rigid.csv").string());
    write_events_csv(r, (out / "events.csv").string());
  }

  using opt = std::optional<double>;
  const auto k = [](opt v, double f) { return v ? opt(f * *v) : v; };
  const auto finite = [](double v) { return std::isfinite(v) ? opt(v) : std::nullopt; };
  const char* predicted = "a prediction from the touchdown spring compression fitted to the failure time";
  const bool settled = s.tracking_start_settled;
  std::vector<FigureRow> rows = {
      {"spring at touchdown", "(not given)", 1000 * s.touchdown_q2_m, "mm",
       "chosen: fitted to the failure time; a spring at rest cannot reach 70 mm by 0.0114 s at 5 m/s", false},
      {"spring failure at 70 mm (fitted)", "0.0114 s", s.spring_failure_time_s, "s",
       "fitted: touchdown_q2 was chosen to give it (not a prediction)", true},
      {"peak compression (not reproduced)", "164 mm (also 16.7 cm)", k(finite(s.landing_max_compression_m), 1000), "mm",
       "not reproduced: the paper gives no touchdown state and prints two peaks; the model gives 187 mm from this "
       "touchdown (an independent implementation: 186.6 mm)",
       true},
      {"hop lift-off: ground force zero", "0.1456 s", s.liftoff_force_zero_s, "s",
       "the paper's figure: the foot unloads inside the contact's deformation zone", false},
      {"hop lift-off: foot leaves the surface", "(0.1456 s)", s.liftoff_surface_s, "s", predicted, false},
      {"hop touchdown", "0.7510 s", s.hop_touchdown_s, "s", predicted, false},
      {"hop max foot height", "0.45 m", s.hop_max_foot_height_m, "m", predicted, true},
      {"second landing compression", "62 mm", k(s.second_landing_max_compression_m, 1000), "mm", predicted, false},
      {"at rest after 2nd landing (not reproduced)", "about 1 s", s.settled_after_second_landing_s, "s",
       settled ? "track_start's criterion held for settle_window; the command starts there; the broken "
                 "spring's mode decays with 0.69 s (docs/modeling.md)"
               : "null: not settled before the command", false},
      {"tracking starts", "2.011 s", s.tracking_start_s, "s",
       settled ? "track_start = settled: when the robot has come to rest" : "t_track or the cap t_track_max", false},
      {"Ks_hat at the end", "near 1000 N/m", s.Ks_hat_final, "N/m", "", true},
      {"Ds_hat at the end", "(8 N s/m true)", s.Ds_hat_final, "N s/m", "", false},
      {"Tc balanced, qa = -0.6 (not reproduced)", "0.1562 s", s.Tc_balanced_min_s, "s",
       "not reproduced: the failed robot balanced at qa = -0.6 rad (the paper's reading) has this Tc", false},
      {"Tc balanced, qa = 0.8", "0.2507 s", s.Tc_balanced_max_s, "s", "", false},
      {"Tc min passed during tracking", "(not the paper's reading)", s.Tc_min_s, "s",
       "a transient extreme in a ramp, not a balanced pose", false},
      {"spring range during tracking", "5.5 cm", k(s.tracking_spring_range_m, 100), "cm", "", false},
      {"tracking RMS qa - qc", "(figure only)", s.tracking_rms_vs_command_rad, "rad", "", false},
      {"tracking RMS springy vs theory", "(figure only)", s.tracking_rms_vs_theory_rad, "rad", "", true},
      {"tracking RMS springy vs rigid", "\"almost the same\"", s.tracking_rms_springy_vs_rigid_rad, "rad",
       o.rigid_start == HosmRigidStart::lock
           ? "rigid_start = lock launches the rigid robot when its spring still extends; docs/modeling.md"
           : "",
       false},
      {"rigid robot: highest qa", "(figure only)", s.rigid_qa_max_rad, "rad", "the first ramp commands 0.8 rad", false},
      {"rigid robot: foot speed at its start", "(not given)", s.rigid_start_foot_vy_mps, "m/s",
       "up > 0: from the lock (rigid_start)", false},
  };
  const auto variant = [&](const char* name, const HosmVariantSummary& v, const char* paper) {
    rows.push_back({std::string("variant ") + name + ": fell at", paper, v.fell_time_s, "s",
                    v.fell ? "" : "null: stays up through the whole command", false});
  };
  variant("hosm", s.variants.hosm, "stays up");
  variant("unbroken", s.variants.unbroken, "falls (the motivation)");
  variant("measured", s.variants.measured, "(not run)");
  const auto survival = [&](const char* name, const HosmSurvivalVariant& v, const char* paper) {
    rows.push_back({std::string("survival fraction, ") + name, paper, v.fraction, "-",
                    v.fraction ? std::to_string(v.survived) + " of " + std::to_string(v.points) +
                                     " points: CoM offset, touchdown q2, controller period (parameter survival)"
                               : std::string("null: survival.enabled = false"),
                    true});
  };
  survival("hosm", s.survival.hosm, "stays up (one point)");
  survival("unbroken", s.survival.unbroken, "falls (one point)");
  survival("measured", s.survival.measured, "(not run)");
  if (files)
    std::printf("  simulated %.3f s (3 variants + rigid) in %.3f s wall: %.0fx real time; %ld steps\n", s.simulated_s,
                wall, s.simulated_s / wall, s.steps_total);
  return outcome(s, hosm_failure(r), std::move(rows));
}

}  // namespace monopod
