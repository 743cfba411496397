// The hosm-spring-failure scenario end to end, against the paper's figures (Gamba, Leite &
// Featherstone, Section VI), each figure defined as the paper defines it. Tolerances and why:
//   - failure time: fitted (touchdown_q2 = -25.3 mm was chosen so that the failure falls at
//     the paper's 0.0114 s; 0.1 mm of q2 moves it by 0.027 ms), so 0.05 ms, and the summary
//     says it is fitted.
//   - peak compression: what the model gives from this touchdown, 187 +- 3 mm (an independent
//     implementation of the same reading gives 186.6 mm); the paper's 164 mm (it also prints
//     16.7 cm, and gives no touchdown state) is not reproduced.
//   - lift-off: the paper's 0.1456 s is when the ground force reaches zero (the foot unloads
//     inside the contact's deformation zone, within 2 ms of it), several ms before the foot
//     leaves the surface (the located lift-off).
//   - hop and second compression: predictions of the fitted touchdown; over the plausible
//     touchdowns (q2 from -22 to -28.2 mm) touchdown moves by 11 ms, the height by 2 cm:
//     touchdown within 30 ms, height within 3 cm, second compression within 20 mm.
//   - estimates: the implicit observer ends within 1 % on Ks (the paper: "near 1000") and 5 %
//     on the weakly excited Ds.
//   - Tc: at the balanced pose of each hold (the paper's reading); the logged Tc over the
//     second half of each hold must agree with it within 2 % (the robot is near its balanced
//     pose there), which checks the balance-point computation against the controller's own
//     Tc. The paper's 0.2507 s at 0.8 rad is reached within 3 %; its 0.1562 s at -0.6 rad is
//     not (the table marks it).
//   - the command starts when the robot has come to rest (track_start = settled).
//   - the rigid run starts with the foot held (the default): its foot stays on the ground.
//   - the variants' outcomes are not asserted at one point (at 0 mm offset which variant
//     survives is close to chance): the survival fractions over the neighbourhood are (the
//     last test case).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

#include <scenarios/hosm_spring_failure/simulation.hpp>

using namespace monopod;

