// The hosm-spring-failure scenario's parameters, summary and registry entry (the simulation
// is scenarios/hosm_spring_failure/simulation.hpp): light to include, for the registry and the CLI.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <monopod/robots/contact/compliant.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <scenarios/scenario.hpp>
#include <scenarios/springy_leg/params.hpp>  // FlightInterval, PhaseSummary

namespace monopod::scenarios {

// The discretisation of the HOSM observer's sliding terms (laws::HosmStep) and the model
// behind its regressor (laws::RegressorModel); both compile-time choices of the block, picked
// here at run time among the instantiated four.
MONOPOD_CHOICES(HosmObserverStep, implicit, explicit_euler)
MONOPOD_CHOICES(HosmRegressor, floating, pinned)
// The hip torque between a lift-off and the next touchdown: the paper's (its stance law and
// torque map, which assume a pinned foot, stay on in flight) or laws::FlightFootPlacement
// switched in at the located lift-off and out at the touchdown (docs/modeling.md, "A landing
// law: foot placement in flight"), aiming at zero angular momentum about the touchdown point,
// at the CoM over the foot, or at the least horizontal ground force of the stance law after it.
// How the rigid-leg run takes the springy state at t_track: an instantaneous lock of joint 2
// (momenta of x, y, q1, q3 kept: a spring still extending launches the rigid robot), or a lock
// with the foot held too (momenta of q1 and q3 kept, the foot's velocity zero).
MONOPOD_CHOICES(HosmRigidStart, lock, foot_held)
// takeoff_stance_effort adds laws::TakeoffSpinNull in the rebound of each landing stance (from
// the spring's largest compression to the lift-off: no spin about the CoM when the foot leaves)
// to the least-stance-effort flight law (docs/modeling.md, "A take-off law: no spin at lift-off").
// When the command starts: when the robot has come to rest after the landing (the paper: "the
// robot has come to rest within about 1 s after the second landing", then the command), found
// by a first run without a command; or at the fixed time t_track (the paper's 2.011 s).
MONOPOD_CHOICES(HosmTrackStart, settled, fixed)
// takeoff_spring_damping: the take-off law in the first landing's rebound only, the
// least-stance-effort flight law in every flight, and laws::SpringModeBalance in every stance
// after the first lift-off (the paper's balance law with two more gains that damp the spring's
// bounce: docs/modeling.md, "A stance law that damps the spring").
MONOPOD_CHOICES(HosmLandingLaw, paper, flight_zero_momentum, flight_com_over_foot, flight_stance_effort,
                takeoff_stance_effort, takeoff_spring_damping)

// The neighbourhood of the paper's landing over which hosm-spring-failure reports each
// variant's survival fraction (docs/modeling.md, "Survival over a neighbourhood"): a grid of
// touchdown CoM offsets, touchdown spring coordinates and controller periods (geometric), each
// point the whole experiment (no rigid run); a point survives when the variant is up at the
// end of the command.
struct HosmSurvivalParams {
  MONOPOD_PARAMS(HosmSurvivalParams,
    (bool, enabled, true, "", any, "run the neighbourhood (false: the survival figures are null)"),
    (double, cx_half_width, 0.0005, "m", non_negative, "touchdown CoM offsets from -this to +this"),
    (int, cx_steps, 5, "-", positive, "offsets in the grid"),
    (double, q2_min, -0.0282, "m", any, "most compressed touchdown spring (the paper's printed balanced q2)"),
    (double, q2_max, -0.022, "m", any, "least compressed touchdown spring (the failed spring's static balance)"),
    (int, q2_steps, 3, "-", positive, "touchdown spring coordinates in the grid"),
    (double, tick_min, 5e-4, "s", positive, "shortest controller period"),
    (double, tick_max, 2e-3, "s", positive, "longest controller period"),
    (int, tick_steps, 3, "-", positive, "controller periods in the grid (geometric spacing)"),
    (int, threads, 0, "-", non_negative, "threads running the points (0: the machine's cores)"))
};

// Gamba, Leite & Featherstone, Section VI. touchdown_q2: docs/modeling.md ("HOSM scenario",
// the touchdown reconstruction); the failure at 0.0114 s is out of reach from the rest length.
struct HosmSpringFailureParams {
  MONOPOD_PARAMS(HosmSpringFailureParams,
    (double, touchdown_speed, 5.0, "m/s", non_negative, "vertical speed at touchdown (paper: 5 m/s)"),
    (double, touchdown_q2, -0.0253, "m", any,
     "spring coordinate at touchdown, joint rates zero (fitted to the failure at 0.0114 s; 0 = rest length)"),
    (double, touchdown_cx, 0.0, "m", any, "CoM offset from the foot's vertical at touchdown (+x)"),
    (double, failure_compression, 0.07, "m", positive, "compression at which one spring breaks"),
    (double, failure_fraction, 0.5, "-", non_negative, "stiffness and damping kept after the failure"),
    (HosmTrackStart, track_start, HosmTrackStart::settled, "", any,
     "start of the command: when the robot has settled (the paper's reading: from rest), or at t_track"),
    (double, t_track, 2.011, "s", positive, "start of the command with track_start = fixed (the paper's time)"),
    (double, t_track_max, 8.0, "s", positive, "track_start = settled: the latest start (not settled by then)"),
    (double, settle_window, 0.2, "s", positive, "settled: the rates below the thresholds, foot loaded, this long"),
    (double, settle_rate, 0.05, "rad/s", positive, "settled: |q1'| and |q3'| below this"),
    (double, settle_spring_rate, 0.005, "m/s", positive, "settled: the spring rate |q2'| below this"),
    (double, gap, 0.5, "s", positive, "hold after each command segment"),
    (double, long_ramp_rate, 0.5, "rad/s", positive, "rate of the long ramp 0.8 -> -0.6 rad (not printed)"),
    (double, sine_amplitude, 0.4, "rad", positive, "amplitude of the 1 Hz sine (not printed)"),
    (double, tick, 1e-3, "s", positive, "controller period: preview sample, observer update"),
    (double, rtol, 1e-6, "-", positive, "trapezoidal rule relative tolerance"),
    (double, atol, 1e-6, "-", positive, "trapezoidal rule absolute tolerance (MATLAB's default, as the paper)"),
    (double, pole, -20, "rad/s", negative, "poles 1, 2, 3 (the fourth is -1/Tc)"),
    (double, zero, -20, "rad/s", negative, "the two inserted zeros"),
    (double, k1, 10.83, "-", positive, "observer gain k1 (eq. 29)"),
    (double, k2, 9.9e3, "-", positive, "observer gain k2 (eq. 30, Ks)"),
    (double, k3, 18.26, "-", positive, "observer gain k3 (eq. 30, Ds)"),
    (HosmObserverStep, observer_step, HosmObserverStep::implicit, "", any,
     "observer discretisation: implicit closed-form step or explicit Euler"),
    (HosmRegressor, regressor, HosmRegressor::pinned, "", any,
     "observer model: floating base with the measured ground force, or the pinned-foot model"),
    (bool, rigid, true, "", any, "also run the rigid-leg comparison of the tracking"),
    (HosmRigidStart, rigid_start, HosmRigidStart::foot_held, "", any,
     "rigid run's start from the springy state: a lock of joint 2 with the foot held, or an instantaneous lock"),
    (HosmLandingLaw, landing_law, HosmLandingLaw::paper, "", any,
     "hip torque in flight: the paper's stance law throughout, or the flight foot-placement law (takeoff_stance_effort: with the take-off law in each rebound; takeoff_spring_damping: in the first only, then the spring-damping stance law until the command)"),
    (double, landing_wn, 25.0, "rad/s", positive, "flight law: bandwidth of the foot-placement loop"),
    (double, landing_zeta, 1.0, "-", positive, "flight law: damping ratio of the foot-placement loop"),
    (double, takeoff_rate, 50.0, "1/s", positive,
     "take-off law (takeoff_stance_effort; takeoff_spring_damping's first rebound): decay rate of the spin about the CoM"),
    (double, spring_zeta, 0.7071067811865476, "-", positive,
     "spring-damping law (takeoff_spring_damping): damping ratio placed on the spring's bounce (1/sqrt 2; >= 1: two real roots)"),
    (double, first_landing_pole, -20, "rad/s", negative,
     "spring-damping law (takeoff_spring_damping): poles 1, 2, 3 of the paper's law in the first landing up to its rebound"),
    (double, stop_at, 0.0, "s", non_negative, "end the springy runs here (0: at the end of the command)"),
    (HosmSurvivalParams, survival, {}, "", any, "the neighbourhood of the survival fractions"),
    (robots::SpringyDipParams<double>, robot, robots::presets::hosm(), "", any,
     "robot before the failure (thin rods, K = 2000, D = 16)"),
    (contact::CompliantParams, ground, {}, "", any, "ground contact (eq. 1-2)"))
};

// One spring-force variant of the torque map: hosm (the observer's estimate), unbroken (the
// intact spring assumed) or measured (the true, failed spring force).
struct HosmVariantSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmVariantSummary,
    (bool, fell, false, "", any, "the robot fell (CoM below 0.15 m or |qa| > 1.3 rad)"),
    (opt, fell_time_s, {}, "s", any, "when it fell (null: it stays up)"),
    (opt, spring_failure_time_s, {}, "s", any, "located spring failure (null: never compressed so far)"),
    (double, landing_max_compression_m, NAN, "m", any, "largest compression before the first lift-off"),
    (opt, hop_liftoff_s, {}, "s", any, "first lift-off: the foot leaves the ground surface (null: no hop)"),
    (opt, hop_force_zero_s, {}, "s", any,
     "the ground force of the hop's stance reaches zero for good (the foot still in the contact's deformation zone)"),
    (opt, hop_touchdown_s, {}, "s", any, "touchdown that ends the hop"),
    (opt, hop_max_foot_height_m, {}, "m", any, "highest foot point in the hop"),
    (opt, hop_liftoff_Hc_Nms, {}, "N m s", any, "angular momentum about the CoM at the hop's lift-off (constant in the flight)"),
    (opt, second_landing_max_compression_m, {}, "m", any, "largest compression after the hop, before tracking"),
    (double, tracking_start_s, NAN, "s", any, "start of the command in this run (track_start)"),
    (bool, tracking_start_settled, false, "", any, "the command started because the robot had settled (false: t_track or the cap)"),
    (opt, settled_after_second_landing_s, {}, "s", any,
     "from the touchdown ending the hop to settled (track_start's criterion; null: not settled before the cap)"),
    (long, flights_after_second_landing, 0, "-", any, "flights between the touchdown ending the hop and tracking"),
    (std::vector<FlightInterval>, flights, {}, "", any, "every flight interval"),
    (opt, Ks_hat_final, {}, "N/m", any, "observer's stiffness at the end (hosm variant only)"),
    (opt, Ds_hat_final, {}, "N s/m", any, "observer's damping at the end (hosm variant only)"),
    (opt, tracking_rms_vs_theory_rad, {}, "rad", any, "RMS qa - theory q_t over tracking (null: fell before)"),
    (opt, tracking_rms_vs_rigid_rad, {}, "rad", any, "RMS qa - rigid qa over tracking"),
    (opt, tracking_rms_vs_command_rad, {}, "rad", any, "RMS qa - qc over tracking (null: fell before its end)"),
    (opt, Tc_min_s, {}, "s", any, "smallest Tc passed during tracking (a transient extreme, not the paper's reading)"),
    (opt, Tc_max_s, {}, "s", any, "largest Tc passed during tracking"),
    (opt, flight_tau3_max_Nm, {}, "N m", any, "largest |tau3| with the foot off the ground (null: no flight)"),
    (opt, second_touchdown_qa_rad, {}, "rad", any, "qa at the touchdown that ends the hop"),
    (opt, second_touchdown_cx_m, {}, "m", any, "CoM x - foot x at the touchdown that ends the hop"),
    (opt, second_touchdown_L_Nms, {}, "N m s", any, "angular momentum about the foot at that touchdown"),
    (double, qa_max_landing_rad, NAN, "rad", any, "highest qa before tracking"),
    (double, qa_min_landing_rad, NAN, "rad", any, "lowest qa before tracking"),
    (PhaseSummary, steps, {}, "", any, "integrator work"),
    (long, events, 0, "-", any, "located events"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits"))
};

struct HosmVariants {
  MONOPOD_PARAMS(HosmVariants,
    (HosmVariantSummary, hosm, {}, "", any, "torque map fed the HOSM estimate"),
    (HosmVariantSummary, unbroken, {}, "", any, "torque map assumes the intact spring"),
    (HosmVariantSummary, measured, {}, "", any, "torque map fed the true spring force"))
};

// One hold of the command: its level, Tc at the failed robot's balanced pose there (what the
// paper's "Tc varies between 0.1562 s at qa = -0.6 rad and 0.2507 s at qa = 0.8 rad" reads as),
// and Tc as logged over the hold's second half (null: fell before).
struct HosmHold {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmHold,
    (double, t_start_s, NAN, "s", any, "start of the hold"),
    (double, qc_rad, NAN, "rad", any, "the command held"),
    (double, Tc_balanced_s, NAN, "s", any, "Tc at the balanced pose qa = qc of the failed robot"),
    (opt, Tc_logged_mean_s, {}, "s", any, "mean Tc logged over the hold's second half"),
    (opt, qa_logged_mean_rad, {}, "rad", any, "mean qa over the hold's second half"))
};

