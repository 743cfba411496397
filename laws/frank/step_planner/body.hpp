// FRANK's small-angle body approximations (Terry, Piovan & Byl, Section IV, eqs. 15-21),
// with the constants derived from our model (robots/frank/frank.hpp; the printed ones carry
// typos, docs/modeling.md "FRANK: step-length control").
//
// Flight (eqs. 15-16). With the leg on its stop, the robot is two rigid bodies (leg: ml, Jl,
// CoM d from the foot; body: mB, JB, CoM l1 from the hip) joined at the hip, and the only
// external force, gravity, acts through the CoM: the angular momentum about the CoM is
// conserved. With mu = ml mB / (ml + mB), rho = l0 - d and angles clockwise from the vertical,
//     h = (Jl + mu rho^2 + mu rho l1 cos(theta - phi)) theta' + (JB + mu l1^2 + mu rho l1 cos(theta - phi)) phi'.
// dh/dt = 0 with small angles, keeping of the velocity products only the theta'^2 theta term
// as the paper does (it drops the three others it lists):
//     phi'' = (c1 theta'' + c3 theta'^2 theta) / c2,                                (16)
//     c1 = -(Jl + mu rho^2 + mu rho l1),  c2 = JB + mu l1^2 + mu rho l1,  c3 = mu rho l1.
// Multiplied by 4 (ml + mB), with d = l0/2: 4 m c2 = 4 mB ml l1^2 + 2 mB ml l0 l1 + 4 JB mB
// + 4 JB ml, the printed c2 (whose "4 J_m B + 4 J_m l" reads J_B m_B + J_B m_l), and
// 4 m c1 = -(4 Jl mB + 4 Jl ml + mB ml l0^2 + 2 l1 mB ml l0): the printed c1 has the sign
// of three of its four terms flipped; the printed theta'^2 theta term has the opposite sign.
// For the planner eq. (16) is integrated once without the c3 term (momentum conservation):
//     phi(t) = phi0 + (h t + c1 (theta(t) - theta0)) / c2,   h = c2 phi0' - c1 theta0',
// which needs only the touchdown leg angle, not the leg's path.
//
// Stance (eqs. 17-21). Eqs. (17)-(18) linearised about the stance trajectory (L, L', L'' are
// not small; HipPfl::linearisation): xi and kappa carry g + L'' (the hip's acceleration along
// the leg), and the leg mass adds its share to the SLIP terms. Eq. (19) uses the reduction at
// rest (g), so it leaves (Xi - xi)(phi - theta) on the leg; StanceBodyApprox integrates that
// correction of eq. (20) with eq. (21) (below). The paper's two evaluations are the option
// evaluations = 2; they miss by up to 0.5 deg once the body's term carries g + L''
// (docs/modeling.md "FRANK: step-length control", with the measurements).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/robots/frank/frank.hpp>

