// The springy-leg scenario's parameters, summary and registry entry (the simulation is
// scenarios/springy_leg/simulation.hpp): light to include, so that the registry and the CLI's
// list/run do not compile the laws and integrators.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include <string_view>

#include <monopod/robots/contact/compliant.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <scenarios/scenario.hpp>

namespace monopod::scenarios {

// dormand_prince54: explicit, steps limited by the contact's stiffness (about 0.1 ms);
// trapezoidal: implicit (ode23t-like, the paper's integrator), steps set by accuracy;
// esdirk32: implicit, L-stable, order 3 (ESDIRK3(2)4L[2]SA), steps set by accuracy.
MONOPOD_CHOICES(SpringyLegIntegrator, dormand_prince54, trapezoidal, esdirk32)
// continuous: the controller re-evaluated at every integrator stage (the paper's);
// zero_order_hold: evaluated once per tick, its torque held (plain sampling: falls at 1 kHz);
// sampled: once per tick and held, with laws::SampledTorque's one-tick prediction.
MONOPOD_CHOICES(SpringyLegController, continuous, zero_order_hold, sampled)

// The paper integrated with MATLAB's ode23t (trapezoidal rule) at RelTol 1e-6 and the
// default AbsTol 1e-6; we use the trapezoidal rule at rtol 1e-6 and a tighter atol 1e-7.
// Landing zeros: at the landing poles 2 and 3 (landing_zeros_track = false) they cancel,
// both phases realise the same lag qc -> qa, and the pole switch at t_track is bumpless in
// the linear theory; zeros that do not cancel make the switch a step in L''' that slips
// the foot. touchdown_speed: docs/modeling.md, fitted to the bounce.
struct SpringyLegParams {
  MONOPOD_PARAMS(SpringyLegParams,
    (SpringyLegIntegrator, integrator, SpringyLegIntegrator::trapezoidal, "", any,
     "integrator: implicit trapezoidal (ode23t-like), Dormand-Prince 5(4) or the L-stable ESDIRK3(2)"),
    (double, touchdown_speed, 1.9, "m/s", non_negative, "vertical speed of the reconstructed touchdown"),
    (double, t_touchdown, 2.374, "s", non_negative, "first landing (paper)"),
    (double, t_track, 3.374, "s", non_negative, "start of the command sequence (paper)"),
    (double, gap, 0.5, "s", positive, "hold after each command segment"),
    (double, tick, 1e-3, "s", positive, "controller tick = preview sample period"),
    (SpringyLegController, controller, SpringyLegController::continuous, "", any,
     "controller timing: continuous within the tick, zero_order_hold, or sampled (held, with prediction)"),
    (int, inner_rate, 10, "-", positive,
     "sampled: law and torque map ticks per preview tick (5 is the slowest that tracks at tick 1 ms)"),
    (double, unloaded_rate, 9500, "1/s", positive,
     "sampled: rate of the fast loop while the foot is unloaded (measured), for the prediction"),
    (int, ticks_per_step, 1, "-", positive,
     "continuous: controller ticks one integrator step may span (1: every tick ends a step; "
     "at most 16: the preview window reads ahead ticks_per_step - 1 ticks)"),
    (double, rtol, 1e-6, "-", positive, "integrator relative tolerance"),
    (double, atol, 1e-7, "-", positive, "integrator absolute tolerance"),
    (double, landing_pole1, -20, "rad/s", negative, "landing: bandwidth pole"),
    (double, landing_pole23, -7, "rad/s", negative, "landing: poles 2 and 3"),
    (double, tracking_pole, -20, "rad/s", negative, "tracking: poles 1, 2, 3"),
    (double, zero, -20, "rad/s", negative, "tracking: the two inserted zeros"),
    (bool, landing_zeros_track, false, "", any,
     "landing zeros at `zero` (true) or at the landing poles 2 and 3 (false: they cancel)"),
    (robots::SpringyDipParams<double>, robot, robots::presets::icra2021(), "", any, "robot (ICRA 2021 Table I)"),
    (contact::CompliantParams, ground, {}, "", any, "ground contact (ICRA 2021 eq. 2)"))