// One variant's survival over the neighbourhood (null: not run).
struct HosmSurvivalVariant {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmSurvivalVariant,
    (opt, fraction, {}, "-", any, "points at which the variant is up at the end of the command / points run"),
    (long, survived, 0, "-", any, "points survived"),
    (long, points, 0, "-", any, "points run"))
};
struct HosmSurvivalPoint {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmSurvivalPoint,
    (double, touchdown_cx_m, NAN, "m", any, "CoM offset at touchdown"),
    (double, touchdown_q2_m, NAN, "m", any, "spring coordinate at touchdown"),
    (double, tick_s, NAN, "s", any, "controller period"),
    (bool, hosm_up, false, "", any, "the hosm variant is up at the end of the command"),
    (bool, unbroken_up, false, "", any, "the unbroken variant is up at the end"),
    (bool, measured_up, false, "", any, "the measured variant is up at the end"),
    (opt, hosm_fell_s, {}, "s", any, "when the hosm variant fell (null: up, or an integrator fault)"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits of the three runs"))
};
struct HosmSurvival {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmSurvival,
    (HosmSurvivalVariant, hosm, {}, "", any, "the observer's estimate"),
    (HosmSurvivalVariant, unbroken, {}, "", any, "the intact spring assumed"),
    (HosmSurvivalVariant, measured, {}, "", any, "the true spring force"),
    (std::vector<HosmSurvivalPoint>, points, {}, "", any, "every point of the grid and who survived it"),
    (opt, wall_time_s, {}, "s", any, "wall time of the neighbourhood"))
};

