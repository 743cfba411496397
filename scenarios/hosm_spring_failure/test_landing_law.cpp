// The landing law of hosm-spring-failure (landing_law, laws/balance/flight_foot_placement.hpp) against the
// paper's, on the scenario itself:
//   - landing_law = paper (the default) leaves the paper's experiment as it was before the
//     flight law existed: the figures below were measured on the scenario before the change
//     (printed to 4-5 digits by `monopod run hosm-spring-failure`); tolerance 1e-4 relative;
//   - a touchdown of the hosm-landing-map grid (CoM 2 mm off the foot's vertical, 3.5 m/s)
//     where the paper's law falls and the flight law aiming at the least stance effort stays
//     up until the map's horizon (2 s), with the foot placed as it aims (cx at the second
//     touchdown within 1 mm of the paper's run's offset is not asked: it is a prediction).
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include <Eigen/Eigenvalues>

#include <scenarios/hosm_spring_failure/simulation.hpp>

using namespace monopod;

TEST_CASE("hosm-spring-failure: landing_law = paper is the paper's experiment, unchanged") {
  scenarios::HosmSpringFailureParams o;
  CHECK(o.landing_law == scenarios::HosmLandingLaw::paper);
  o.track_start = scenarios::HosmTrackStart::fixed;  // the figures were measured with the command at 2.011 s
  o.rigid = false;
  o.stop_at = 2.0;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  REQUIRE((s.spring_failure_time_s && s.hop_liftoff_s && s.hop_touchdown_s && s.second_landing_max_compression_m));
  CHECK(*s.spring_failure_time_s == doctest::Approx(0.01141).epsilon(1e-3));
  CHECK(*s.hop_liftoff_s == doctest::Approx(0.1518).epsilon(1e-3));
  CHECK(*s.hop_touchdown_s == doctest::Approx(0.7697).epsilon(1e-4));
  CHECK(*s.second_landing_max_compression_m == doctest::Approx(0.07217).epsilon(1e-3));
  CHECK_FALSE(s.variants.hosm.fell);
  REQUIRE(s.variants.unbroken.fell_time_s);
  REQUIRE(s.variants.measured.fell_time_s);
  CHECK(*s.variants.unbroken.fell_time_s == doctest::Approx(0.214).epsilon(1e-9));
  CHECK(*s.variants.measured.fell_time_s == doctest::Approx(1.055).epsilon(1e-9));
}

TEST_CASE("hosm-landing-map cell (2 mm, 3.5 m/s): the paper's law falls, the flight law stays up") {
  scenarios::HosmSpringFailureParams o;
  o.touchdown_cx = 0.002;
  o.touchdown_speed = 3.5;
  o.stop_at = 2.0;
  o.rigid = false;
  const auto paper = scenarios::simulate_hosm_spring_failure(o);
  o.landing_law = scenarios::HosmLandingLaw::flight_stance_effort;
  const auto flight = scenarios::simulate_hosm_spring_failure(o);
  const auto sp = scenarios::summarize(paper, o), sf = scenarios::summarize(flight, o);
  MESSAGE("paper: fell " << sp.variants.hosm.fell_time_s.value_or(NAN) << " s; flight law: fell "
                         << sf.variants.hosm.fell_time_s.value_or(NAN) << " s, touchdown cx "
                         << sf.variants.hosm.second_touchdown_cx_m.value_or(NAN) << " m, flight |tau3| max "
                         << sf.variants.hosm.flight_tau3_max_Nm.value_or(NAN) << " N m");
  CHECK(paper.hosm.faults == Fault::none);
  CHECK(flight.hosm.faults == Fault::none);
  CHECK(sp.variants.hosm.fell);
  CHECK_FALSE(sf.variants.hosm.fell);
  CHECK(flight.hosm.simulated_s >= 2.0 - 1e-9);
  // the law switched in and out: a hop, located, ended by a touchdown
  REQUIRE(sf.variants.hosm.hop_touchdown_s);
  REQUIRE(sf.variants.hosm.second_touchdown_cx_m);
}

// ---- landing_law = takeoff_spring_damping (laws/balance/spring_mode_balance.hpp) ----------

