// `monopod run hosm-landing-map`: the landing of hosm-spring-failure over a grid of touchdown
// CoM offsets (from the foot's vertical) and touchdown speeds; for each cell the three
// spring-force variants run until `horizon`, once with the paper's law in flight and once
// with `landing_law` (the flight foot-placement law). Writes DIR/landing_map.csv (one row per
// cell: cx, speed, and per variant and law whether it is up at the horizon and when it fell;
// the landing_law columns are prefixed law_) and prints the surviving area of each. Without a
// folder (a sweep) it only computes: no file, no printing, no wall time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include <monopod/logger.hpp>
#include <scenarios/hosm_spring_failure/simulation.hpp>

namespace monopod {

scenarios::RunLength scenarios::HosmLandingMap::run_length(const HosmLandingMapParams& p) {
  const double t_end = hosm_tracking(p.base).t_end();
  RunLength r{std::min(p.horizon, t_end), p.base.tick, {{"horizon", p.horizon, "s"}}, "base.tick"};
  // the base touchdown's two whole experiments log the whole command
  r.seconds = std::max(r.seconds, HosmSpringFailure::run_length(p.base).seconds);
  r.simulations = 6.0 * p.cx_steps * p.speed_steps + 8.0;  // in double: no int product wraps
  r.simulations_from = {{"cx_steps", double(p.cx_steps), ""}, {"speed_steps", double(p.speed_steps), ""}};
  r.simulations_per = "6 per cell, 8 at the base touchdown";
  return r;
}

scenarios::Outcome<scenarios::HosmLandingMapSummary> scenarios::HosmLandingMap::run(const HosmLandingMapParams& p,
                                                                                  const std::filesystem::path& out) {
  const auto wall0 = std::chrono::steady_clock::now();
  HosmLandingMapSummary s;
  const bool files = !out.empty();
  std::ostringstream csv;
  csv << "cx [m],speed [m/s],hosm_up [-],unbroken_up [-],measured_up [-],hosm_fell [s],unbroken_fell [s],"
         "measured_fell [s],law_hosm_up [-],law_unbroken_up [-],law_measured_up [-],law_hosm_fell [s],"
         "law_unbroken_fell [s],law_measured_fell [s]\n";
  csv.precision(8);
  const double dcx = p.cx_steps > 1 ? (p.cx_max - p.cx_min) / (p.cx_steps - 1) : 0.0;
  const double dv = p.speed_steps > 1 ? (p.speed_max - p.speed_min) / (p.speed_steps - 1) : 0.0;
  s.cell_area_mm_m_per_s = 1000.0 * dcx * dv;
  HosmMapVariant* const acc[2][3] = {{&s.hosm, &s.unbroken, &s.measured},
                                     {&s.law_hosm, &s.law_unbroken, &s.law_measured}};
  // the spring-damping law's gain table: the same for every cell (built once, read-only)
  const laws::SpringModeGainTable gains = hosm_spring_mode_gains(p.base);
  HosmRunOptions ro;
  ro.spring_mode_gains = &gains;
  bool superset = true;  // every hosm cell the paper's law keeps, landing_law keeps too
  for (int j = 0; j < p.speed_steps; ++j) {
    if (files) std::fprintf(stderr, "hosm-landing-map: speed %d of %d\n", j + 1, p.speed_steps);
    for (int i = 0; i < p.cx_steps; ++i) {
      bool paper_up = false;
      for (int law = 0; law < 2; ++law) {
        const HosmSpringFailureParams o = hosm_map_cell(p, i, j, law == 0 ? HosmLandingLaw::paper : p.landing_law);
        if (law == 0) csv << o.touchdown_cx << ',' << o.touchdown_speed;
        const auto r = simulate_hosm_spring_failure(o, ro);
        const HosmVariantRun* runs[3] = {&r.hosm, &r.unbroken, &r.measured};
        bool up[3];
        for (int k = 0; k < 3; ++k) {
          up[k] = hosm_map_up(*runs[k], p.horizon);
          acc[law][k]->cells += 1;
          acc[law][k]->survived += up[k] ? 1 : 0;
          s.simulated_s += runs[k]->simulated_s;
          s.faults |= static_cast<unsigned>(runs[k]->faults);
        }
        if (law == 0) paper_up = up[0];
        else if (paper_up && !up[0]) superset = false;
        for (bool u : up) csv << ',' << (u ? 1 : 0);
        for (const auto* run : runs) {
          csv << ',';
          if (run->fell_time_s) csv << *run->fell_time_s;
        }
      }
      csv << '\n';
    }
  }
  for (auto* row : acc)
    for (int k = 0; k < 3; ++k) {
      HosmMapVariant* a = row[k];
      a->area_mm_m_per_s = a->survived * s.cell_area_mm_m_per_s;
      a->grid_area_mm_m_per_s = a->cells * s.cell_area_mm_m_per_s;
      a->fraction = a->cells > 0 ? static_cast<double>(a->survived) / a->cells : 0.0;
    }
  // The figures by law name: cells_up.<law>.<variant>, superset_of_paper.<law>, best_law (of
  // the two laws mapped).
  const auto cells = [&](HosmMapCells& c, int law) {
    c.hosm = acc[law][0]->survived;
    c.unbroken = acc[law][1]->survived;
    c.measured = acc[law][2]->survived;
  };
  cells(s.cells_up.paper, 0);
  std::optional<long>* sup = nullptr;
  switch (p.landing_law) {
    case HosmLandingLaw::paper: break;
    case HosmLandingLaw::flight_zero_momentum:
      cells(s.cells_up.flight_zero_momentum, 1), sup = &s.superset_of_paper.flight_zero_momentum;
      break;
    case HosmLandingLaw::flight_com_over_foot:
      cells(s.cells_up.flight_com_over_foot, 1), sup = &s.superset_of_paper.flight_com_over_foot;
      break;
    case HosmLandingLaw::flight_stance_effort:
      cells(s.cells_up.flight_stance_effort, 1), sup = &s.superset_of_paper.flight_stance_effort;
      break;
    case HosmLandingLaw::takeoff_stance_effort:
      cells(s.cells_up.takeoff_stance_effort, 1), sup = &s.superset_of_paper.takeoff_stance_effort;
      break;
    case HosmLandingLaw::takeoff_spring_damping:
      cells(s.cells_up.takeoff_spring_damping, 1), sup = &s.superset_of_paper.takeoff_spring_damping;
      break;
  }
  if (sup) *sup = superset ? 1 : 0;
  s.best_law = sup && superset && s.law_hosm.survived > s.hosm.survived ? p.landing_law : HosmLandingLaw::paper;
  // The paper's touchdown (the base parameters): hosm-spring-failure's whole experiment with
  // the rigid comparison, once per law, for how each comes to rest and tracks (the map's cells
  // end at the horizon, before the command).
  if (files) std::fprintf(stderr, "hosm-landing-map: the base touchdown, whole command, both laws\n");
  s.at_paper_touchdown.paper = hosm_map_touchdown_run(p.base, HosmLandingLaw::paper, ro, &s.simulated_s);
  s.at_paper_touchdown.landing_law = hosm_map_touchdown_run(p.base, p.landing_law, ro, &s.simulated_s);
  // Integrator faults in single cells are map entries (the cell counts as down), not a failed map.
  if (!files) return {s, Status::ok, std::nullopt, {}};
  sim::write_whole_file(out / "landing_map.csv", [&](std::ostream& f) { f << csv.str(); });
  s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  std::printf("hosm-landing-map: cells up at t = %.3g s (of %ld), area in mm x m/s\n", p.horizon, s.hosm.cells);
  std::printf("  variant   paper's law        landing_law = %s\n",
              std::string(monopod::params::choice_name(p.landing_law)).c_str());
  const auto print_rest = [&] {
    std::printf("  hosm cells of the paper's law kept by landing_law: %s; best_law = %s\n",
                superset ? "all" : "not all", std::string(monopod::params::choice_name(s.best_law)).c_str());
  };
  const std::pair<const char*, int> names[3] = {{"hosm", 0}, {"unbroken", 1}, {"measured", 2}};
  for (const auto& [name, k] : names)
    std::printf("  %-9s %4ld  %-10.3g   %4ld  %.3g\n", name, acc[0][k]->survived, acc[0][k]->area_mm_m_per_s,
                acc[1][k]->survived, acc[1][k]->area_mm_m_per_s);
  print_rest();
  const auto& tp = s.at_paper_touchdown.paper;
  const auto& tl = s.at_paper_touchdown.landing_law;
  const auto num = [](std::optional<double> v, const char* fmt) {
    if (!v) return std::string("null");
    char b[32];
    std::snprintf(b, sizeof b, fmt, *v);
    return std::string(b);
  };
  std::printf("  at the base touchdown (cx %.3g mm, %.3g m/s), whole command: paper's law | landing_law\n",
              1000 * p.base.touchdown_cx, p.base.touchdown_speed);
  std::printf("    fell                                   %-8s %s\n", tp.fell ? "yes" : "no", tl.fell ? "yes" : "no");
  std::printf("    flights after the second landing       %-8ld %ld\n", tp.flights_after_second_landing,
              tl.flights_after_second_landing);
  std::printf("    settled after the second landing [s]   %-8s %s\n",
              num(tp.settled_after_second_landing_s, "%.3f").c_str(),
              num(tl.settled_after_second_landing_s, "%.3f").c_str());
  const std::optional<double> ratio =
      tp.tracking_rms_vs_command_rad && tl.tracking_rms_vs_command_rad
          ? std::optional<double>(*tl.tracking_rms_vs_command_rad / *tp.tracking_rms_vs_command_rad)
          : std::nullopt;
  std::printf("    tracking RMS qa - qc [rad]             %-8s %s (%s x the paper's law)\n",
              num(tp.tracking_rms_vs_command_rad, "%.4f").c_str(), num(tl.tracking_rms_vs_command_rad, "%.4f").c_str(),
              num(ratio, "%.3g").c_str());
  std::printf("    rigid comparison complete              %-8s %s\n", tp.rigid_complete ? "yes" : "no",
              tl.rigid_complete ? "yes" : "no");
  return {s, Status::ok, std::nullopt, {}};
}

}  // namespace monopod