// The figures (top level: the hosm variant, the paper's experiment).
struct HosmSpringFailureSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmSpringFailureSummary,
    (double, touchdown_q2_m, NAN, "m", any, "spring coordinate at touchdown (chosen)"),
    (opt, spring_failure_time_s, {}, "s", any, "located failure"),
    (bool, spring_failure_time_fitted, true, "", any,
     "fitted, not predicted: touchdown_q2 was chosen so that the failure falls at the paper's 0.0114 s"),
    (double, landing_max_compression_m, NAN, "m", any, "largest compression of the first landing"),
    (opt, hop_liftoff_s, {}, "s", any, "hop lift-off (= liftoff_surface_s)"),
    (opt, liftoff_force_zero_s, {}, "s", any, "hop: the ground force reaches zero for good (the paper's 0.1456 s)"),
    (opt, liftoff_surface_s, {}, "s", any, "hop: the foot leaves the ground surface (located)"),
    (opt, hop_touchdown_s, {}, "s", any, "hop touchdown"),
    (opt, hop_max_foot_height_m, {}, "m", any, "highest foot point in the hop"),
    (opt, second_landing_max_compression_m, {}, "m", any, "largest compression after the hop"),
    (opt, Ks_hat_final, {}, "N/m", any, "final stiffness estimate"),
    (opt, Ds_hat_final, {}, "N s/m", any, "final damping estimate"),
    (double, Ks_true, NAN, "N/m", any, "stiffness after the failure"),
    (double, Ds_true, NAN, "N s/m", any, "damping after the failure"),
    (bool, fell, false, "", any, "the hosm variant fell"),
    (opt, fell_time_s, {}, "s", any, "when (null: stays up)"),
    (double, tracking_start_s, NAN, "s", any, "start of the command (track_start)"),
    (bool, tracking_start_settled, false, "", any, "the command started because the robot had settled"),
    (opt, settled_after_second_landing_s, {}, "s", any,
     "from the touchdown ending the hop to settled (track_start's criterion; null: not before the cap)"),
    (std::vector<FlightInterval>, flights, {}, "", any, "every flight interval"),
    (opt, tracking_rms_vs_command_rad, {}, "rad", any, "RMS qa - qc over tracking"),
    (opt, tracking_rms_vs_theory_rad, {}, "rad", any, "RMS springy qa - theory over tracking"),
    (opt, tracking_rms_springy_vs_rigid_rad, {}, "rad", any, "RMS springy qa - rigid qa over tracking"),
    (opt, tracking_rms_rigid_vs_theory_rad, {}, "rad", any, "RMS rigid qa - theory over tracking"),
    (opt, tracking_spring_range_m, {}, "m", any, "range of q2 during tracking"),
    (opt, Tc_min_s, {}, "s", any, "smallest Tc passed during tracking (a transient extreme)"),
    (opt, Tc_max_s, {}, "s", any, "largest Tc passed during tracking"),
    (opt, Tc_balanced_min_s, {}, "s", any, "smallest Tc at the balanced pose of a hold of the command (the paper's reading)"),
    (opt, Tc_balanced_max_s, {}, "s", any, "largest Tc at the balanced pose of a hold of the command"),
    (std::vector<HosmHold>, holds, {}, "", any, "each hold of the command: Tc at its balanced pose and as logged"),
    (opt, rigid_q2_locked_m, {}, "m", any, "the rigid robot's joint 2 (static balance of the failed spring)"),
    (HosmVariants, variants, {}, "", any, "the three spring-force variants"),
    (HosmSurvival, survival, {}, "", any, "survival over the neighbourhood of the landing (parameter survival)"),
    (PhaseSummary, steps_rigid, {}, "", any, "rigid-leg run"),
    (std::vector<FlightInterval>, rigid_flights, {}, "", any, "every flight interval of the rigid-leg run"),
    (opt, rigid_start_foot_vy_mps, {}, "m/s", any, "the rigid robot's foot vertical speed at its start (up > 0)"),
    (opt, rigid_qa_max_rad, {}, "rad", any, "highest qa of the rigid run"),
    (long, steps_total, 0, "-", any, "accepted steps, all runs"),
    (long, events_total, 0, "-", any, "located events, all runs"),
    (double, simulated_s, 0.0, "s", any, "simulated time, all runs"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits, all runs"),
    (opt, wall_time_s, {}, "s", any, "wall time of the simulation"),
    (opt, real_time_factor, {}, "-", any, "simulated time / wall time"))
};

