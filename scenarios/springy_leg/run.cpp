// `monopod run springy-leg`: the ICRA 2021 experiment (scenarios/springy_leg/simulation.hpp), its logs
// (log.csv: springy, rigid.csv: rigid with the theory q_t, events.csv) and the table of the
// paper's figures beside ours (the CLI prints it and writes summary.json from the returned
// SpringyLegSummary).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include <scenarios/springy_leg/simulation.hpp>

namespace monopod {

void scenarios::SpringyLeg::preflight(const SpringyLegParams& p, const ::monopod::params::Names& n) {
  const laws::IcraBalanceOptions range;
  try {
    (void)laws::balanced_tc_table(robots::SpringyDip<double>{p.robot}, robots::Angle::relative, range.qa_min,
                                  range.qa_max);
  } catch (const std::invalid_argument&) {
    // The law's message names its own quantities (Tc at a node); the user's are the robot's.
    std::string changed;
    const auto preset = ::monopod::params::leaves(robots::presets::icra2021());
    for (const auto& l : ::monopod::params::leaves(p.robot))
      for (const auto& d : preset)
        if (d.path == l.path && d.value != l.value)
          changed += (changed.empty() ? "" : ", ") + n("robot." + l.path) + " = " + l.value +
                     (l.unit.empty() ? "" : " " + std::string(l.unit));
    throw std::invalid_argument("the robot cannot balance over the command's range qa in [" +
                                ::monopod::params::format_number(range.qa_min) + ", " + ::monopod::params::format_number(range.qa_max) +
                                "] rad (" + (changed.empty() ? "the robot of the preset" : changed) +
                                "): no static balance with a finite, positive Tc there; should be a robot that "
                                "balances over that range (check the spring K and the masses)");
  }
}

scenarios::Outcome<scenarios::SpringyLegSummary> scenarios::SpringyLeg::run(const SpringyLegParams& o,
                                                                           const std::filesystem::path& out) {
  const bool files = !out.empty();  // empty: compute only (sweeps)
  if (files) {
    std::printf("springy-leg: simulating landing, bounce and tracking (springy and rigid)...\n");
    std::fflush(stdout);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_springy_leg(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = scenarios::summarize(r, o);
  const auto failure = scenarios::springy_leg_failure(r);

  const double simulated = r.landing.simulated_s + r.tracking_springy.simulated_s + r.tracking_rigid.simulated_s;
  if (files) {
    r.springy.write_csv((out / "log.csv").string());
    r.rigid.write_csv((out / "rigid.csv").string());
    r.events.write_csv((out / "events.csv").string(),
                      robots::ContactPlant<robots::SpringyDip<double>>::state_columns());
    s.wall_time_s = wall;  // measured: left out of a sweep's rows, which are reproducible
    s.real_time_factor = simulated / wall;
  }

  using opt = std::optional<double>;
  const auto scaled = [](opt v, double k) { return v ? opt(k * *v) : v; };
  const auto finite = [](double v) { return std::isfinite(v) ? opt(v) : std::nullopt; };
  const opt flight = (s.bounce_liftoff_s && s.bounce_touchdown_s) ? opt(*s.bounce_touchdown_s - *s.bounce_liftoff_s)
                                                                  : std::nullopt;
  const char* fitted = "the touchdown speed (1.9 m/s) was chosen to match the bounce's flight time; this follows";
  std::vector<FigureRow> rows = {
      {"first touchdown", "2.374 s", o.t_touchdown, "s", "chosen: the run starts at the paper's touchdown", false},
      {"peak spring compression at landing", "about 6 cm", scaled(finite(s.landing_peak_compression_m), 100), "cm",
       "a prediction from the fitted touchdown speed; the paper's state before landing is unknown", true},
      {"q3 pushed down to", "about -0.18 rad", finite(s.q3_min_landing_rad), "rad",
       "our touchdown is a pure vertical translation; the paper's evidently carried torso motion", false},
      {"q3 rises during the bounce to", "nearly 0.19 rad", finite(s.q3_max_landing_rad), "rad",
       "as above: no torso motion at our touchdown", false},
      {"bounce lift-off", "2.5091 s", s.bounce_liftoff_s, "s", fitted, true},
      {"bounce second touchdown", "2.7182 s", s.bounce_touchdown_s, "s", fitted, false},
      {"bounce flight time", "0.2091 s", flight, "s", "fitted: the touchdown speed was chosen for it", false},
      {"bounce max foot height", "5.0973 cm", scaled(s.bounce_max_foot_height_m, 100), "cm", fitted, true},
      {"at rest after the second landing within", "about 0.48 s", s.settle_time_s, "s",
       "null: the spring still rings at +-5 mm when tracking starts, and the robot leans for the coming ramp", false},
      {"spring range during tracking", "about 2 cm", scaled(finite(s.tracking_spring_range_m), 100), "cm",
       "the paper reads it off a figure", false},
      {"Tc min during tracking", "0.2112 s", finite(s.Tc_min_s), "s", "", true},
      {"  at qa", "-1.0087 rad", finite(s.qa_at_Tc_min_rad), "rad", "", false},
      {"Tc max during tracking", "0.287 s", finite(s.Tc_max_s), "s", "", true},
      {"  at qa", "1.1343 rad", finite(s.qa_at_Tc_max_rad), "rad",
       "our qa never reaches 1.13 rad: the paper's command may overshoot 1 rad", false},
      {"tracking RMS springy vs theory", "(figure only)", finite(s.tracking_rms_springy_vs_theory_rad), "rad", "", true},
      {"tracking RMS rigid vs theory", "(figure only)", finite(s.tracking_rms_rigid_vs_theory_rad), "rad", "", false},
      {"tracking RMS springy vs rigid", "\"very nearly the same\"", finite(s.tracking_rms_springy_vs_rigid_rad), "rad",
       "", true},
      {"tracking max |springy - rigid|", "(figure only)", finite(s.tracking_max_springy_vs_rigid_rad), "rad", "", false},
  };
  if (files)
    std::printf("  simulated %.3f s (springy + rigid) in %.3f s wall: %.0fx real time\n", simulated, wall,
                simulated / wall);
  return outcome(s, failure, std::move(rows));
}

}  // namespace monopod
