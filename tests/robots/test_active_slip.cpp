// The active SLIP (robots/slip/active_slip.hpp, eqs. 1-2):
//   - it satisfies the robot model concept;
//   - H and C - tau_p against finite differences of the Lagrangian written independently in
//     Cartesian coordinates (T = m |p'|^2 / 2, V = m g p_y + k (L - l0)^2 / 2): H to 1e-12
//     (T is quadratic in v), C - tau_p to 1e-6;
//   - with the actuator off (La = 0) the stance conserves T + V (RK4 at 1e-4 s: drift below
//     1e-9 of the energy), and a vertical stance (theta = theta' = 0) is the closed-form
//     oscillation L(t) = L* + (L(0) - L*) cos(w t) + L'(0)/w sin(w t), L* = l0 - m g / k, w^2 = k/m;
//   - eq. (13)'s input makes L'' = -(k/m)(L - l0 - L_lin) exactly (1e-12);
//   - the flight's touchdown: the ballistic mass at the returned time sits at the stance
//     coordinates returned, with the same velocity (1e-12).
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/robots/slip/active_slip.hpp>

using namespace monopod;
using Slip = robots::ActiveSlip<double>;
using Vec2 = Eigen::Vector2d;

static_assert(robots::check_robot_model<Slip>());

namespace {
// Independent Lagrangian: Cartesian mass position p = (L sin theta, L cos theta).
struct Lagrangian {
  robots::ActiveSlipParams p;
  double T(const Vec2& q, const Vec2& v) const {
    const double th = q(0), L = q(1);
    const double px = v(1) * std::sin(th) + L * v(0) * std::cos(th);
    const double py = v(1) * std::cos(th) - L * v(0) * std::sin(th);
    return 0.5 * p.m * (px * px + py * py);
  }
  double V(const Vec2& q) const {
    return p.m * p.g * q(1) * std::cos(q(0)) + 0.5 * p.k * (q(1) - p.l0) * (q(1) - p.l0);
  }
};

// RK4 of the stance at a constant or state-dependent input La(t, q, v), steps of about h.
template <class Input>
void rk4(const Slip& s, double T, double h, Vec2& q, Vec2& v, Input&& La) {
  const auto nothing = [](int, double, const Vec2&, const Vec2&) {};
  s.integrate_stance(0.0, T, static_cast<int>(std::lround(T / h)), q, v, La, nothing);
}
}  // namespace

TEST_CASE("active SLIP: H and C - tau_p from finite differences of the Lagrangian") {
  const robots::ActiveSlipParams p;
  const Slip s{p};
  const Lagrangian lag{p};
  // v-differences with a large step (T is quadratic in v: central differences are exact for
  // it up to round-off), q-differences with 1e-5
  const double hv = 0.5, h = 1e-5;
  for (double th : {-0.3, 0.0, 0.2})
    for (double L : {0.45, 0.543})
      for (double dth : {-1.5, 0.7})
        for (double dL : {-1.2, 0.4}) {
          const Vec2 q{th, L}, v{dth, dL};
          const auto H = s.mass_matrix(q);
          const Vec2 rhs = s.bias(q, v) - s.passive_forces(q, v);
          for (int i = 0; i < 2; ++i) {
            const Vec2 ei = Vec2::Unit(i) * h, vi = Vec2::Unit(i) * hv;
            const auto dTdv = [&](const Vec2& qq, const Vec2& vv) { return (lag.T(qq, vv + vi) - lag.T(qq, vv - vi)) / (2 * hv); };
            for (int j = 0; j < 2; ++j) {
              const Vec2 vj = Vec2::Unit(j) * hv;
              const double Hij = (dTdv(q, v + vj) - dTdv(q, v - vj)) / (2 * hv);
              CHECK(std::abs(H(i, j) - Hij) < 1e-12);
            }
            // C_i - tau_p,i = sum_j d^2 T/(dv_i dq_j) v_j - dT/dq_i + dV/dq_i
            double mixed = 0;
            for (int j = 0; j < 2; ++j) {
              const Vec2 ej = Vec2::Unit(j) * h;
              mixed += (dTdv(q + ej, v) - dTdv(q - ej, v)) / (2 * h) * v(j);
            }
            const double dTdq = (lag.T(q + ei, v) - lag.T(q - ei, v)) / (2 * h);
            const double dVdq = (lag.V(q + ei) - lag.V(q - ei)) / (2 * h);
            CHECK(std::abs(rhs(i) - (mixed - dTdq + dVdq)) < 1e-6 * (1.0 + std::abs(rhs(i))));
          }
          CHECK(std::abs(s.kinetic_energy(q, v) - lag.T(q, v)) < 1e-12);
          CHECK(std::abs(s.potential_energy(q) - lag.V(q)) < 1e-12);
        }
}