TEST_CASE("hosm-spring-failure: landing, failure, hop, estimates and tracking within stated tolerances") {
  const scenarios::HosmSpringFailureParams o;
  CHECK(o.track_start == scenarios::HosmTrackStart::settled);
  CHECK(o.rigid_start == scenarios::HosmRigidStart::foot_held);
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  MESSAGE("failure " << s.spring_failure_time_s.value_or(NAN) << " s, peak " << s.landing_max_compression_m
                     << " m, lift-off force zero " << s.liftoff_force_zero_s.value_or(NAN) << " s, surface "
                     << s.liftoff_surface_s.value_or(NAN) << " s, touchdown " << s.hop_touchdown_s.value_or(NAN)
                     << " s, " << s.hop_max_foot_height_m.value_or(NAN) << " m, second "
                     << s.second_landing_max_compression_m.value_or(NAN) << " m, tracking from "
                     << s.tracking_start_s << " s, Ks " << s.Ks_hat_final.value_or(NAN) << ", Ds "
                     << s.Ds_hat_final.value_or(NAN) << ", Tc balanced " << s.Tc_balanced_min_s.value_or(NAN)
                     << " .. " << s.Tc_balanced_max_s.value_or(NAN) << ", RMS vs theory "
                     << s.tracking_rms_vs_theory_rad.value_or(NAN));
  CHECK(s.faults == 0u);
  REQUIRE(s.spring_failure_time_s);
  CHECK(s.spring_failure_time_fitted);
  CHECK(std::abs(*s.spring_failure_time_s - 0.0114) < 5e-5);
  CHECK(std::abs(s.landing_max_compression_m - 0.187) < 0.003);
  REQUIRE((s.liftoff_force_zero_s && s.liftoff_surface_s));
  CHECK(*s.liftoff_surface_s == *s.hop_liftoff_s);
  CHECK(std::abs(*s.liftoff_force_zero_s - 0.1456) < 0.002);
  CHECK(*s.liftoff_surface_s - *s.liftoff_force_zero_s > 0.003);
  REQUIRE((s.hop_touchdown_s && s.hop_max_foot_height_m && s.second_landing_max_compression_m));
  CHECK(std::abs(*s.hop_touchdown_s - 0.7510) < 0.030);
  CHECK(std::abs(*s.hop_max_foot_height_m - 0.45) < 0.03);
  CHECK(std::abs(*s.second_landing_max_compression_m - 0.062) < 0.02);
  REQUIRE((s.Ks_hat_final && s.Ds_hat_final));
  CHECK(*s.Ks_hat_final == doctest::Approx(s.Ks_true).epsilon(0.01));
  CHECK(*s.Ds_hat_final == doctest::Approx(s.Ds_true).epsilon(0.05));
  // Tracking from rest: settled after the hop's landing, before the cap.
  CHECK(s.tracking_start_settled);
  REQUIRE(s.settled_after_second_landing_s);
  CHECK(s.tracking_start_s > *s.hop_touchdown_s);
  CHECK(s.tracking_start_s < o.t_track_max);
  // Tc at the balanced pose of each hold, and as logged there.
  REQUIRE((s.Tc_balanced_min_s && s.Tc_balanced_max_s));
  REQUIRE(s.holds.size() >= 7);
  for (const auto& h : s.holds) {
    REQUIRE(h.Tc_logged_mean_s);
    MESSAGE("hold at " << h.t_start_s << " s, qc " << h.qc_rad << " rad: Tc balanced " << h.Tc_balanced_s
                       << " s, logged " << *h.Tc_logged_mean_s << " s, qa " << h.qa_logged_mean_rad.value_or(NAN));
    CHECK(*h.Tc_logged_mean_s == doctest::Approx(h.Tc_balanced_s).epsilon(0.02));
  }
  CHECK(*s.Tc_balanced_max_s == doctest::Approx(0.2507).epsilon(0.03));
  // the hold at -0.6 rad carries the smallest balanced Tc
  bool low_found = false;
  for (const auto& h : s.holds)
    if (std::abs(h.qc_rad + 0.6) < 1e-12) low_found = h.Tc_balanced_s == *s.Tc_balanced_min_s;
  CHECK(low_found);
  REQUIRE(s.tracking_rms_vs_theory_rad);
  CHECK(*s.tracking_rms_vs_theory_rad < 0.08);
  // The rigid run, started with the foot held, keeps its foot on the ground.
  REQUIRE(s.rigid_start_foot_vy_mps);
  CHECK(*s.rigid_start_foot_vy_mps == 0.0);
  CHECK(s.rigid_flights.empty());
  // The failure is one located event per run, logged with the state at the threshold.
  int failures = 0;
  for (const auto& e : r.hosm.events)
    if (std::string_view(e.name) == "spring_failure") {
      ++failures;
      CHECK(e.x_before(3) == doctest::Approx(-o.failure_compression).epsilon(1e-9));
      CHECK(e.x_before(11) == 1.0);
      CHECK(e.x_after(11) == o.failure_fraction);
    }
  CHECK(failures == 1);
  // Not applicable is an empty field: the variants without an observer write no "nan".
  const auto dir = std::filesystem::temp_directory_path() / "monopod_hosm_csv_test";
  std::filesystem::create_directories(dir);
  const std::pair<const scenarios::HosmVariantRun*, const char*> runs[] = {
      {&r.hosm, "hosm.csv"}, {&r.unbroken, "unbroken.csv"}, {&r.measured, "measured.csv"}};
  for (const auto& [run, name] : runs) {
    scenarios::write_hosm_csv(*run, (dir / name).string());
    std::ifstream f(dir / name);
    std::stringstream text;
    text << f.rdbuf();
    const std::string t = text.str();
    CHECK_MESSAGE(t.find("nan") == std::string::npos, name);
    CHECK_MESSAGE(t.find("inf") == std::string::npos, name);
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("track_start = settled: the first time the rates have stayed below the thresholds for settle_window") {
  scenarios::HosmSpringFailureParams o;  // 0.05 rad/s, 5 mm/s, 0.2 s
  std::vector<scenarios::HosmRow> rows;
  for (int i = 0; i <= 1000; ++i) {
    scenarios::HosmRow r{};
    r.t = 1e-3 * i;
    r.fy = 20.0;
    r.dq1 = i < 300 ? 0.2 : 0.01;          // quiet from 0.300 s
    r.dq2 = i == 450 ? 0.006 : 0.001;      // one spring-rate spike at 0.450 s restarts the window
    r.dq3 = -0.01;
    if (i >= 700 && i < 720) r.fy = 0.0;   // unloaded 0.700-0.719 s: not settled
    rows.push_back(r);
  }
  const auto t = scenarios::hosm_detail::settled_time(rows, o);
  REQUIRE(t);
  CHECK(*t == doctest::Approx(0.651).epsilon(1e-12));  // quiet from 0.451 s, 0.2 s later
  o.settle_window = 0.25;                                // 0.451 .. 0.701 is broken at 0.700
  const auto t3 = scenarios::hosm_detail::settled_time(rows, o);
  REQUIRE(t3);
  CHECK(*t3 == doctest::Approx(0.970).epsilon(1e-12));  // quiet again from 0.720 s
  o.settle_rate = 0.005;                                 // |q1'| = 0.01 never below
  CHECK_FALSE(scenarios::hosm_detail::settled_time(rows, o));
}

TEST_CASE("hosm-landing-map cell: a settling run that does not settle is the second run, exactly") {
  // Cell (0.5 mm, 3 m/s), the paper's law: the measured variant is up at the horizon and
  // not at rest by the cap (4.048 s), so its second run (the command at t_track_max, beyond
  // the preview's reach up to the horizon) repeats the first; the reuse takes the first
  // run's record at the horizon instead of running it.
  const scenarios::HosmLandingMapParams p;
  const auto o = scenarios::hosm_map_cell(p, 11, 0, scenarios::HosmLandingLaw::paper);
  scenarios::HosmRunOptions run_both;
  run_both.reuse_unsettled = false;
  const auto a = scenarios::simulate_hosm_spring_failure(o, run_both);
  const auto b = scenarios::simulate_hosm_spring_failure(o);
  CHECK_FALSE(a.measured.reused_settling_run);
  REQUIRE(b.measured.reused_settling_run);
  CHECK(scenarios::hosm_map_up(b.measured, p.horizon));
  CHECK(b.measured.settle_simulated_s > p.horizon + 2.0);  // the settling run went on to the cap
  const std::pair<const scenarios::HosmVariantRun*, const scenarios::HosmVariantRun*> pairs[3] = {
      {&a.hosm, &b.hosm}, {&a.unbroken, &b.unbroken}, {&a.measured, &b.measured}};
  for (const auto& [pa, pb] : pairs) {
    const scenarios::HosmVariantRun &x = *pa, &y = *pb;
    CHECK(x.simulated_s == y.simulated_s);
    CHECK(x.fell_time_s == y.fell_time_s);
    CHECK(x.faults == y.faults);
    CHECK(x.t_track == y.t_track);
    CHECK(x.t_end == y.t_end);
    CHECK(x.track_settled == y.track_settled);
    CHECK(x.steps.accepted == y.steps.accepted);
    CHECK(x.steps.rejected == y.steps.rejected);
    CHECK(x.steps.rhs_evals == y.steps.rhs_evals);
    REQUIRE(x.rows.size() == y.rows.size());
    REQUIRE(x.events.size() == y.events.size());
    bool rows_equal = true;
    for (std::size_t i = 0; i < x.rows.size(); ++i)
      rows_equal = rows_equal && x.rows[i].t == y.rows[i].t && x.rows[i].q1 == y.rows[i].q1 &&
                   x.rows[i].q2 == y.rows[i].q2 && x.rows[i].q3 == y.rows[i].q3 && x.rows[i].dq2 == y.rows[i].dq2 &&
                   x.rows[i].tau3 == y.rows[i].tau3 && x.rows[i].fy == y.rows[i].fy;
    CHECK(rows_equal);
    bool events_equal = true;
    for (std::size_t i = 0; i < x.events.size(); ++i)
      events_equal = events_equal && x.events[i].t == y.events[i].t && x.events[i].x_after == y.events[i].x_after;
    CHECK(events_equal);
  }
}

TEST_CASE("track_start = fixed starts the command at t_track") {
  scenarios::HosmSpringFailureParams o;
  o.track_start = scenarios::HosmTrackStart::fixed;
  o.stop_at = 2.2;
  o.rigid = false;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  CHECK(s.tracking_start_s == o.t_track);
  CHECK_FALSE(s.tracking_start_settled);
  CHECK_FALSE(s.settled_after_second_landing_s);
  bool started = false;
  for (const auto& e : r.hosm.events) started = started || std::string_view(e.name) == "track_start";
  CHECK(started);
}

// Survival over the neighbourhood of the paper's landing (the default grid: CoM offset -0.5 ..
// +0.5 mm in 5, touchdown q2 -28.2 .. -22 mm in 3, controller period 0.5, 1, 2 ms: 45 points),
// as fractions: the intact spring assumed (the paper's motivation) survives nowhere, the
// observer's estimate more often than the true spring force (docs/modeling.md says why the
// true force is not the best: the outcome is decided by the landing transient), and the
// fractions are the points' outcomes counted. The points do not depend on the thread count.
TEST_CASE("hosm-spring-failure: survival fractions over the neighbourhood of the landing") {
  scenarios::HosmSpringFailureParams o;
  const auto sv = scenarios::hosm_survival(o);
  REQUIRE(sv.points.size() == 45);
  REQUIRE((sv.hosm.fraction && sv.unbroken.fraction && sv.measured.fraction));
  MESSAGE("survival: hosm " << *sv.hosm.fraction << ", unbroken " << *sv.unbroken.fraction << ", measured "
                            << *sv.measured.fraction);
  long up[3] = {0, 0, 0};
  for (const auto& p : sv.points) {
    CHECK(p.faults == 0u);
    up[0] += p.hosm_up, up[1] += p.unbroken_up, up[2] += p.measured_up;
    CHECK(p.hosm_up == !p.hosm_fell_s.has_value());
  }
  CHECK(sv.hosm.survived == up[0]);
  CHECK(*sv.hosm.fraction == doctest::Approx(up[0] / 45.0).epsilon(1e-12));
  CHECK(*sv.measured.fraction == doctest::Approx(up[2] / 45.0).epsilon(1e-12));
  CHECK(*sv.unbroken.fraction == 0.0);
  CHECK(*sv.hosm.fraction > *sv.measured.fraction);
  CHECK(*sv.hosm.fraction > 0.0);
  CHECK(*sv.hosm.fraction < 1.0);  // a neighbourhood, not a region of attraction that holds it all
  // one thread against three on a three-point grid: the same outcomes
  o.survival.cx_steps = 3;
  o.survival.q2_steps = 1;
  o.survival.tick_steps = 1;
  o.survival.tick_min = o.survival.tick_max = 1e-3;
  o.survival.threads = 1;
  const auto a = scenarios::hosm_survival(o);
  o.survival.threads = 3;
  const auto b = scenarios::hosm_survival(o);
  REQUIRE(a.points.size() == 3);
  REQUIRE(b.points.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(a.points[i].hosm_up == b.points[i].hosm_up);
    CHECK(a.points[i].measured_up == b.points[i].measured_up);
    CHECK(a.points[i].hosm_fell_s == b.points[i].hosm_fell_s);
  }
  o.survival.enabled = false;
  CHECK_FALSE(scenarios::hosm_survival(o).hosm.fraction);
}
