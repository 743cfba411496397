// `monopod run frank-hopping`: FRANK hopping in place, forward under Raibert's touchdown law
// and with a constant touchdown angle (scenarios/frank_hopping/simulation.hpp); writes log.csv (every
// tick of the three runs), events.csv (every touchdown and take-off) and returns the summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <monopod/logger.hpp>

#include <scenarios/frank_hopping/simulation.hpp>

namespace monopod {

namespace {
// The run column holds the run's name (in_place, forward, constant_angle), as summary.json.
std::string_view run_name(int run) { return scenarios::monopod_choice_names(scenarios::FrankRun{}).at(static_cast<std::size_t>(run)); }

void write_log(const scenarios::frank_hopping_detail::FrankHoppingResult& r, const std::filesystem::path& file) {
  sim::write_whole_file(file, [&](std::ostream& f) {
  // q and its rates named as FRANK's ports declare them (robots/frank/signals.hpp).
  f << "run [-],t [s],mode [-]";
  for (const part& c : sig::frank_q::parts_type::parts) f << ',' << c.name << " [" << c.unit << ']';
  for (const part& c : sig::frank_dq::parts_type::parts) f << ',' << c.name << " [" << c.unit << ']';
  f << ",L_ref [m],u_leg [A],u_hip [A],saturated [-],theta_td [rad],fx [N],fy [N],stop_force [N],power [W]\n";
  f.precision(10);
  for (const auto* run : {&r.in_place, &r.forward, &r.constant_angle})
    for (const auto& w : run->rows) {
      f << run_name(w.run) << ',' << w.t << ',' << w.mode;
      for (int i = 0; i < 6; ++i) f << ',' << w.q(i);
      for (int i = 0; i < 6; ++i) f << ',' << w.v(i);
      f << ',' << w.L_ref << ',' << w.u_leg << ',' << w.u_hip << ',' << (w.saturated ? 1 : 0) << ',' << w.theta_td
        << ',' << w.fx << ',' << w.fy << ',' << w.stop_force << ',' << w.power << '\n';
    }
  });
}
}  // namespace

scenarios::Outcome<scenarios::FrankHoppingSummary> scenarios::FrankHopping::run(const FrankHoppingParams& o,
                                                                               const std::filesystem::path& out) {
  const bool files = !out.empty();  // empty: compute only (sweeps)
  if (files) {
    std::printf("frank-hopping: in place, forward, constant touchdown angle...\n");
    std::fflush(stdout);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_frank_hopping(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = scenarios::summarize(r, o);
  const double simulated = r.in_place.simulated_s + r.forward.simulated_s + r.constant_angle.simulated_s;
  if (files) {
    s.wall_time_s = wall;  // measured: left out of a sweep's rows, which are reproducible
    s.real_time_factor = simulated / wall;
    write_log(r, out / "log.csv");
    const auto names = scenarios::monopod_choice_names(scenarios::FrankRun{});
    frank_hopping_detail::write_events_csv<frank_hopping_detail::EventRow>(out / "events.csv", {{names[0], &r.in_place.events},
                                                                {names[1], &r.forward.events},
                                                                {names[2], &r.constant_angle.events}});
  }

  // The paper reports no hopping figures of its own (its experiment is the step-length one);
  // the rows hold our figures against what the run asks for.
  using opt = std::optional<double>;
  std::vector<FigureRow> rows = {
      {"in place: hops", "(>= 20 asked)", opt(s.in_place.hops), "", "", true},
      {"in place: apex height mean", "(target " + monopod::params::format_number(o.reference.apex_height) + " m)",
       s.in_place.apex_height_mean_m, "m", "", true},
      {"in place: apex height std", "(not reported)", s.in_place.apex_height_std_m, "m", "", false},
      {"in place: leg-length tracking RMS", "(not reported)", s.in_place.leg_length_tracking_rms_m, "m", "", false},
      {"forward: hops", "(>= 20 asked)", opt(s.forward.hops), "", "", false},
      {"forward: speed mean", "xr' = " + monopod::params::format_number(o.xr_dot) + " m/s commanded", s.forward.forward_speed_mean_mps, "m/s",
       "body upright; eq. (22) reads the flight hip speed, above the hop average (docs/modeling.md)", true},
      {"forward: body angle mean", "(not reported)", s.forward.body_angle_mean_deg, "deg", "", false},
      {"forward: touchdown angle mean", "(not reported)", s.forward.touchdown_angle_mean_deg, "deg", "", false},
      {"forward: step length mean", "(not reported)", s.forward.step_length_mean_m, "m", "", false},
      {"forward: body angle max", "(not reported)", s.forward.body_angle_max_deg, "deg", "", false},
      {"forward: current saturated fraction", "(not reported)", s.forward.current_saturated_fraction, "", "", false},
      {"constant angle: ran away at hop", "(not in the paper)", s.constant_angle_runaway_hop, "",
       "null: it did not run away", true},
  };
  std::optional<Failure> failure;
  if (any(static_cast<Fault>(s.faults)))
    failure = Failure{fault_reason(static_cast<Fault>(s.faults)), NAN, "hopping"};
  else if (s.in_place.fell || s.in_place.hops < o.hops_in_place)
    failure = Failure{"the robot fell or stopped after " + std::to_string(s.in_place.hops) + " hops", NAN, "in place"};
  else if (s.forward.fell || s.forward.hops < o.hops_forward)
    failure = Failure{"the robot fell or stopped after " + std::to_string(s.forward.hops) + " hops", NAN, "forward"};
  if (files)
    std::printf("  simulated %.3f s in %.3f s wall: %.2fx real time\n", simulated, wall, simulated / wall);
  if (files) {
    long acc = 0, rej = 0, rhs = 0;
    for (const auto* run : {&r.in_place, &r.forward, &r.constant_angle}) {
      acc += run->steps.accepted;
      rej += run->steps.rejected;
      rhs += run->steps.rhs_evals;
    }
    std::printf("  integrator: %ld steps accepted, %ld rejected, %ld right-hand sides (%.0f per simulated s)\n", acc,
                rej, rhs, static_cast<double>(rhs) / simulated);
  }
  return outcome(s, std::move(failure), std::move(rows));
}

}  // namespace monopod
