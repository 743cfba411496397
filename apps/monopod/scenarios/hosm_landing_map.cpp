// `monopod run hosm-landing-map`: the landing of hosm-spring-failure over a grid of touchdown
// CoM offsets (from the foot's vertical) and touchdown speeds; for each cell the three
// spring-force variants run until `horizon`. Writes DIR/landing_map.csv (one row per cell:
// cx, speed, and per variant whether it is up at the horizon and when it fell) and prints the
// surviving area of each variant.
#include <chrono>
#include <cstdio>
#include <fstream>

#include <monopod/scenarios/hosm_spring_failure.hpp>

namespace monopod {

scenarios::Outcome<scenarios::HosmLandingMapSummary> scenarios::HosmLandingMap::run(const HosmLandingMapParams& p,
                                                                                  const std::filesystem::path& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  HosmLandingMapSummary s;
  std::ofstream csv((out / "landing_map.csv").string());
  csv << "cx [m],speed [m/s],hosm_up [-],unbroken_up [-],measured_up [-],hosm_fell [s],unbroken_fell [s],measured_fell [s]\n";
  csv.precision(8);
  const auto at = [](double lo, double hi, int n, int i) { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); };
  const double dcx = p.cx_steps > 1 ? (p.cx_max - p.cx_min) / (p.cx_steps - 1) : 0.0;
  const double dv = p.speed_steps > 1 ? (p.speed_max - p.speed_min) / (p.speed_steps - 1) : 0.0;
  s.cell_area_mm_m_per_s = 1000.0 * dcx * dv;
  HosmMapVariant* const acc[3] = {&s.hosm, &s.unbroken, &s.measured};
  for (int j = 0; j < p.speed_steps; ++j) {
    std::fprintf(stderr, "hosm-landing-map: speed %d of %d\n", j + 1, p.speed_steps);
    for (int i = 0; i < p.cx_steps; ++i) {
      HosmSpringFailureParams o = p.base;
      o.touchdown_cx = at(p.cx_min, p.cx_max, p.cx_steps, i);
      o.touchdown_speed = at(p.speed_min, p.speed_max, p.speed_steps, j);
      o.stop_at = p.horizon;
      o.rigid = false;
      const auto r = simulate_hosm_spring_failure(o);
      const HosmVariantRun* runs[3] = {&r.hosm, &r.unbroken, &r.measured};
      bool up[3];
      for (int k = 0; k < 3; ++k) {
        up[k] = !runs[k]->fell_time_s && !any(runs[k]->faults) && runs[k]->simulated_s >= p.horizon - 1e-9;
        acc[k]->cells += 1;
        acc[k]->survived += up[k] ? 1 : 0;
        s.simulated_s += runs[k]->simulated_s;
        s.faults |= static_cast<unsigned>(runs[k]->faults);
      }
      csv << o.touchdown_cx << ',' << o.touchdown_speed;
      for (bool u : up) csv << ',' << (u ? 1 : 0);
      for (const auto* run : runs) {
        csv << ',';
        if (run->fell_time_s) csv << *run->fell_time_s;
      }
      csv << '\n';
    }
  }
  for (auto* a : acc) {
    a->area_mm_m_per_s = a->survived * s.cell_area_mm_m_per_s;
    a->fraction = a->cells > 0 ? static_cast<double>(a->survived) / a->cells : 0.0;
  }
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("hosm-landing-map: cells up at t = %.3g s (of %ld), area in mm x m/s\n", p.horizon, s.hosm.cells);
  std::printf("  hosm      %4ld  %.3g\n  unbroken  %4ld  %.3g\n  measured  %4ld  %.3g\n", s.hosm.survived,
              s.hosm.area_mm_m_per_s, s.unbroken.survived, s.unbroken.area_mm_m_per_s, s.measured.survived,
              s.measured.area_mm_m_per_s);
  // Integrator faults in single cells are map entries (the cell counts as down), not a failed map.
  return {s, Status::ok};
}

}  // namespace monopod
