// Parameters of FRANK's step-length control (Terry, Piovan & Byl, Sections III.B and V),
// declared once (MONOPOD_PARAMS): the SLIP-based stance leg profile (laws/frank/step_planner/leg_profile.hpp)
// and the step-length planner (laws/frank/step_planner/planner.hpp). Light to include (no model).
// The paper gives no grid, no actuator speed and no limits; ours and why: docs/modeling.md
// "FRANK: step-length control".
#pragma once

#include <monopod/params.hpp>

namespace monopod::laws {

// How step ii searches u~: `root` solves, for each (La0, t_s) of the grid, for the u~ that
// puts the body upright at the next touchdown (phi_TD = phi_target, a bounded secant), so that
// every grid point lies inside the body filter's band; `grid` samples u~ on grid_u points
// (the paper's grid read literally; its band can be narrower than the grid's spacing).
MONOPOD_CHOICES(PlannerSearch, root, grid)

// The stance leg profile of the active SLIP (eq. 1 with the nonlinear terms cancelled,
// Piovan & Byl): L'' = -omega^2 (L - l0 - L_lin(t)), L_lin piecewise linear: from 0 at
// touchdown at +-v_max to La0, held until t_s, then at +v_max up to La_max.
struct SlipProfileParams {
  MONOPOD_PARAMS(SlipProfileParams,
    (double, omega, 17.741, "rad/s", positive, "SLIP leg frequency sqrt(k/m) (default sqrt(K/mB) of Table I)"),
    (double, v_max, 0.4, "m/s", positive, "actuator speed of the profile's ramps"),
    (double, La_max, 0.08, "m", positive, "upper limit the last ramp stops at"))
};

struct StepPlannerParams {
  MONOPOD_PARAMS(StepPlannerParams,
    (double, theta0, -0.0523598775598, "rad", in(-0.5, 0.5), "theta0 of eq. (22) (-3 deg)"),
    (double, K, 0.25, "rad/(m/s)", non_negative, "speed gain K of eq. (22)"),
    (double, xr_dot, 0.4, "m/s", in(-2.0, 2.0), "forward speed command x_r' of eq. (22)"),
    (double, phi_thresh, 0.0261799387799, "rad", in(0.001, 0.5), "body-angle filter |phi_TD| < phi_thresh (1.5 deg)"),
    (double, y_r, 0.85, "m", in(0.6, 1.5), "target apex height of the robot's CoM (step iv)"),
    (double, La0_min, -0.02, "m", in(-0.1, 0.1), "grid and search bounds of La0"),
    (double, La0_max, 0.06, "m", in(-0.1, 0.1), "upper bound of La0"),
    (double, ts_min, 0.03, "s", in(0.0, 0.3), "lower bound of the switch time t_s"),
    (double, ts_max, 0.20, "s", in(0.0, 0.3), "upper bound of t_s"),
    (double, u_tilde_max, 12.0, "rad/s^2", in(0.0, 200.0), "bound of |u~| (eq. 19)"),
    (PlannerSearch, search, PlannerSearch::root, "", any,
     "step ii's search over u~: root (u~ solved per (La0, t_s) for phi_TD = 0) or grid (grid_u samples)"),
    (int, grid_La0, 5, "-", in(2, 12), "coarse grid points over La0 (step ii)"),
    (int, grid_ts, 4, "-", in(2, 12), "coarse grid points over t_s"),
    (int, grid_u, 5, "-", in(2, 12), "coarse grid points over u~ (search = grid)"),
    (int, root_iterations, 8, "-", in(2, 30), "predictions per secant solve of u~ for phi_TD = 0 (search = root)"),
    (double, root_tolerance, 1e-5, "rad", positive, "the secant stops when |phi_TD - target| is below this"),
    (int, refine_iterations, 8, "-", in(0, 30),
     "step v (search = root): secant steps along the grid's S gradient towards S = S_r (then along the free "
     "coordinate if the box stops it), u~ re-solved at each"),
    (double, step_tolerance, 1e-4, "m", positive, "step v stops when |S - S_r| is below this"),
    (double, step_band, 0.01, "m", positive, "grid points within this of S_r form the step-length curve (step iv)"),
    (int, nm_iterations, 40, "-", in(0, 400),
     "Nelder-Mead iteration bound (step v of search = grid, and the fallback when no point passes the filter)"),
    (int, bias_hops, 3, "-", in(0, 20),
     "body-angle bias correction: phi_target = -(mean of achieved - predicted phi_TD over the last bias_hops hops); 0: "
     "off"),
    (bool, paper_stance, false, "", any,
     "stance predicted as the paper does (theta: eq. 12 series + eq. 20; phi: eq. 21); false: the leg and body rows of "
     "the model integrated along the planned L(t) (RK4, stance_steps)"),
    (bool, body_leg_acceleration, true, "", any,
     "paper_stance: eqs. (17), (18), (21) linearised about the stance trajectory, g + L'' in xi and kappa (false: g, "
     "the reduction at rest)"),
    (bool, body_leg_mass_terms, true, "", any,
     "paper_stance: the leg mass's share of the theta and phi rows kept (false: theta'' the SLIP's, as eq. 17 prints)"),
    (int, body_evaluations, 0, "-", in(0, 10),
     "paper_stance: passes of eq. (21) (the paper: 2); 0: eq. (21) with eq. (20)'s correction integrated (RK4, 16 "
     "steps)"),
    (int, stance_steps, 8, "-", in(2, 100), "RK4 steps of the reduced stance prediction"),
    (double, La0_nominal, 0.02, "m", in(-0.1, 0.1), "La0 before the first plan"),
    (double, ts_nominal, 0.08, "s", in(0.0, 0.3), "t_s before the first plan"))

  void validate_relations(const params::Names& n) const {
    params::require(*this, n, "La0_max", La0_max > La0_min, "> " + n("La0_min") + " = " + params::format_number(La0_min));
    params::require(*this, n, "ts_max", ts_max > ts_min, "> " + n("ts_min") + " = " + params::format_number(ts_min));
  }
};

}  // namespace monopod::laws