TEST_CASE("active SLIP: the actuator off conserves T + V, and the vertical stance is the closed-form oscillation") {
  const robots::ActiveSlipParams p;
  const Slip s{p};
  const auto off = [](double, const Vec2&, const Vec2&) { return 0.0; };
  {
    Vec2 q{-0.15, p.l0}, v{1.3, -1.1};
    const double E0 = robots::mechanical_energy(s, q, v);
    double drift = 0, Lmin = q(1);
    for (int k = 0; k < 30; ++k) {
      rk4(s, 0.01, 1e-4, q, v, off);
      drift = std::max(drift, std::abs(robots::mechanical_energy(s, q, v) - E0));
      Lmin = std::min(Lmin, q(1));
    }
    MESSAGE("energy " << E0 << " J, largest drift over 0.3 s " << drift << " J, leg down to " << Lmin << " m");
    CHECK(drift < 1e-9 * std::abs(E0));
    CHECK(Lmin < p.l0 - 0.02);  // it did compress
  }
  {
    const double L0 = p.l0, dL0 = -1.4, w = s.omega(), Ls = p.l0 - p.m * p.g / p.k;
    Vec2 q{0.0, L0}, v{0.0, dL0};
    for (int k = 1; k <= 20; ++k) {
      rk4(s, 0.01, 1e-4, q, v, off);
      const double t = 0.01 * k;
      const double L = Ls + (L0 - Ls) * std::cos(w * t) + dL0 / w * std::sin(w * t);
      const double dL = -(L0 - Ls) * w * std::sin(w * t) + dL0 * std::cos(w * t);
      CHECK(std::abs(q(1) - L) < 1e-10);
      CHECK(std::abs(v(1) - dL) < 1e-9);
      CHECK(q(0) == 0.0);
      CHECK(v(0) == 0.0);
    }
  }
}

TEST_CASE("active SLIP: eq. (13)'s input cancels the nonlinear leg terms") {
  const robots::ActiveSlipParams p;
  const Slip s{p};
  for (double th : {-0.25, 0.1})
    for (double dth : {-2.0, 1.0})
      for (double L : {0.48, 0.54})
        for (double Llin : {-0.01, 0.03}) {
          const Vec2 q{th, L}, v{dth, -0.6};
          const Vec2 a = s.stance_acceleration(q, v, s.slip_input(q, v, Llin));
          CHECK(std::abs(a(1) + p.k / p.m * (L - p.l0 - Llin)) < 1e-12);
          CHECK(std::abs(a(0) - (p.g * std::sin(th) - 2 * v(1) * dth) / L) < 1e-12);  // eq. (2), signs restored
        }
}

TEST_CASE("active SLIP: ballistic flight to the touchdown angle") {
  const robots::ActiveSlipParams p;
  const Slip s{p};
  const Vec2 p0{0.1, 0.75}, dp0{0.6, 1.2};
  const double th_td = -0.12;
  const auto td = s.touchdown(p0, dp0, th_td);
  REQUIRE(td.ok);
  CHECK(td.t > 0);
  const Vec2 pt{p0(0) + dp0(0) * td.t, p0(1) + dp0(1) * td.t - 0.5 * p.g * td.t * td.t};
  const Vec2 vt{dp0(0), dp0(1) - p.g * td.t};
  CHECK((s.world_position(td.q, td.foot_x) - pt).norm() < 1e-12);
  CHECK((s.world_velocity(td.q, td.v) - vt).norm() < 1e-12);
  CHECK(vt(1) < 0);  // coming down
  CHECK(td.q(1) == p.l0);
  // a mass that never comes down to the leg's height has no touchdown
  CHECK_FALSE(s.touchdown(Vec2{0, -1.0}, Vec2{0, -0.1}, 0.0).ok);
}
