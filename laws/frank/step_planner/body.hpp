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
// Stance (eqs. 17-21). The coefficients Omega_theta, xi, Omega_phi, kappa of eqs. (17)-(18)
// are HipPfl::coefficients (laws/frank/hip_pfl.hpp). Under eq. (19) with a constant u~:
//     phi'' = (Omega_phi / Omega_theta) u~ + (kappa - xi Omega_phi / Omega_theta)(phi - theta(t))  (21)
// (the paper's -xi (L/l1 + Omega_phi/Omega_theta): kappa -> -(L/l1) xi without leg mass),
// solved as the paper does: evaluate with phi = phi0, integrate twice, evaluate again on that
// guess, integrate twice (two evaluations, four integrations; trapezoidal on a fixed grid).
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

// Eq. (21) on a fixed grid of M intervals, the paper's two evaluations.
template <int M = 16>
struct StanceBodyApprox {
  std::array<double, M + 1> t{}, phi{}, dphi{};
  // theta_at(tau, theta, dtheta), leg_at(tau) -> L; hip: coefficients.
  template <class ThetaAt, class LegAt>
  void solve(const HipPfl& hip, double T, double phi0, double dphi0, double u_tilde, ThetaAt&& theta_at, LegAt&& leg_at,
             int evaluations = 2) {
    std::array<double, M + 1> a{}, b{}, th{};
    for (int k = 0; k <= M; ++k) {
      const double tk = T * k / M;
      t[static_cast<std::size_t>(k)] = tk;
      double om, xi, omp, ka, dth;
      hip.coefficients(leg_at(tk), om, xi, omp, ka);
      a[static_cast<std::size_t>(k)] = omp / om * u_tilde;
      b[static_cast<std::size_t>(k)] = ka - xi * omp / om;
      theta_at(tk, th[static_cast<std::size_t>(k)], dth);
      phi[static_cast<std::size_t>(k)] = phi0;  // first evaluation: phi = phi0
    }
    const double h = T / M;
    for (int e = 0; e < evaluations; ++e) {
      std::array<double, M + 1> rhs{};
      for (std::size_t k = 0; k <= M; ++k) rhs[k] = a[k] + b[k] * (phi[k] - th[k]);
      dphi[0] = dphi0;
      for (std::size_t k = 1; k <= M; ++k) dphi[k] = dphi[k - 1] + 0.5 * h * (rhs[k - 1] + rhs[k]);
      phi[0] = phi0;
      for (std::size_t k = 1; k <= M; ++k) phi[k] = phi[k - 1] + 0.5 * h * (dphi[k - 1] + dphi[k]);
    }
  }
};

}  // namespace monopod::laws