namespace monopod::laws {

struct FlightBodyConstants {
  double c1 = 0, c2 = 0, c3 = 0;
  explicit FlightBodyConstants(const robots::FrankParams& r) {
    const double m = r.ml + r.mB, mu = r.ml * r.mB / m, rho = r.l0 - r.d_leg;
    c1 = -(r.Jl + mu * rho * rho + mu * rho * r.l1);
    c2 = r.JB + mu * r.l1 * r.l1 + mu * rho * r.l1;
    c3 = mu * rho * r.l1;
  }
  // Eq. (16).
  double phi_acceleration(double theta, double dtheta, double ddtheta) const {
    return (c1 * ddtheta + c3 * dtheta * dtheta * theta) / c2;
  }
  // Eq. (16) integrated once (momentum), from (theta0, theta0', phi0, phi0') at t = 0.
  double phi_at(double t, double theta, double theta0, double dtheta0, double phi0, double dphi0) const {
    const double h = c2 * dphi0 - c1 * dtheta0;
    return phi0 + (h * t + c1 * (theta - theta0)) / c2;
  }
  double dphi_at(double dtheta, double dtheta0, double dphi0) const {
    return (c2 * dphi0 - c1 * dtheta0 + c1 * dtheta) / c2;
  }
};

// What the stance approximation keeps (docs/modeling.md "FRANK: step-length control", where
// each choice is measured against the full simulation).
struct StanceApproxOptions {
  // Eqs. (17)-(18) linearised about the stance trajectory: xi and kappa carry g + L''(t)
  // (HipPfl::linearisation) instead of g (the reduction at rest). Eq. (19) keeps g: the law
  // then leaves (Xi - xi)(phi - theta) on the leg, which enters theta through eq. (20).
  bool leg_acceleration = true;
  // The leg mass's share of the rows: theta'' = A_th theta + B_th theta' instead of the
  // SLIP's g theta / L - 2 L' theta' / L, and eq. (18)'s A_ph theta + B_ph theta'.
  bool leg_mass_terms = true;
  // Passes of eq. (21) (the paper: 2, "two evaluations, four integrations"); 0: eq. (21)
  // (with eq. 20's correction) integrated as the linear ODE it is, RK4 on the grid.
  int evaluations = 0;
};

// Eq. (21) (and eq. 20's correction) on a fixed grid of M intervals. theta(t) = theta_SLIP(t)
// + dtheta(t): theta_SLIP the series (eq. 12 with u~, eq. 20), dtheta what the hip law does
// not cancel (zero when both options are off: the paper's eq. 20 as printed),
//   dtheta'' = (g/L) dtheta - (2 L'/L) dtheta' + (A_th - g/L) theta + (B_th + 2 L'/L) theta' + (Xi - xi)(phi - theta)
//   phi''    = (Omega_phi/Omega_theta) u~ + (Kp - xi Omega_phi/Omega_theta)(phi - theta) + A_ph theta + B_ph theta'
// (xi, Omega_theta: eq. 19's; with the options off Kp = kappa and this is eq. 21 as derived:
// the paper's -xi (L/l1 + Omega_phi/Omega_theta), kappa -> -(L/l1) xi without leg mass).
template <int M = 16>
struct StanceBodyApprox {
  std::array<double, M + 1> t{}, phi{}, dphi{}, theta{}, dtheta{};
  // theta_at(tau, theta, dtheta): the series; leg_at(tau) -> (L, L', L'', ...).
  template <class ThetaAt, class LegAt>
  void solve(const HipPfl& hip, double T, double phi0, double dphi0, double u_tilde, ThetaAt&& theta_at, LegAt&& leg_at,
             const StanceApproxOptions& opt = {}) {
    const double g = hip.jets().model().params().g;
    const bool coupled = opt.leg_acceleration || opt.leg_mass_terms;
    // The right-hand sides at one instant: (dtheta'', phi'') from (dtheta, dtheta', phi, phi').
    struct Coef {
      double ths = 0, dths = 0;        // the series
      double a = 0, b = 0, Ath = 0, Bth = 0, Aph = 0, Bph = 0, Xr = 0, gl = 0, vl = 0;
    };
    const auto coef = [&](double tau) {
      Coef c;
      theta_at(tau, c.ths, c.dths);
      const auto Lv = leg_at(tau);
      const double L = Lv(0), dL = Lv(1), ddL = opt.leg_acceleration ? Lv(2) : 0.0;
      const auto lin = hip.linearisation(L, dL, ddL);
      double om, xi, omp, ka;
      hip.coefficients(L, om, xi, omp, ka);  // eq. (19)'s
      c.a = omp / om * u_tilde;
      c.b = lin.Kp - xi * omp / om;
      c.gl = g / L;
      c.vl = -2.0 * dL / L;
      if (opt.leg_mass_terms) {
        c.Ath = lin.A_th - c.gl;
        c.Bth = lin.B_th - c.vl;
        c.Aph = lin.A_ph;
        c.Bph = lin.B_ph;
      }
      c.Xr = lin.Xi - xi;
      return c;
    };
    // y = (dtheta, phi, dtheta', phi')
    const auto rhs = [&](const Coef& c, const Eigen::Vector4d& y) {
      const double th = c.ths + y(0), dth = c.dths + y(2), d = y(1) - th;
      const double ddth = coupled ? c.gl * y(0) + c.vl * y(2) + c.Ath * th + c.Bth * dth + c.Xr * d : 0.0;
      return Eigen::Vector4d{y(2), y(3), ddth, c.a + c.b * d + c.Aph * th + c.Bph * dth};
    };
    const double h = T / M;
    std::array<Coef, M + 1> cn{};
    for (int k = 0; k <= M; ++k) {
      t[static_cast<std::size_t>(k)] = T * k / M;
      cn[static_cast<std::size_t>(k)] = coef(t[static_cast<std::size_t>(k)]);
    }
    std::array<Eigen::Vector4d, M + 1> y;
    if (opt.evaluations <= 0) {
      y[0] = Eigen::Vector4d{0.0, phi0, 0.0, dphi0};
      for (std::size_t k = 0; k < static_cast<std::size_t>(M); ++k) {
        const Coef cm = coef(t[k] + 0.5 * h);
        const Eigen::Vector4d k1 = rhs(cn[k], y[k]);
        const Eigen::Vector4d k2 = rhs(cm, y[k] + 0.5 * h * k1);
        const Eigen::Vector4d k3 = rhs(cm, y[k] + 0.5 * h * k2);
        const Eigen::Vector4d k4 = rhs(cn[k + 1], y[k] + h * k3);
        y[k + 1] = y[k] + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
    } else {
      // The paper's passes: evaluate with the current guess (first: phi = phi0, dtheta = 0),
      // integrate twice (trapezoidal), repeat.
      for (auto& v : y) v = Eigen::Vector4d{0.0, phi0, 0.0, dphi0};
      for (int e = 0; e < opt.evaluations; ++e) {
        std::array<Eigen::Vector4d, M + 1> f;
        for (std::size_t k = 0; k <= static_cast<std::size_t>(M); ++k) f[k] = rhs(cn[k], y[k]);
        std::array<Eigen::Vector4d, M + 1> z;
        z[0] = Eigen::Vector4d{0.0, phi0, 0.0, dphi0};
        for (std::size_t k = 1; k <= static_cast<std::size_t>(M); ++k) {
          z[k](2) = z[k - 1](2) + 0.5 * h * (f[k - 1](2) + f[k](2));
          z[k](3) = z[k - 1](3) + 0.5 * h * (f[k - 1](3) + f[k](3));
          z[k](0) = z[k - 1](0) + 0.5 * h * (z[k - 1](2) + z[k](2));
          z[k](1) = z[k - 1](1) + 0.5 * h * (z[k - 1](3) + z[k](3));
        }
        y = z;
      }
    }
    for (std::size_t k = 0; k <= static_cast<std::size_t>(M); ++k) {
      phi[k] = y[k](1);
      dphi[k] = y[k](3);
      theta[k] = cn[k].ths + y[k](0);
      dtheta[k] = cn[k].dths + y[k](2);
    }
  }
};

}  // namespace monopod::laws
