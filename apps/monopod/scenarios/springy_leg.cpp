// `monopod run springy-leg`: the ICRA 2021 experiment (see examples/springy_leg/springy_leg.hpp),
// its logs, a summary and the table of the paper's figures beside ours.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include <monopod/scenarios/springy_leg.hpp>
#include "scenarios.hpp"

namespace monopod::cli {

namespace {
const char* robot_units(std::string_view n) {
  if (n[0] == 'm') return "kg";
  if (n[0] == 'l' || n[0] == 'c') return "m";
  if (n[0] == 'I') return "kg m^2";
  if (n == "K") return "N/m";
  if (n == "D") return "N s/m";
  return "m/s^2";
}

scenarios::SpringyLegOptions options_from(const ParameterSet& p) {
  scenarios::SpringyLegOptions o;
  const double integrator = p["trapezoidal"];
  if (integrator != 0.0 && integrator != 1.0)
    throw std::invalid_argument("trapezoidal = " + std::to_string(integrator) + ", should be 0 (Dormand-Prince 5(4)) or 1 (implicit trapezoidal)");
  o.integrator = integrator == 1.0 ? scenarios::SpringyLegIntegrator::trapezoidal : scenarios::SpringyLegIntegrator::dormand_prince54;
  o.touchdown_speed = p["touchdown_speed"];
  o.gap = p["gap"];
  o.tick = p["tick"];
  o.rtol = p["rtol"];
  o.atol = p["atol"];
  o.landing_pole1 = p["landing_pole1"];
  o.landing_pole23 = p["landing_pole23"];
  o.tracking_pole = p["tracking_pole"];
  o.zero = p["zero"];
  for (const auto name : robots::SpringyDipParams<double>::names) o.robot.set(name, p[name]);
  for (const auto* name : {"Kn", "Dn", "Kt", "Dt", "mu"}) o.ground.set(name, p[name]);
  if (!(o.touchdown_speed >= 0.0)) throw std::invalid_argument("touchdown_speed should be >= 0 (m/s)");
  if (!(o.gap > 0.0)) throw std::invalid_argument("gap = " + std::to_string(o.gap) + ", should be > 0 (s)");
  return o;
}

void write_tracking_csv(const scenarios::SpringyLegResult& r, const scenarios::SpringyLegOptions& o,
                        const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "t,qc,q_t,qa_springy,qa_rigid,q2_springy,tau3_springy,tau3_rigid\n";
  out.precision(10);
  std::size_t r0 = 0;
  while (r0 < r.springy.rows() && r.springy.value<sig::t>(r0) < o.t_track - 0.5 * o.tick) ++r0;
  for (std::size_t k = 0; k < r.rigid.rows() && r0 + k < r.springy.rows(); ++k) {
    out << r.rigid.value<sig::t>(k) << ',' << r.rigid.value<sig::qc>(k) << ',' << r.theory[k] << ','
        << r.springy.value<sig::qa>(r0 + k) << ',' << r.rigid.value<sig::qa>(k) << ','
        << r.springy.value<sig::q<3>>(r0 + k, 1) << ',' << r.springy.value<sig::tau3>(r0 + k) << ','
        << r.rigid.value<sig::tau3>(k) << '\n';
  }
}

nlohmann::json steps_json(const scenarios::PhaseStats& p) {
  return {{"accepted", p.steps.accepted}, {"rejected", p.steps.rejected}, {"rhs_evals", p.steps.rhs_evals},
          {"simulated_s", p.simulated_s}, {"faults", static_cast<unsigned>(p.faults)}};
}
}  // namespace

std::vector<Parameter> springy_leg_defaults() {
  const scenarios::SpringyLegOptions o;
  std::vector<Parameter> p = {
      {"touchdown_speed", o.touchdown_speed, "m/s", "vertical speed of the reconstructed touchdown"},
      {"trapezoidal", 1.0, "-", "integrator: 1 implicit trapezoidal (ode23t-like), 0 Dormand-Prince 5(4)"},
      {"gap", o.gap, "s", "hold after each command segment"},
      {"tick", o.tick, "s", "preview sample period (controller continuous within)"},
      {"rtol", o.rtol, "-", "integrator relative tolerance"},
      {"atol", o.atol, "-", "integrator absolute tolerance"},
      {"landing_pole1", o.landing_pole1, "rad/s", "landing: bandwidth pole"},
      {"landing_pole23", o.landing_pole23, "rad/s", "landing: poles 2 and 3"},
      {"tracking_pole", o.tracking_pole, "rad/s", "tracking: poles 1, 2, 3"},
      {"zero", o.zero, "rad/s", "tracking: the two inserted zeros"},
  };
  for (const auto name : robots::SpringyDipParams<double>::names)
    p.push_back({std::string(name), o.robot.get(name), robot_units(name), "robot (ICRA 2021 Table I)"});
  const contact::CompliantParams g;
  p.push_back({"Kn", g.Kn, "N/m^1.5", "contact normal stiffness"});
  p.push_back({"Dn", g.Dn, "N s/m^1.5", "contact normal damping"});
  p.push_back({"Kt", g.Kt, "N/m^1.5", "contact tangential stiffness"});
  p.push_back({"Dt", g.Dt, "N s/m^1.5", "contact tangential damping"});
  p.push_back({"mu", g.mu, "-", "friction coefficient"});
  return p;
}

int run_springy_leg(const ParameterSet& params, const std::filesystem::path& out) {
  const auto o = options_from(params);
  std::fprintf(stderr, "springy-leg: simulating landing, bounce and tracking (springy and rigid)...\n");
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_springy_leg(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const auto s = scenarios::summarize(r, o);

  r.springy.write_csv((out / "log.csv").string());
  r.rigid.write_csv((out / "rigid.csv").string());
  write_tracking_csv(r, o, out / "tracking.csv");

  const double simulated = r.landing.simulated_s + r.tracking_springy.simulated_s + r.tracking_rigid.simulated_s;
  const Fault faults = r.landing.faults | r.tracking_springy.faults | r.tracking_rigid.faults;
  nlohmann::json j = {
      {"landing_peak_compression_m", s.landing_peak_compression_m},
      {"bounce_liftoff_s", s.bounce_liftoff_s},
      {"bounce_touchdown_s", s.bounce_touchdown_s},
      {"bounce_max_foot_height_m", s.bounce_max_foot_height_m},
      {"settle_time_s", s.settle_time_s},
      {"settled_before_tracking", s.settled_before_tracking},
      {"settle_criterion", "after the second landing, until tracking: |q1'|, |q3'| < 0.05 rad/s and |q2'| < 5 mm/s"},
      {"q3_min_landing_rad", s.q3_min_landing_rad},
      {"q3_max_landing_rad", s.q3_max_landing_rad},
      {"tracking_rms_springy_vs_theory_rad", s.tracking_rms_springy_vs_theory_rad},
      {"tracking_rms_rigid_vs_theory_rad", s.tracking_rms_rigid_vs_theory_rad},
      {"tracking_rms_springy_vs_rigid_rad", s.tracking_rms_springy_vs_rigid_rad},
      {"tracking_max_springy_vs_rigid_rad", s.tracking_max_springy_vs_rigid_rad},
      {"tracking_max_springy_vs_theory_rad", s.tracking_max_springy_vs_theory_rad},
      {"tracking_spring_range_m", s.tracking_spring_range_m},
      {"Tc_min_s", s.Tc_min_s},
      {"Tc_max_s", s.Tc_max_s},
      {"qa_at_Tc_min_rad", s.qa_at_Tc_min_rad},
      {"qa_at_Tc_max_rad", s.qa_at_Tc_max_rad},
      {"qa_min_rad", s.qa_min_rad},
      {"qa_max_rad", s.qa_max_rad},
      {"tau3_max_abs_Nm", s.tau3_max_abs_Nm},
      {"foot_drift_m", s.foot_drift_m},
      {"rigid_q2_locked_m", r.q2_locked},
      {"touchdown_speed_mps", o.touchdown_speed},
      {"t_end_s", r.t_end},
      {"integrator", o.integrator == scenarios::SpringyLegIntegrator::trapezoidal ? "implicit trapezoidal" : "Dormand-Prince 5(4)"},
      {"steps_landing", steps_json(r.landing)},
      {"steps_tracking_springy", steps_json(r.tracking_springy)},
      {"steps_tracking_rigid", steps_json(r.tracking_rigid)},
      {"wall_time_s", wall},
      {"real_time_factor", simulated / wall},
      {"faults", static_cast<unsigned>(faults)},
  };
  std::ofstream(out / "summary.json") << j.dump(2) << '\n';

  std::printf("springy-leg: the paper's figures (ICRA 2021, Section VI) beside ours\n");
  std::printf("  %-44s %-22s %s\n", "quantity", "paper", "monopod");
  const auto row = [](const char* what, const char* paper, double ours, const char* unit) {
    std::printf("  %-44s %-22s %.4g %s\n", what, paper, ours, unit);
  };
  row("first touchdown", "2.374 s", o.t_touchdown, "s (chosen)");
  row("peak spring compression at landing", "about 6 cm", 100 * s.landing_peak_compression_m, "cm");
  row("q3 pushed down to", "about -0.18 rad", s.q3_min_landing_rad, "rad");
  row("q3 rises during the bounce to", "nearly 0.19 rad", s.q3_max_landing_rad, "rad");
  row("bounce lift-off", "2.5091 s", s.bounce_liftoff_s, "s");
  row("bounce second touchdown", "2.7182 s", s.bounce_touchdown_s, "s");
  row("bounce flight time", "0.2091 s", s.bounce_touchdown_s - s.bounce_liftoff_s, "s");
  row("bounce max foot height", "5.0973 cm", 100 * s.bounce_max_foot_height_m, "cm");
  if (s.settled_before_tracking) {
    row("at rest after the second landing within", "about 0.48 s", s.settle_time_s, "s");
  } else {
    std::printf("  %-44s %-22s %s\n", "at rest after the second landing within", "about 0.48 s",
                "not before tracking starts (spring still rings)");
  }
  row("spring range during tracking", "about 2 cm", 100 * s.tracking_spring_range_m, "cm");
  row("Tc min during tracking", "0.2112 s", s.Tc_min_s, "s");
  row("  at qa", "-1.0087 rad", s.qa_at_Tc_min_rad, "rad");
  row("Tc max during tracking", "0.287 s", s.Tc_max_s, "s");
  row("  at qa", "1.1343 rad", s.qa_at_Tc_max_rad, "rad");
  row("tracking RMS springy vs theory", "(figure only)", s.tracking_rms_springy_vs_theory_rad, "rad");
  row("tracking RMS rigid vs theory", "(figure only)", s.tracking_rms_rigid_vs_theory_rad, "rad");
  row("tracking RMS springy vs rigid", "\"very nearly the same\"", s.tracking_rms_springy_vs_rigid_rad, "rad");
  row("tracking max |springy - rigid|", "(figure only)", s.tracking_max_springy_vs_rigid_rad, "rad");
  std::printf("  simulated %.3f s (springy + rigid) in %.3f s wall: %.0fx real time; faults %u\n", simulated, wall,
              simulated / wall, static_cast<unsigned>(faults));
  return any(faults) ? 1 : 0;
}

}  // namespace monopod::cli