TEST_CASE("SpringModeBalance: the design places the six eigenvalues; the paper's gains leave the spring ringing") {
  using Law = laws::SpringModeBalance<laws::SpringSource::signal, laws::StiffnessSource::estimate>;
  const robots::SpringyDip<double> robot{robots::presets::hosm()};
  laws::SpringModeBalanceParams p;
  const Law law{robot, p};
  for (const double qa : {0.0, 0.8, -0.6}) {
    const auto d = law.design(qa, 1000.0);  // the failed spring: K 1000, D 8
    REQUIRE(d.ok);
    // the requested roots: pole (three times), -1/Tc, and the spring pair at -zeta w_s +- i w_s sqrt(1 - zeta^2)
    const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> es(d.A + d.B * d.k);
    const auto ev = es.eigenvalues();
    int pair = 0, real_poles = 0, tc_pole = 0;
    for (int i = 0; i < 6; ++i) {
      const std::complex<double> l = ev(i);
      if (std::abs(l.imag()) > 1.0) {
        ++pair;
        CHECK(l.real() == doctest::Approx(-p.spring_zeta * d.w_s).epsilon(1e-4));
        CHECK(std::abs(l) == doctest::Approx(d.w_s).epsilon(1e-4));
      } else if (std::abs(l.real() - p.pole) < 0.05) {
        ++real_poles;  // a triple root: computed to about cbrt(rounding) apart
      } else {
        CHECK(l.real() == doctest::Approx(-1.0 / d.Tc).epsilon(1e-4));
        ++tc_pole;
      }
    }
    CHECK(pair == 2);
    CHECK(real_poles == 3);
    CHECK(tc_pole == 1);
    // the paper's law (eq. 16: no spring gains) on the same linear model: its slowest
    // oscillatory pair is the spring's, decaying at less than 2 /s (0.69 s measured in the scenario)
    const auto bp = robots::balance_point(
        robots::SpringyDip<double>{[&] {
          auto rp = robots::presets::hosm();
          rp.K = 1000.0;
          rp.D = 8.0;
          return rp;
        }()},
        qa, robots::Angle::absolute);
    const auto g = laws::balance_gains(laws::characteristic_coefficients(p.pole, p.pole, p.pole, -1.0 / bp.Tc), bp.Y1, bp.Y2);
    Eigen::Matrix<double, 1, 6> kp;
    kp << g.kL, g.kd, g.kdd, g.kq, 0.0, 0.0;
    const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> ep(d.A + d.B * kp);
    double slowest_oscillation = -1e9;
    for (int i = 0; i < 6; ++i)
      if (std::abs(ep.eigenvalues()(i).imag()) > 10.0)
        slowest_oscillation = std::max(slowest_oscillation, ep.eigenvalues()(i).real());
    MESSAGE("qa " << qa << ": paper's spring pair decays at " << -slowest_oscillation << " /s, the law's at "
                  << p.spring_zeta * d.w_s << " /s");
    CHECK(slowest_oscillation < 0.0);
    CHECK(slowest_oscillation > -2.0);
  }
  // every grid point of the schedule has its balance point and a controllable (A, B)
  int designed = 0;
  for (int j = 0; j < Law::K_points; ++j)
    for (int i = 0; i < Law::qa_points; ++i) designed += law.design(Law::qa_lo + Law::qa_step * i, law.stiffness_at(j)).ok;
  CHECK(designed == Law::K_points * Law::qa_points);
  // the schedule: at a grid point the interpolated gains are the design's
  const auto d = law.design(0.0, 1000.0);
  CHECK((law.gains(0.0, 1000.0) - d.k).norm() < 1e-9 * d.k.norm());
}

