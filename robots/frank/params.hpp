// Physical parameters of FRANK, the planar series-elastic hopper of Terry, Piovan & Byl
// ("SLIP-based and HOPFL enforced step length control ...", Table I), in the paper's symbols
// where it has one. One reflected declaration (<monopod/params.hpp>) gives the fields, their
// units and bounds, set/get by name, validation, listing and config files.
//
// Table I names two parameters c: the main-spring preload (0.002 m) is `c_main`, the
// tension-spring preload (0.114 m) `c_tension`. Not in Table I (our modelling choices,
// docs/modeling.md "FRANK"): `d_leg`, the leg CoM distance from the foot (l0/2, the value
// implied by the l0/2 terms of the paper's eq. 16), `g`, and `v_friction`, the width of the
// plant's smoothed Coulomb friction (a controller must use a wider one: docs/modeling.md "HOPFL").
// Parameters are plain doubles; the model Frank<S> converts them to its scalar.
#pragma once

#include <monopod/params.hpp>
#include <monopod/scalar.hpp>

namespace monopod::robots {

struct FrankParams {
  MONOPOD_PARAMS(FrankParams,
    (double, mB, 7.59, "kg", positive, "sprung (body) mass"),
    (double, ml, 0.548, "kg", positive, "unsprung (leg) mass"),
    (double, me, 7.11, "kg", positive, "effective actuator (SEA) mass"),
    (double, Jl, 0.015, "kg m^2", positive, "leg inertia about its CoM"),
    (double, JB, 0.227, "kg m^2", positive, "body inertia about its CoM"),
    (double, l0, 0.543, "m", positive, "natural leg length (the leg's hard stop)"),
    (double, l1, 0.162, "m", non_negative, "body CoM distance from the hip"),
    (double, d_leg, 0.2715, "m", positive, "leg CoM distance from the foot (not in Table I: l0/2)"),
    (double, K, 2389.0, "N/m", positive, "main spring constant"),
    (double, c_main, 0.002, "m", non_negative, "main spring preload (compression at L = l0, La = 0)"),
    (double, kp, 245.18, "N/m", non_negative, "tension spring constant"),
    (double, c_tension, 0.114, "m", non_negative, "tension spring preload (extension at L = l0)"),
    (double, Kt, 0.0369, "N m/A", positive, "hip motor torque constant"),
    (double, N, 66.0, "-", positive, "hip motor gear ratio"),
    (double, nu, 59.1, "N/A", positive, "SEA actuator constant"),
    (double, b1, 1.74, "N s/m", non_negative, "SEA linear friction"),
    (double, f1, 0.91, "N", non_negative, "SEA Coulomb friction"),
    (double, b2, 1.08, "N s/m", non_negative, "leg linear friction"),
    (double, f2, 0.53, "N", non_negative, "leg Coulomb friction"),
    (double, umax, 20.0, "A", positive, "maximum current input (both motors)"),
    (double, v_friction, 1e-3, "m/s", positive,
     "plant Coulomb smoothing: f (2/pi) atan(v / v_friction) (not in Table I)"),
    (double, g, 9.81, "m/s^2", positive, "gravitational acceleration (magnitude)"))

  // Throws std::invalid_argument "mB = -1 (kg), should be > 0" for the first bad value.
  void validate() const { params::validate(*this); }

  // The leg CoM lies on the leg: d_leg in (0, l0].
  void validate_relations(const params::Names& n) const {
    params::require(*this, n, "d_leg", d_leg > 0.0 && d_leg <= l0,
                    "in (0, " + n("l0") + " = " + params::format_number(l0) + "]");
  }
};

}  // namespace monopod::robots
