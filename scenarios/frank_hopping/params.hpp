// The frank-hopping scenario's parameters, summary and registry entry (the simulation is
// scenarios/frank_hopping/simulation.hpp): light to include, for the registry and the CLI's list/run.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <monopod/laws/frank/params.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/params.hpp>
#include <scenarios/scenario.hpp>

namespace monopod::scenarios {

// Three runs from one drop: in place (x_r' = 0, theta0 = 0) for hops_in_place hops; from
// its end, forward (x_r' = xr_dot, theta0 = theta0_forward) under eq. (22) with gain K for
// hops_forward hops; and, from the forward gait's end, the constant touchdown angle (K = 0,
// theta0_forward) until it runs away (or max_runaway_hops). Figures are over the last
// `measured_hops` hops of each run (the first ones are the approach to the gait).
struct FrankHoppingParams {
  MONOPOD_PARAMS(FrankHoppingParams,
    (int, hops_in_place, 30, "-", positive, "hops in place (touchdown to touchdown)"),
    (int, hops_forward, 30, "-", positive, "hops forward"),
    (int, measured_hops, 20, "-", positive, "hops the figures are taken over (the last of each run)"),
    (int, max_runaway_hops, 20, "-", positive, "longest constant-angle run"),
    (double, drop_height, 0.1, "m", positive, "foot height of the initial drop (at rest, leg vertical)"),
    (double, K_raibert, 0.25, "rad/(m/s)", non_negative, "Raibert speed gain K of eq. (22) for the forward run"),
    (double, theta0_forward, -0.0523598775598, "rad", any, "theta0 of eq. (22) forward (-3 deg)"),
    (double, xr_dot, 0.4, "m/s", any, "forward speed command"),
    (double, runaway_margin, 0.2, "m/s", positive,
     "the constant-angle run has run away when a hop's speed leaves the forward gait's mean by more"),
    (double, tick, 1e-3, "s", positive, "controller period (continuous law, Dormand-Prince 5(4))"),
    (double, rtol, 1e-8, "-", positive, "integrator relative tolerance"),
    (double, atol, 1e-10, "-", positive, "integrator absolute tolerance"),
    (robots::FrankParams, robot, {}, "", any, "FRANK (Table I)"),
    (laws::HopflParams, hopfl, {}, "", any, "HOPFL (eqs. 5-11)"),
    (laws::HipPflParams, hip, {}, "", any, "hip PFL (eq. 19)"),
    (laws::LegReferenceParams, reference, {}, "", any, "stance leg-length reference"),
    (laws::FlightLawParams, flight, {}, "", any, "flight law (leg-angle servo, SEA hold)"))
};

MONOPOD_CHOICES(FrankRun, in_place, forward, constant_angle)
MONOPOD_CHOICES(FrankEventName, touchdown, takeoff)

// One hop: touchdown to the next touchdown.
struct HopRecord {
  MONOPOD_PARAMS(HopRecord,
    (double, touchdown_s, NAN, "s", any, "touchdown that starts the hop"),
    (double, speed_mps, NAN, "m/s", any, "step length / hop period"),
    (double, step_length_m, NAN, "m", any, "foot travel to the next touchdown"),
    (double, apex_height_m, NAN, "m", any, "hip apex height in the hop's flight"),
    (double, touchdown_angle_deg, NAN, "deg", any, "leg angle at the touchdown"))
};

// Figures of one run over its measured hops (null: not measured, e.g. the run fell first).
struct HopRunSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HopRunSummary,
    (int, hops, 0, "-", any, "complete hops (touchdown to touchdown) in the run"),
    (int, measured_hops, 0, "-", any, "hops the figures below are taken over"),
    (bool, fell, false, "", any, "the run stopped: body tipped past 60 deg or hip below 0.25 m"),
    (opt, apex_height_mean_m, {}, "m", any, "mean hip apex height in flight"),
    (opt, apex_height_std_m, {}, "m", any, "standard deviation of the hip apex height"),
    (opt, forward_speed_mean_mps, {}, "m/s", any, "mean step length / hop period"),
    (opt, step_length_mean_m, {}, "m", any, "mean foot travel between touchdowns"),
    (opt, stance_time_mean_s, {}, "s", any, "mean touchdown to take-off"),
    (opt, flight_time_mean_s, {}, "s", any, "mean take-off to touchdown"),
    (opt, leg_length_tracking_rms_m, {}, "m", any, "RMS of L_ref - L over stance ticks"),
    (opt, body_angle_max_deg, {}, "deg", any, "largest |phi|"),
    (opt, body_angle_mean_deg, {}, "deg", any, "mean phi over the measured hops' ticks (a steady lean)"),
    (opt, current_saturated_fraction, {}, "-", any, "fraction of ticks with a current clipped to umax"),
    (opt, energy_per_hop_J, {}, "J", any, "actuator work per hop (nu u_leg La' + N Kt u_hip (phi' - theta'))"),
    (opt, impact_loss_per_hop_J, {}, "J", any, "kinetic energy lost at touchdown and take-off per hop"),
    (opt, min_ground_force_N, {}, "N", any, "smallest normal ground force in stance (> 0: the foot stays down)"),
    (opt, max_friction_ratio, {}, "-", any, "largest |fx/fy| in stance (friction the no-slip foot needs)"),
    (opt, max_stop_force_N, {}, "N", any, "largest stop force on the leg in flight (<= 0: it stays on its stop)"),
    (opt, touchdown_angle_mean_deg, {}, "deg", any, "mean leg angle at touchdown"),
    (std::vector<HopRecord>, hop_list, {}, "", any, "every hop of the run"))
};

