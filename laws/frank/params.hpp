// Parameters of FRANK's hopping laws, declared once (MONOPOD_PARAMS): HOPFL (hopfl.hpp), the
// hip PFL (hip_pfl.hpp), the stance leg-length reference (leg_length_reference.hpp), the
// flight law (flight_law.hpp) and Raibert's touchdown law (raibert_touchdown.hpp). Light
// to include (no model, no dual numbers), so that scenario parameter headers stay cheap.
// The paper gives no gains; ours and why: docs/modeling.md "FRANK".
#pragma once

#include <monopod/params.hpp>

namespace monopod::laws {

struct HopflParams {
  MONOPOD_PARAMS(HopflParams,
    (double, wn, 40.0, "rad/s", positive, "natural frequency of the dominant error pole pair"),
    (double, zeta, 0.8, "-", positive, "damping ratio of the dominant pair"),
    (double, p3, 80.0, "1/s", positive, "third error pole at -p3"),
    (double, p4, 80.0, "1/s", positive, "fourth error pole at -p4"),
    (double, mu, 0.05, "m/s", positive, "Coulomb smoothing width of the controller's model (atan)"))
};

struct HipPflParams {
  MONOPOD_PARAMS(HipPflParams,
    (double, u_tilde, 0.0, "rad/s^2", any, "constant input u~ of eq. (19)"),
    (double, k_phi, 60.0, "1/s^2", non_negative, "body-angle feedback in u~ (0: eq. 19 as printed)"),
    (double, k_dphi, 6.0, "1/s", non_negative, "body-rate feedback in u~"),
    (double, k_iphi, 30.0, "1/s^3", non_negative,
     "body-angle integral action in u~0 (BodyTrim: frank-hopping; 0: none)"),
    (double, u_trim_max, 30.0, "rad/s^2", positive, "bound of the integral's u~0 (anti-windup)"),
    (double, mu, 0.05, "m/s", positive, "Coulomb smoothing width of the controller's model (atan)"))
};

struct LegReferenceParams {
  MONOPOD_PARAMS(LegReferenceParams,
    (double, omega, 17.0, "rad/s", positive, "stance half-period pi/omega of the reference"),
    (double, apex_height, 0.65, "m", positive, "hip apex height the reference's take-off rate aims at"))
};

struct RaibertParams {
  MONOPOD_PARAMS(RaibertParams,
    (double, K, 0.25, "rad/(m/s)", non_negative, "speed gain K of eq. (22)"),
    (double, theta0, 0.0, "rad", any, "constant touchdown angle theta0 before t_switch"),
    (double, xr_dot, 0.0, "m/s", any, "forward speed command before t_switch"),
    (double, t_switch, 1e300, "s", any, "time of the command switch"),
    (double, theta0_2, -0.0523598775598, "rad", any, "theta0 from t_switch (-3 deg)"),
    (double, xr_dot_2, 0.4, "m/s", any, "forward speed command from t_switch"))
};

struct FlightLawParams {
  MONOPOD_PARAMS(FlightLawParams,
    (double, k_theta, 20.0, "N m/rad", non_negative, "leg-angle servo stiffness"),
    (double, d_theta, 1.0, "N m s/rad", non_negative, "leg-angle servo damping"),
    (double, k_La, 4000.0, "N/m", non_negative, "SEA position hold stiffness"),
    (double, d_La, 300.0, "N s/m", non_negative, "SEA position hold damping"))
};

}  // namespace monopod::laws