  void validate_relations(const params::Names& n) const {
    params::require(*this, n, "t_track", t_track > t_touchdown,
                    "> " + n("t_touchdown") + " = " + params::format_number(t_touchdown));
    params::require(*this, n, "ticks_per_step", ticks_per_step <= max_ticks_per_step, "<= 16");
    params::require(*this, n, "ticks_per_step", ticks_per_step == 1 || controller == SpringyLegController::continuous,
                    "1 unless " + n("controller") + " = continuous");
  }
  static constexpr int max_ticks_per_step = 16;
};

// One phase's integrator work.
struct PhaseSummary {
  MONOPOD_PARAMS(PhaseSummary,
    (long, accepted, 0, "-", any, "accepted integrator steps"),
    (long, rejected, 0, "-", any, "rejected integrator steps"),
    (long, rhs_evals, 0, "-", any, "right-hand side evaluations"),
    (double, simulated_s, 0.0, "s", any, "simulated time"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits raised"),
    (integrators::StepStatus, integrator_status, integrators::StepStatus::ok, "", any,
     "the integrator's last outcome (not ok: why it refused the step)"))
};

// One flight of the springy robot: between a located lift-off and the next touchdown.
struct FlightInterval {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(FlightInterval,
    (double, liftoff_s, NAN, "s", any, "located lift-off (foot height crosses 0 upward)"),
    (opt, touchdown_s, {}, "s", any, "located touchdown that ends it (null: still in the air at the end)"),
    (double, max_foot_height_m, NAN, "m", any, "highest logged foot point in the flight"))
};

// Adds a located event to the flight list: a lift-off opens a flight, the next touchdown
// closes it. Returns false for any other event (the caller's to read).
inline bool add_flight_event(std::vector<FlightInterval>& flights, std::string_view name, double t) {
  if (name == "liftoff") {
    FlightInterval f;
    f.liftoff_s = t;
    flights.push_back(f);
    return true;
  }
  if (name != "touchdown") return false;
  if (!flights.empty() && !flights.back().touchdown_s) flights.back().touchdown_s = t;
  return true;
}

// The figures of one run. Figures that may not happen (no bounce, never at rest before
// tracking, not timed yet) are empty (JSON null), never a placeholder value.
struct SpringyLegSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(SpringyLegSummary,
    (double, landing_peak_compression_m, NAN, "m", any, "largest spring compression of the first landing"),
    (std::vector<FlightInterval>, flights, {}, "", any, "every flight interval, from the located events"),
    (opt, pole_switch_s, {}, "s", any, "located pole switch (time event at t_track)"),
    (long, events, 0, "-", any, "events located in the springy run (touchdowns, lift-offs, pole switch)"),
    (opt, bounce_liftoff_s, {}, "s", any, "foot lift-off of the bounce (null: no bounce)"),
    (opt, bounce_touchdown_s, {}, "s", any, "second touchdown (null: no second landing)"),
    (opt, bounce_max_foot_height_m, {}, "m", any, "highest foot point in the bounce"),
    (opt, settle_time_s, {}, "s",  any,
     "at rest after the second landing (or the first, without a bounce), until tracking: "
     "|q1'|, |q3'| < 0.05 rad/s and |q2'| < 5 mm/s for the last 50 ms (null: not before tracking)"),
    (double, q3_min_landing_rad, NAN, "rad", any, "lowest q3 before tracking"),
    (double, q3_max_landing_rad, NAN, "rad", any, "highest q3 before tracking"),
    (double, tracking_rms_springy_vs_theory_rad, NAN, "rad", any, "RMS qa springy - theory"),
    (double, tracking_rms_rigid_vs_theory_rad, NAN, "rad", any, "RMS qa rigid - theory"),
    (double, tracking_rms_springy_vs_rigid_rad, NAN, "rad", any, "RMS qa springy - rigid"),
    (double, tracking_max_springy_vs_rigid_rad, NAN, "rad", any, "max |qa springy - rigid|"),
    (double, tracking_max_springy_vs_theory_rad, NAN, "rad", any, "max |qa springy - theory|"),
    (double, tracking_spring_range_m, NAN, "m", any, "range of q2 during tracking"),
    (double, Tc_min_s, NAN, "s", any, "smallest Tc during tracking"),
    (double, Tc_max_s, NAN, "s", any, "largest Tc during tracking"),
    (double, qa_at_Tc_min_rad, NAN, "rad", any, "qa where Tc is smallest"),
    (double, qa_at_Tc_max_rad, NAN, "rad", any, "qa where Tc is largest"),
    (double, qa_min_rad, NAN, "rad", any, "lowest qa during tracking"),
    (double, qa_max_rad, NAN, "rad", any, "highest qa during tracking"),
    (double, tau3_max_abs_Nm, NAN, "N m", any, "largest |tau3| during tracking"),
    (bool, foot_slipped, false, "", any, "the foot travelled more than 1 mm"),
    (double, foot_drift_m, NAN, "m", any, "horizontal foot travel over the run"),
    (double, rigid_q2_locked_m, NAN, "m", any, "the rigid robot's joint 2 (static balance at qa = 0)"),
    (double, t_end_s, NAN, "s", any, "end of the command sequence"),
    (PhaseSummary, steps_landing, {}, "", any, "landing"),
    (PhaseSummary, steps_tracking_springy, {}, "", any, "tracking, springy leg"),
    (PhaseSummary, steps_tracking_rigid, {}, "", any, "tracking, rigid leg"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits raised in any phase"),
    (opt, wall_time_s, {}, "s", any, "wall time of the simulation"),
    (opt, real_time_factor, {}, "-", any, "simulated time / wall time"))
};

// The registry entry (see scenario.hpp); run() is scenarios/springy_leg/run.cpp:
// it writes log.csv, rigid.csv (with the theory q_t) and events.csv and prints the paper's figures beside ours.
struct SpringyLeg {
  static constexpr std::string_view name = "springy-leg";
  static constexpr std::string_view description =
      "ICRA 2021: landing, bounce and fast tracking on a springy leg, against a rigid leg";
  using params = SpringyLegParams;
  using summary = SpringyLegSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  // The robot balances over the command's range (run.cpp): refused up front, naming the
  // robot parameters the user changed, not from inside the run.
  static void preflight(const params& p, const ::monopod::params::Names& n);
  // The logs cover the touchdown to the end of the command sequence.
  static RunLength run_length(const params& p) {
    const double t_end = laws::icra2021_tracking<double>(p.t_track, p.gap).t_end();
    return {t_end - p.t_touchdown, p.tick, {{"gap", p.gap, "s"}, {"t_track", p.t_track, "s"}}};
  }
};

}  // namespace monopod::scenarios
