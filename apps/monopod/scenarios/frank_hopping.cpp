// `monopod run frank-hopping`: FRANK hopping in place, forward under Raibert's touchdown law
// and with a constant touchdown angle (scenarios/frank_hopping.hpp); writes log.csv (every
// tick of the three runs), events.csv (every touchdown and take-off) and returns the summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <monopod/scenarios/frank_hopping.hpp>

namespace monopod {

namespace {
void write_log(const scenarios::frank_hopping_detail::FrankHoppingResult& r, const std::filesystem::path& file) {
  std::ofstream f(file);
  f << "run,t,mode,x,y,theta,phi,L,La,dx,dy,dtheta,dphi,dL,dLa,L_ref,u_leg,u_hip,saturated,theta_td,fx,fy,stop_force,"
       "power\n";
  f.precision(10);
  for (const auto* run : {&r.in_place, &r.forward, &r.constant_angle})
    for (const auto& w : run->rows) {
      f << w.run << ',' << w.t << ',' << w.mode;
      for (int i = 0; i < 6; ++i) f << ',' << w.q(i);
      for (int i = 0; i < 6; ++i) f << ',' << w.v(i);
      f << ',' << w.L_ref << ',' << w.u_leg << ',' << w.u_hip << ',' << (w.saturated ? 1 : 0) << ',' << w.theta_td
        << ',' << w.fx << ',' << w.fy << ',' << w.stop_force << ',' << w.power << '\n';
    }
}
void write_events(const scenarios::frank_hopping_detail::FrankHoppingResult& r, const std::filesystem::path& file) {
  std::ofstream f(file);
  f << "run,t,name,x_foot,theta,phi,L,dL_before,dL_after\n";
  f.precision(12);
  for (const auto* run : {&r.in_place, &r.forward, &r.constant_angle})
    for (const auto& e : run->events)
      if (!e.seed)
        f << e.run << ',' << e.t << ',' << (e.touchdown ? "touchdown" : "takeoff") << ',' << e.x_after(0) << ','
        << e.x_after(2) << ',' << e.x_after(3) << ',' << e.x_after(4) << ',' << e.x_before(10) << ',' << e.x_after(10)
        << '\n';
}
}  // namespace

scenarios::Outcome<scenarios::FrankHoppingSummary> scenarios::FrankHopping::run(const FrankHoppingParams& o,
                                                                               const std::filesystem::path& out) {
  std::fprintf(stderr, "frank-hopping: in place, forward, constant touchdown angle...\n");
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_frank_hopping(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = scenarios::summarize(r, o);
  const double simulated = r.in_place.simulated_s + r.forward.simulated_s + r.constant_angle.simulated_s;
  s.wall_time_s = wall;
  s.real_time_factor = simulated / wall;
  write_log(r, out / "log.csv");
  write_events(r, out / "events.csv");

  const auto show = [](const char* what, const HopRunSummary& h) {
    const auto v = [](const std::optional<double>& x) { return x ? *x : NAN; };
    std::printf("  %-15s hops %3d (fell: %s)  apex %.4f +- %.4f m  speed %.3f m/s  step %.3f m  stance %.3f s  "
                "flight %.3f s  L rms %.2e m  |phi| max %.2f deg  saturated %.4f  work/hop %.3f J\n",
                what, h.hops, h.fell ? "yes" : "no", v(h.apex_height_mean_m), v(h.apex_height_std_m),
                v(h.forward_speed_mean_mps), v(h.step_length_mean_m), v(h.stance_time_mean_s), v(h.flight_time_mean_s),
                v(h.leg_length_tracking_rms_m), v(h.body_angle_max_deg), v(h.current_saturated_fraction),
                v(h.energy_per_hop_J));
  };
  std::printf("frank-hopping: figures over the last %d hops of each run (Raibert K = %.3g rad/(m/s))\n",
              o.measured_hops, o.K_raibert);
  show("in place", s.in_place);
  show("forward", s.forward);
  show("constant angle", s.constant_angle);
  if (s.constant_angle_runaway_hop)
    std::printf("  constant touchdown angle (K = 0) from the %.3f m/s gait: ran away at hop %.0f (speed off by > %.2f m/s%s)\n",
                s.constant_angle_start_speed_mps.value_or(NAN), *s.constant_angle_runaway_hop, o.runaway_margin,
                s.constant_angle.fell ? ", then fell" : "");
  else
    std::printf("  constant touchdown angle: did not run away in %d hops\n", s.constant_angle.hops);
  std::printf("  simulated %.3f s in %.3f s wall: %.2fx real time; faults %u\n", simulated, wall, simulated / wall,
              s.faults);
  const bool ok = s.faults == 0 && !s.in_place.fell && !s.forward.fell && s.in_place.hops >= o.hops_in_place &&
                  s.forward.hops >= o.hops_forward;
  return {s, ok ? Status::ok : Status::failed};
}

}  // namespace monopod
