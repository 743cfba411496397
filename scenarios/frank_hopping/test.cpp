// The frank-hopping scenario, shortened for CI (4 hops in place, 10 forward, the
// constant-angle run to its runaway; about 10 s simulated). Tolerances and why:
//   - in place the motion is exactly vertical (symmetric start, theta_td = 0): the hip apex
//     must meet the reference's ballistic target (apex_height) within 1 mm (measured 2e-5 m:
//     the target assumes the stop impact shares the body's momentum with the leg as for a
//     vertical point mass, which is what happens in place), hop to hop within 0.1 mm, and
//     no forward motion (1e-9 m/s).
//   - HOPFL tracking: RMS of L_ref - L in stance below 2 mm (measured 0.6 mm in place,
//     0.85 mm forward): the error comes from the touchdown transient (L'' and L''' of the
//     reference differ from the robot's at touchdown and decay at the designed poles) and
//     from the plant's sharper Coulomb friction (1 mm/s against the controller's 5 cm/s).
//   - currents clipped in under 1 % of the ticks (measured 0.05-0.13 %: one tick per touchdown).
//   - the model's assumptions hold along the run: ground force > 0 in stance, stop force < 0
//     in flight, friction needed |fx/fy| < 0.5.
//   - forward: the speed must be past 0.3 m/s by hop 10 (eq. 22 with the body held upright
//     converges at about 0.46 m/s with theta0 = -3 deg and K = 0.25, docs/modeling.md; the
//     first hops are 0.27, 0.15, 0.51, ...), the body within 5 deg (measured 2.7 deg) and its
//     mean within 2 deg of upright over the measured hops (BodyTrim's integral action; measured
//     -0.12 deg over the last 20 of 30 hops; without it the body leaned +11 deg).
//   - constant touchdown angle (K = 0): it must run away within 6 hops (measured: hop 2).
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <scenarios/frank_hopping/simulation.hpp>

using namespace monopod;

TEST_CASE("frank-hopping: in place, forward and the constant-angle runaway, within stated tolerances") {
  scenarios::FrankHoppingParams o;
  o.hops_in_place = 4;
  o.hops_forward = 10;
  o.measured_hops = 3;
  o.max_runaway_hops = 6;
  const auto r = scenarios::simulate_frank_hopping(o);
  const auto s = scenarios::summarize(r, o);
  const auto& ip = s.in_place;
  const auto& fw = s.forward;
  MESSAGE("in place: apex " << ip.apex_height_mean_m.value_or(NAN) << " +- " << ip.apex_height_std_m.value_or(NAN)
                            << " m, L rms " << ip.leg_length_tracking_rms_m.value_or(NAN) << " m; forward: last hop "
                            << (fw.hop_list.empty() ? NAN : fw.hop_list.back().speed_mps) << " m/s, |phi| "
                            << fw.body_angle_max_deg.value_or(NAN) << " deg; runaway hop "
                            << s.constant_angle_runaway_hop.value_or(NAN));
  CHECK(s.faults == 0u);
  REQUIRE(ip.hops == 4);
  CHECK_FALSE(ip.fell);
  CHECK(std::abs(*ip.apex_height_mean_m - o.reference.apex_height) < 1e-3);
  CHECK(*ip.apex_height_std_m < 1e-4);
  CHECK(std::abs(*ip.forward_speed_mean_mps) < 1e-9);
  for (const auto* run : {&ip, &fw}) {
    CHECK(*run->leg_length_tracking_rms_m < 2e-3);
    CHECK(*run->current_saturated_fraction < 0.01);
    CHECK(*run->min_ground_force_N > 0.0);
    CHECK(*run->max_stop_force_N < 0.0);
    CHECK(*run->max_friction_ratio < 0.5);
  }
  REQUIRE(fw.hops == 10);
  CHECK_FALSE(fw.fell);
  CHECK(fw.hop_list.back().speed_mps > 0.3);
  CHECK(*fw.body_angle_max_deg < 5.0);
  REQUIRE(fw.body_angle_mean_deg);
  CHECK(std::abs(*fw.body_angle_mean_deg) < 2.0);
  REQUIRE(s.forward_speed_mean_mps);
  REQUIRE(s.forward_touchdown_angle_mean_deg);
  REQUIRE(s.constant_angle_runaway_hop);
  CHECK(*s.constant_angle_runaway_hop <= 6);
  // Every hop is one located touchdown and one take-off, alternating.
  const auto& ev = r.in_place.events;
  REQUIRE(ev.size() >= 2 * 4 + 1);
  for (std::size_t k = 0; k + 1 < ev.size(); ++k) CHECK(ev[k].touchdown != ev[k + 1].touchdown);
  CHECK(ev.front().touchdown);
}

// The stance block shares the stance jets between the hip PFL and HOPFL: it must give the
// chain PlannedHip | Hopfl's numbers exactly, and evaluate each law on its own when their
// models' smoothing widths differ.
TEST_CASE("frank-hopping: StanceLaws gives the numbers of the hip PFL then HOPFL, bit for bit") {
  using namespace scenarios::frank_hopping_detail;
  const scenarios::FrankHoppingParams o;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double hopfl_mu : {o.hip.mu, 2.0 * o.hip.mu}) {
    laws::HopflParams hp = o.hopfl;
    hp.mu = hopfl_mu;
    const StanceLaws both{o.robot, o.hip, hp};
    CHECK(both.shares_jets() == (hopfl_mu == o.hip.mu));
    const laws::HipPfl hip{o.robot, o.hip};
    const laws::Hopfl hopfl{o.robot, hp};
    for (int k = 0; k < 100; ++k) {
      Vec6 q, v;
      q << 0.0, 0.0, 0.25 * u(rng), 0.2 * u(rng), o.robot.l0 - 0.07 + 0.05 * u(rng), 0.02 * u(rng);
      v << 0.0, 0.0, 1.5 * u(rng), 1.5 * u(rng), 1.2 * u(rng), 0.8 * u(rng);
      Eigen::Matrix<double, 5, 1> ref;
      ref << q(F::iL) + 0.01 * u(rng), 0.5 * u(rng), 10 * u(rng), 200 * u(rng), 5000 * u(rng);
      const double ut = 10.0 * u(rng);
      Eigen::Vector4d h1, h2;
      Fault s1 = Fault::none;
      const Fault s2 = hip.hip_input(q, v, ut, h2);
      const auto r1 = both.evaluate(q, v, ut, ref, h1, s1);
      const auto r2 = hopfl.solve(q, v, ref, h2);
      CHECK(s1 == s2);
      CHECK(h1 == h2);
      CHECK(r1.fault == r2.fault);
      CHECK(r1.u_leg == r2.u_leg);
      CHECK(r1.J00 == r2.J00);
      CHECK(r1.gamma_tilde == r2.gamma_tilde);
      CHECK(r1.leg == r2.leg);
    }
  }
}