TEST_CASE("SpringModeBalance: spring_zeta >= 1 places the spring pair as two real roots -w_s (zeta -+ sqrt(zeta^2 - 1))") {
  using Law = laws::SpringModeBalance<laws::SpringSource::model, laws::StiffnessSource::model>;
  const robots::SpringyDip<double> robot{robots::presets::hosm()};
  for (const double zeta : {1.0, 2.0}) {
    laws::SpringModeBalanceParams p;
    p.spring_zeta = zeta;
    const Law law{robot, p};
    const auto d = law.design(0.0, 1000.0);
    REQUIRE(d.ok);
    // the characteristic polynomial of A + B k against the requested roots' (no root pairing needed)
    const Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>> es(d.A + d.B * d.k);
    const double r = std::sqrt(zeta * zeta - 1.0);
    const double want[6] = {p.pole, p.pole, p.pole, -1.0 / d.Tc, -d.w_s * (zeta - r), -d.w_s * (zeta + r)};
    for (const double root : want) {
      std::complex<double> prod = 1.0;  // det(root I - (A + B k)) / scale: zero at a placed root
      for (int i = 0; i < 6; ++i) prod *= (root - es.eigenvalues()(i)) / std::max(1.0, std::abs(root));
      CHECK(std::abs(prod) < 1e-6);
    }
    double largest_imag = 0.0;
    for (int i = 0; i < 6; ++i) largest_imag = std::max(largest_imag, std::abs(es.eigenvalues()(i).imag()));
    CHECK(largest_imag < 0.05 * d.w_s);  // no oscillatory pair left (the triple root splits by ~cbrt(rounding))
  }
  laws::SpringModeBalanceParams bad;
  bad.spring_zeta = 0.0;
  CHECK_THROWS_AS(Law(robot, bad), std::invalid_argument);
}

TEST_CASE("SpringModeBalance: a gain table built once gives the law its own designs; one built for another robot is refused") {
  using Law = laws::SpringModeBalance<laws::SpringSource::signal, laws::StiffnessSource::estimate>;
  using Other = laws::SpringModeBalance<laws::SpringSource::model, laws::StiffnessSource::model>;
  const robots::SpringyDip<double> robot{robots::presets::hosm()};
  const laws::SpringModeBalanceParams p;
  const laws::SpringModeGainTable table = Other::gain_table(robot, p);  // any sources: the same designs
  const Law own{robot, p}, shared{robot, p, table};
  bool same = true;
  for (std::size_t i = 0; i < table.gains.size(); ++i)
    same = same && own.table().gains[i] == shared.table().gains[i] && own.table().ok[i] == shared.table().ok[i];
  CHECK(same);
  const Eigen::Vector3d q(0.3, -0.02, -0.25), dq(0.1, 0.05, -0.2);
  const auto a = own.solve(q, dq, 0.01, 15.0, 1000.0), b = shared.solve(q, dq, 0.01, 15.0, 1000.0);
  CHECK(a.tau3 == b.tau3);
  CHECK(a.tau3 != 0.0);
  auto stiffer = robots::presets::hosm();
  stiffer.K *= 2.0;
  CHECK_THROWS_AS(Law(robots::SpringyDip<double>{stiffer}, p, table), std::invalid_argument);
  laws::SpringModeBalanceParams q2 = p;
  q2.spring_zeta = 0.5;
  CHECK_THROWS_AS(Law(robot, q2, table), std::invalid_argument);
}

