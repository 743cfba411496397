// Compliant frictional point contact with flat ground (Azad & Featherstone, "Modeling the
// contact between a rolling sphere and a compliant ground plane", ACRA 2010; the model of
// Featherstone's spatial_v2 and of eq. (1)-(2) of Gamba & Featherstone, ICRA 2021).
//
// Ground y = 0, y up, x tangential. For a point at height y (m) moving with (dx, dy) (m/s)
// and with tangential deformation state u (m):
//
//   depth  d = max(0, -y),  rate d' = -dy
//   normal fn = sqrt(d) (Kn d + Dn d'),  in contact only while fn > 0 (else fn = 0)
//   out of contact:  u' = -(Kt/Dt) u,  ft = 0     (the ground's shear relaxes)
//   in contact, sticking:  u' = dx,  ft = -sqrt(d) (Kt u + Dt u')
//   slipping, |ft| > mu fn:  ft = mu fn sign(ft), and u' is recomputed so that the
//     spring-damper gives exactly that force:  Kt u + Dt u' = -sign(ft) mu (Kn d + Dn d')
//
// Returned: fx = ft and fy = fn (N, the force ON the point), du = u' (m/s), and the flags.
// The papers print eq. (1) as Kn z^(3/2) + Dn z^(1/2) z' and Kt z^(1/2) u + Dt z^(1/2) u',
// the same law with z = d; their sign of u is opposite to ours (we store u as the
// accumulated tangential displacement of the point, so the force opposes it).
//
// Choices (docs/modeling.md, "Ground contact"):
// - d = 0 (y >= 0) is out of contact: fn = 0 there for any d', so a point resting exactly at
//   y = 0 feels no force, and touchdown begins with fn = 0 (force continuous in y).
// - The slip law is solved for u' without dividing by sqrt(d): fn / sqrt(d) is the bracket
//   (Kn d + Dn d'), so there is no 0/0 as d -> 0.
// - At lift-off (Kn d + Dn d' -> 0+) the slip law's u' tends to -(Kt/Dt) u, the
//   out-of-contact law: u' is continuous through lift-off; ft -> 0 with fn.
// - mu = 0 is allowed (frictionless: ft = 0, flagged slipping whenever the stick force is not 0).
// Stiffness: Kn = 8.5e6 makes the normal dynamics of a few-kg body have time constants of
// ~0.5 ms; integrate with ImplicitTrapezoidal (or an explicit method at h <= ~0.1 ms).
// Pure function of its arguments; no state, no allocation.
#pragma once

#include <cmath>

#include <monopod/params.hpp>

namespace monopod::contact {

// Parameters, defaults from Gamba & Featherstone, ICRA 2021, eq. (2) ("a hard floor and a
// high-friction hard rubber foot"). Kn, Dn, Kt, Dt multiply sqrt(d), hence the m^1.5.
// Dt > 0 because it divides in both tangential laws.
struct CompliantParams {
  MONOPOD_PARAMS(CompliantParams,
    (double, Kn, 8.5e6, "N/m^1.5", positive, "contact normal stiffness"),
    (double, Dn, 3.1e5, "N s/m^1.5", non_negative, "contact normal damping"),
    (double, Kt, 12.7e6, "N/m^1.5", non_negative, "contact tangential stiffness"),
    (double, Dt, 3.1e5, "N s/m^1.5", positive, "contact tangential damping"),
    (double, mu, 1.0, "-", non_negative, "friction coefficient"))

  // Throws std::invalid_argument naming the value, e.g. "Kn = -1 (N/m^1.5), should be > 0".
  void validate() const { params::validate(*this); }
};

template <class S>
struct ContactForce {
  S fx, fy, du;     // tangential force (N), normal force (N), u' (m/s)
  bool in_contact;  // fn > 0
  bool slipping;    // in contact and the friction cone limits ft
};

class Compliant {
 public:
  explicit Compliant(CompliantParams p = {}) : p_{p} { p_.validate(); }
  [[nodiscard]] const CompliantParams& params() const noexcept { return p_; }

  // y: height (m, contact when y < 0); dx, dy: velocity (m/s); u: tangential deformation (m).
  template <class S>
  [[nodiscard]] ContactForce<S> force(S y, S dx, S dy, S u) const {
    using std::abs;
    using std::sqrt;
    const S Kn = S(p_.Kn), Dn = S(p_.Dn), Kt = S(p_.Kt), Dt = S(p_.Dt), mu = S(p_.mu);
    ContactForce<S> c{S(0), S(0), -(Kt / Dt) * u, false, false};
    if (!(y < S(0))) return c;
    const S d = -y;
    const S ddot = -dy;
    const S normal = Kn * d + Dn * ddot;  // fn / sqrt(d)
    if (!(normal > S(0))) return c;       // pulling away faster than the spring pushes
    const S sd = sqrt(d);
    c.fy = sd * normal;
    c.in_contact = true;
    const S ft_stick = -sd * (Kt * u + Dt * dx);
    const S limit = mu * c.fy;
    if (abs(ft_stick) <= limit) {
      c.fx = ft_stick;
      c.du = dx;
      return c;
    }
    const S sgn = ft_stick > S(0) ? S(1) : S(-1);
    c.slipping = true;
    c.fx = sgn * limit;
    c.du = (-sgn * mu * normal - Kt * u) / Dt;
    return c;
  }

 private:
  CompliantParams p_;
};

}  // namespace monopod::contact