// The landing survival map (scenario hosm-landing-map): a grid over the touchdown CoM offset
// from the foot's vertical and the touchdown speed; each cell runs the three variants of the
// hosm-spring-failure landing until `horizon` and records whether each stays up.
struct HosmLandingMapParams {
  MONOPOD_PARAMS(HosmLandingMapParams,
    (double, cx_min, -0.005, "m", any, "smallest touchdown CoM offset"),
    (double, cx_max, 0.005, "m", any, "largest touchdown CoM offset"),
    (int, cx_steps, 21, "-", positive, "offsets in the grid"),
    (double, speed_min, 3.0, "m/s", positive, "lowest touchdown speed"),
    (double, speed_max, 6.0, "m/s", positive, "highest touchdown speed"),
    (int, speed_steps, 7, "-", positive, "speeds in the grid"),
    (HosmLandingLaw, landing_law, HosmLandingLaw::takeoff_spring_damping, "", any,
     "the landing law mapped beside the paper's (base.landing_law is not used)"),
    (double, horizon, 2.0, "s", positive, "a cell survives if the robot is up at this time"),
    (HosmSpringFailureParams, base, {}, "", any, "everything else, as in hosm-spring-failure"))
};

struct HosmMapVariant {
  MONOPOD_PARAMS(HosmMapVariant,
    (long, survived, 0, "-", any, "cells in which the robot is up at the horizon"),
    (long, cells, 0, "-", any, "cells run"),
    (double, area_mm_m_per_s, 0.0, "mm m/s", any, "surviving cells x cell area (offset x speed)"),
    (double, grid_area_mm_m_per_s, 0.0, "mm m/s", any, "cells x cell area: the whole grid"),
    (double, fraction, 0.0, "-", any, "survived / cells"))
};