TEST_CASE("takeoff_spring_damping at the paper's touchdown: at rest within 1.5 s of the second landing, tracks as the paper's law") {
  scenarios::HosmSpringFailureParams o;
  o.survival.enabled = false;
  const auto paper = scenarios::simulate_hosm_spring_failure(o);
  const auto sp = scenarios::summarize(paper, o);
  o.landing_law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  const auto damped = scenarios::simulate_hosm_spring_failure(o);
  const auto sd = scenarios::summarize(damped, o);
  const auto& h = sd.variants.hosm;
  MESSAGE("paper: settled " << sp.settled_after_second_landing_s.value_or(NAN) << " s after the second landing, RMS "
                            << sp.tracking_rms_vs_command_rad.value_or(NAN) << "; takeoff_spring_damping: settled "
                            << sd.settled_after_second_landing_s.value_or(NAN) << " s, flights after the second landing "
                            << h.flights_after_second_landing << ", RMS " << sd.tracking_rms_vs_command_rad.value_or(NAN));
  CHECK(sd.faults == 0u);
  CHECK_FALSE(sd.fell);
  REQUIRE(sd.settled_after_second_landing_s);
  CHECK(sd.tracking_start_settled);
  CHECK(*sd.settled_after_second_landing_s <= 1.5);
  // not the target (none): the first rebound of the second landing still lifts off (a 14 cm
  // flight); docs/modeling.md gives the measured reason. Asserted so that a change shows.
  CHECK(h.flights_after_second_landing <= 1);
  REQUIRE(sp.tracking_rms_vs_command_rad);
  REQUIRE(sd.tracking_rms_vs_command_rad);
  CHECK(*sd.tracking_rms_vs_command_rad <= 1.2 * *sp.tracking_rms_vs_command_rad);
  // the rigid comparison runs through the whole command
  REQUIRE_FALSE(damped.rigid.empty());
  CHECK(damped.rigid_faults == Fault::none);
  CHECK(damped.rigid.back().t >= damped.t_end - o.tick);
  REQUIRE(sd.tracking_rms_springy_vs_rigid_rad);
}

TEST_CASE("hosm-landing-map cell (-2 mm, 5 m/s): the paper's law falls, takeoff_spring_damping is up at 4 s") {
  scenarios::HosmSpringFailureParams o;
  o.touchdown_cx = -0.002;
  o.touchdown_speed = 5.0;
  o.stop_at = 4.0;
  o.rigid = false;
  o.survival.enabled = false;
  const auto paper = scenarios::simulate_hosm_spring_failure(o);
  o.landing_law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  const auto damped = scenarios::simulate_hosm_spring_failure(o);
  CHECK(paper.hosm.fell_time_s);
  CHECK_FALSE(damped.hosm.fell_time_s);
  CHECK(damped.hosm.faults == Fault::none);
  CHECK(damped.hosm.simulated_s >= 4.0 - 1e-9);
}

TEST_CASE("hosm-landing-map: the base touchdown's rest and tracking figures per law are hosm-spring-failure's own") {
  scenarios::HosmLandingMapParams p;
  p.base.survival.enabled = false;
  const auto law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  const auto t = scenarios::hosm_map_touchdown_run(p.base, law);
  auto o = p.base;
  o.landing_law = law;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto d = scenarios::summarize(r, o);
  CHECK(t.fell == d.fell);
  CHECK(t.flights_after_second_landing == d.variants.hosm.flights_after_second_landing);
  CHECK(t.settled_after_second_landing_s == d.settled_after_second_landing_s);
  CHECK(t.tracking_rms_vs_command_rad == d.tracking_rms_vs_command_rad);
  CHECK(t.rigid_complete == (r.rigid_faults == Fault::none && !r.rigid.empty() && r.rigid.back().t >= r.t_end - o.tick));
  CHECK(t.rigid_complete);
  // the paper's law at its touchdown: three more flights, at rest 4.68 s after the second landing
  const auto q = scenarios::hosm_map_touchdown_run(p.base, scenarios::HosmLandingLaw::paper);
  CHECK_FALSE(q.fell);
  CHECK(q.flights_after_second_landing == 3);
  REQUIRE(q.settled_after_second_landing_s);
  CHECK(*q.settled_after_second_landing_s == doctest::Approx(4.679).epsilon(1e-3));
  REQUIRE(q.tracking_rms_vs_command_rad);
  CHECK(q.rigid_complete);
  // the cell counts are integers (summary.json: 114, not 114.0)
  static_assert(std::is_same_v<decltype(scenarios::HosmMapCells{}.hosm), std::optional<long>>);
  static_assert(std::is_same_v<decltype(scenarios::HosmMapSuperset{}.takeoff_spring_damping), std::optional<long>>);
}