struct FrankEventRecord {
  MONOPOD_PARAMS(FrankEventRecord,
    (FrankRun, run, FrankRun::in_place, "", any, "the run"),
    (double, t_s, NAN, "s", any, "located time"),
    (FrankEventName, name, FrankEventName::touchdown, "", any, "touchdown or takeoff"))
};

struct FrankHoppingSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(FrankHoppingSummary,
    (HopRunSummary, in_place, {}, "", any, "hopping in place"),
    (HopRunSummary, forward, {}, "", any, "hopping forward under eq. (22)"),
    (HopRunSummary, constant_angle, {}, "", any, "forward with a constant touchdown angle (K = 0)"),
    (opt, constant_angle_runaway_hop, {}, "-", any,
     "first constant-angle hop whose speed is off the forward mean by > runaway_margin, or that fell (null: neither)"),
    (opt, constant_angle_start_speed_mps, {}, "m/s", any, "forward gait's mean speed, where the constant-angle run starts"),
    (double, raibert_gain, NAN, "rad/(m/s)", any, "K of the forward run"),
    (opt, forward_speed_mean_mps, {}, "m/s", any, "forward run: mean step length / hop period"),
    (opt, forward_body_angle_mean_deg, {}, "deg", any, "forward run: mean body angle"),
    (opt, forward_touchdown_angle_mean_deg, {}, "deg", any, "forward run: mean leg angle at touchdown"),
    (int, hops, 0, "-", any, "hops in the in-place and forward runs"),
    (std::vector<FrankEventRecord>, events, {}, "", any, "every touchdown and take-off"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits raised"),
    (opt, wall_time_s, {}, "s", any, "wall time of the three runs"),
    (opt, real_time_factor, {}, "-", any, "simulated time / wall time"))
};

// The registry entry; run() is scenarios/frank_hopping/run.cpp (log.csv with every
// tick of the three runs, events.csv, and the figures by scenarios/frank_hopping/plot.py).
struct FrankHopping {
  static constexpr std::string_view name = "frank-hopping";
  static constexpr std::string_view description =
      "FRANK: HOPFL leg length and hip PFL hopping in place, forward under Raibert's law, and the constant-angle runaway";
  using params = FrankHoppingParams;
  using summary = FrankHoppingSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  // Each run's time limit is 1.5 s per touchdown wanted + 2 s; the three runs' logs are kept together.
  static RunLength run_length(const params& p) {
    const auto limit = [](double hops) { return 1.5 * (hops + 1.0) + 2.0; };
    return {limit(p.hops_in_place) + limit(p.hops_forward) + limit(p.max_runaway_hops), p.tick,
            {{"hops_in_place", double(p.hops_in_place), ""}, {"hops_forward", double(p.hops_forward), ""},
             {"max_runaway_hops", double(p.max_runaway_hops), ""}}};
  }
};

}  // namespace monopod::scenarios