// Cells up at the horizon per variant for one landing law (null: the law was not mapped).
struct HosmMapCells {
  using opt = std::optional<long>;  // a count: an integer in summary.json
  MONOPOD_PARAMS(HosmMapCells,
    (opt, hosm, {}, "-", any, "cells up, torque map fed the HOSM estimate"),
    (opt, unbroken, {}, "-", any, "cells up, the intact spring assumed"),
    (opt, measured, {}, "-", any, "cells up, the true spring force"))
};
// One entry per landing_law choice, by its name (cells_up.<law>.<variant>).
struct HosmMapLawCells {
  MONOPOD_PARAMS(HosmMapLawCells,
    (HosmMapCells, paper, {}, "", any, "the paper's law"),
    (HosmMapCells, flight_zero_momentum, {}, "", any, "landing_law = flight_zero_momentum"),
    (HosmMapCells, flight_com_over_foot, {}, "", any, "landing_law = flight_com_over_foot"),
    (HosmMapCells, flight_stance_effort, {}, "", any, "landing_law = flight_stance_effort"),
    (HosmMapCells, takeoff_stance_effort, {}, "", any, "landing_law = takeoff_stance_effort"),
    (HosmMapCells, takeoff_spring_damping, {}, "", any, "landing_law = takeoff_spring_damping"))
};
// Whether a law's surviving hosm cells contain every cell the paper's law survives: 1 yes,
// 0 no, null not mapped (superset_of_paper.<law>).
struct HosmMapSuperset {
  using opt = std::optional<long>;  // 1 or 0: an integer in summary.json
  MONOPOD_PARAMS(HosmMapSuperset,
    (opt, flight_zero_momentum, {}, "-", any, "1: keeps every hosm cell of the paper's law, 0: not, null: not mapped"),
    (opt, flight_com_over_foot, {}, "-", any, "as above"),
    (opt, flight_stance_effort, {}, "-", any, "as above"),
    (opt, takeoff_stance_effort, {}, "-", any, "as above"),
    (opt, takeoff_spring_damping, {}, "-", any, "as above"))
};