TEST_CASE("takeoff_spring_damping, first_landing_pole: a softer first landing lowers the hop, the spin stays null, the flight after the second landing stays") {
  // docs/modeling.md, "Lowering the hop, damping harder": the default (-20 rad/s = pole) is the
  // law as documented (hop 0.591 m); -3 rad/s lowers the hop to 0.307 m, near the 0.25 m the
  // linear analysis predicted enough, and the 12 cm flight remains (asserted so that a change shows)
  scenarios::HosmSpringFailureParams o;
  o.landing_law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  o.survival.enabled = false;
  o.rigid = false;
  o.stop_at = 2.0;  // the landing, the hop, the second landing and its rebound
  CHECK(o.first_landing_pole == o.pole);
  const auto sd = scenarios::summarize(scenarios::simulate_hosm_spring_failure(o), o).variants.hosm;
  o.first_landing_pole = -3.0;
  const auto ss = scenarios::summarize(scenarios::simulate_hosm_spring_failure(o), o).variants.hosm;
  REQUIRE((sd.hop_max_foot_height_m && ss.hop_max_foot_height_m && sd.hop_liftoff_Hc_Nms && ss.hop_liftoff_Hc_Nms));
  MESSAGE("hop " << *sd.hop_max_foot_height_m << " -> " << *ss.hop_max_foot_height_m << " m, H_c "
                 << *ss.hop_liftoff_Hc_Nms << " N m s, qa at the second touchdown "
                 << ss.second_touchdown_qa_rad.value_or(NAN) << " rad, flights after the second landing "
                 << ss.flights_after_second_landing);
  CHECK(*sd.hop_max_foot_height_m == doctest::Approx(0.591).epsilon(2e-3));
  CHECK(*ss.hop_max_foot_height_m < 0.35);
  CHECK(std::abs(*ss.hop_liftoff_Hc_Nms) < 0.01);  // the take-off law still nulls the spin
  CHECK_FALSE(ss.fell);
  CHECK(ss.flights_after_second_landing >= 1);
}

TEST_CASE("takeoff_spring_damping with spin left (takeoff_rate 5) and an overdamped spring pair (spring_zeta 1.2): no flight after the second landing, and the map's trade-off") {
  // docs/modeling.md, "Lowering the hop, damping harder", "Spin left and damping harder": at the
  // paper's touchdown this measured configuration meets the rest and tracking goals (no flight
  // after the second landing, at rest within 1.5 s of it, RMS within 1.2x the paper's law's, the
  // rigid comparison complete); on the map it loses cells the paper's law keeps, e.g. (4 mm, 3 m/s)
  scenarios::HosmLandingMapParams p;
  p.base.survival.enabled = false;
  p.base.takeoff_rate = 5.0;
  p.base.spring_zeta = 1.2;
  const auto law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  const auto t = scenarios::hosm_map_touchdown_run(p.base, law);
  const auto q = scenarios::hosm_map_touchdown_run(p.base, scenarios::HosmLandingLaw::paper);
  MESSAGE("flights after the second landing " << t.flights_after_second_landing << ", settled "
                                              << t.settled_after_second_landing_s.value_or(NAN) << " s, RMS "
                                              << t.tracking_rms_vs_command_rad.value_or(NAN) << " (paper's law "
                                              << q.tracking_rms_vs_command_rad.value_or(NAN) << ")");
  CHECK_FALSE(t.fell);
  CHECK(t.flights_after_second_landing == 0);
  REQUIRE(t.settled_after_second_landing_s);
  CHECK(*t.settled_after_second_landing_s <= 1.5);
  REQUIRE((t.tracking_rms_vs_command_rad && q.tracking_rms_vs_command_rad));
  CHECK(*t.tracking_rms_vs_command_rad <= 1.2 * *q.tracking_rms_vs_command_rad);
  CHECK(t.rigid_complete);
  // the cell (4 mm, 3 m/s): up with the paper's law at the map's horizon, down with this configuration
  const auto cell = [&](scenarios::HosmLandingLaw l) {
    return scenarios::hosm_map_up(scenarios::simulate_hosm_spring_failure(scenarios::hosm_map_cell(p, 18, 0, l)).hosm,
                                  p.horizon);
  };
  CHECK(scenarios::hosm_map_cell(p, 18, 0, law).touchdown_cx == doctest::Approx(0.004));
  CHECK(cell(scenarios::HosmLandingLaw::paper));
  CHECK_FALSE(cell(law));
}