// hosm-spring-failure's experiment at the map's base parameters (by default the paper's
// touchdown: CoM over the foot, 5 m/s), the whole command and the rigid comparison, for one
// law: how it comes to rest after the second landing and how it tracks (hosm variant).
struct HosmMapTouchdownRun {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmMapTouchdownRun,
    (bool, fell, false, "", any, "the hosm variant fell"),
    (long, flights_after_second_landing, 0, "-", any, "flights between the touchdown ending the hop and the command"),
    (opt, settled_after_second_landing_s, {}, "s", any,
     "from the touchdown ending the hop to settled (track_start's criterion; null: not settled before the cap)"),
    (opt, tracking_rms_vs_command_rad, {}, "rad", any, "RMS qa - qc over the command (null: fell before its end)"),
    (bool, rigid_complete, false, "", any, "the rigid-leg comparison ran through the whole command without a fault"))
};
struct HosmMapAtTouchdown {
  MONOPOD_PARAMS(HosmMapAtTouchdown,
    (HosmMapTouchdownRun, paper, {}, "", any, "the paper's law"),
    (HosmMapTouchdownRun, landing_law, {}, "", any, "the map's landing_law"))
};

struct HosmLandingMapSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(HosmLandingMapSummary,
    (HosmMapLawCells, cells_up, {}, "", any, "cells up at the horizon, per law and variant"),
    (HosmMapAtTouchdown, at_paper_touchdown, {}, "", any,
     "hosm-spring-failure at the base parameters (the paper's touchdown), whole command and rigid run, per law"),
    (HosmMapSuperset, superset_of_paper, {}, "", any, "hosm cells of the paper's law all kept, per law"),
    (HosmLandingLaw, best_law, HosmLandingLaw::paper, "", any,
     "of the laws mapped, the one with the most hosm cells among those keeping every cell of the paper's law"),
    (HosmMapVariant, hosm, {}, "", any, "torque map fed the HOSM estimate"),
    (HosmMapVariant, unbroken, {}, "", any, "torque map assumes the intact spring"),
    (HosmMapVariant, measured, {}, "", any, "torque map fed the true spring force"),
    (HosmMapVariant, law_hosm, {}, "", any, "hosm variant with landing_law in flight"),
    (HosmMapVariant, law_unbroken, {}, "", any, "unbroken variant with landing_law in flight"),
    (HosmMapVariant, law_measured, {}, "", any, "measured variant with landing_law in flight"),
    (double, cell_area_mm_m_per_s, 0.0, "mm m/s", any, "area of one grid cell"),
    (double, simulated_s, 0.0, "s", any, "simulated time, all runs"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits, all runs"),
    (opt, wall_time_s, {}, "s", any, "wall time"))
};

struct HosmLandingMap {
  static constexpr std::string_view name = "hosm-landing-map";
  static constexpr std::string_view description =
      "HOSM paper's landing over a grid of touchdown CoM offsets and speeds: where each spring-force variant survives";
  using params = HosmLandingMapParams;
  using summary = HosmLandingMapSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  static RunLength run_length(const params& p);  // run.cpp: each cell's six simulations up to the horizon
};

struct HosmSpringFailure {
  static constexpr std::string_view name = "hosm-spring-failure";
  static constexpr std::string_view description =
      "HOSM paper: 5 m/s landing, the spring fails at 70 mm, hop, balance and tracking with the observer";
  using params = HosmSpringFailureParams;
  using summary = HosmSpringFailureSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  static RunLength run_length(const params& p);  // run.cpp: to the end of the command sequence
};

}  // namespace monopod::scenarios
