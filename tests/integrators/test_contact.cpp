// The compliant contact law (monopod::contact::Compliant) on its own, and a 2.5 kg point
// mass on it: dropped, it comes to rest at the static depth (m g / Kn)^(2/3); on a slope it
// sticks when tan(theta) < mu and slips with acceleration g (sin theta - mu cos theta) when
// tan(theta) > mu; thrown up from the ground, it reaches v^2 / (2 g).
// Stepper for the stiff contact: ImplicitTrapezoidal, adaptive, rtol 1e-6 (ode23t's
// setting in the papers), atol 1e-9 (m, m/s), h_max 1e-2 s; the drop is cross-checked with
// DormandPrince54 at the same tolerances.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <monopod/robots/contact/compliant.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/trapezoidal.hpp>

#include "point_mass.hpp"

namespace mi = monopod::integrators;
namespace mc = monopod::contact;
using mi::test::PointMassOnGround;
using Vec5 = PointMassOnGround::vector;

namespace {

// Relative closeness (doctest::Approx adds an absolute scale of 1, useless for 1e-4 m).
bool rel_close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::abs(b); }

mi::AdaptiveOptions contact_options() {
  mi::AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  o.h_max = 1e-2;
  return o;
}

template <class Stepper>
Vec5 run(Stepper& s, const PointMassOnGround& f, Vec5 x, double t_end, double& t) {
  PointMassOnGround sys = f;
  const mi::StepStatus st = s.advance_to(sys, t, x, t_end);
  REQUIRE_MESSAGE(st == mi::StepStatus::ok, "status " << std::string(mi::to_string(st)));
  return x;
}

}  // namespace

TEST_CASE("contact law: values, the d = 0 boundary, stick/slip and lift-off continuity") {
  const mc::Compliant c;
  const auto& p = c.params();
  // Above or exactly at the ground: no force, u relaxes.
  for (double y : {0.1, 0.0}) {
    const auto f = c.force(y, 0.3, -2.0, 1e-4);
    CHECK_FALSE(f.in_contact);
    CHECK(f.fx == 0.0);
    CHECK(f.fy == 0.0);
    CHECK(rel_close(f.du, -(p.Kt / p.Dt) * 1e-4, 1e-12));
  }
  // Sticking: d = 1e-4, d' = 0.01, u = 1e-6, dx = 1e-4.
  {
    const double d = 1e-4, dd = 0.01, u = 1e-6, dx = 1e-4;
    const auto f = c.force(-d, dx, -dd, u);
    CHECK(f.in_contact);
    CHECK_FALSE(f.slipping);
    CHECK(rel_close(f.fy, std::sqrt(d) * (p.Kn * d + p.Dn * dd), 1e-12));
    CHECK(rel_close(f.fx, -std::sqrt(d) * (p.Kt * u + p.Dt * dx), 1e-12));
    CHECK(f.du == dx);
  }
  // Slipping: the same but sliding fast; the force sits on the cone and the spring-damper
  // with the recomputed u' reproduces it.
  {
    const double d = 1e-4, dd = 0.0, u = 2e-5, dx = 0.5;
    const auto f = c.force(-d, dx, -dd, u);
    CHECK(f.in_contact);
    CHECK(f.slipping);
    CHECK(rel_close(f.fx, -p.mu * f.fy, 1e-12));
    CHECK(rel_close(-std::sqrt(d) * (p.Kt * u + p.Dt * f.du), f.fx, 1e-9));
    const auto g = c.force(-d, -dx, -dd, -u);  // mirror image
    CHECK(rel_close(g.fx, -f.fx, 1e-12));
  }
  // Separating faster than the spring pushes (Kn d + Dn d' <= 0): out of contact.
  {
    const double d = 1e-4;
    const double dd = -p.Kn * d / p.Dn * 1.01;
    const auto f = c.force(-d, 0.1, -dd, 1e-5);
    CHECK_FALSE(f.in_contact);
    CHECK(f.fy == 0.0);
  }
  // At lift-off the slip law's u' meets the relaxation law (u' continuous).
  {
    const double d = 1e-4, u = 1e-5;
    const double dd = -p.Kn * d / p.Dn * (1.0 - 1e-9);  // just in contact
    const auto f = c.force(-d, 1.0, -dd, u);
    CHECK(f.in_contact);
    CHECK(f.slipping);
    CHECK(rel_close(f.du, -(p.Kt / p.Dt) * u, 1e-6));
  }
}

TEST_CASE("contact parameters: validation") {
  mc::CompliantParams p;
  CHECK_NOTHROW(p.validate());
  p.Kn = -1.0;
  CHECK_THROWS_WITH_AS(p.validate(), "Kn = -1 (N/m^1.5), should be > 0", std::invalid_argument);
  p = {};
  p.Dt = 0.0;  // Dt divides in both tangential laws
  CHECK_THROWS_WITH_AS(p.validate(), "Dt = 0 (N s/m^1.5), should be > 0", std::invalid_argument);
  mc::CompliantParams bad;
  bad.mu = -0.1;
  CHECK_THROWS_WITH_AS(mc::Compliant{bad}, "mu = -0.1, should be >= 0", std::invalid_argument);
}

TEST_CASE_TEMPLATE("drop: the mass comes to rest at the static depth (m g / Kn)^(2/3)", Stepper,
                   mi::ImplicitTrapezoidal<5>, mi::DormandPrince54<5>) {
  const PointMassOnGround f;
  Stepper s{contact_options()};
  double t = 0.0;
  Vec5 x;
  x << 0.05, 0.0, 0.0, 0.0, 0.0;  // 5 cm drop: touchdown at ~1 m/s
  x = run(s, f, x, 1.5, t);
  const double d_star = std::pow(f.m * f.g / f.ground.params().Kn, 2.0 / 3.0);
  const auto& st = s.stats();
  MESSAGE("rest depth " << -x[0] << " vs d* " << d_star << " (rel. err "
                        << (-x[0] - d_star) / d_star << "), dy " << x[1] << "; accepted "
                        << st.accepted << ", rejected " << st.rejected << ", f evals "
                        << st.rhs_evals << ", jacobians " << st.jacobian_evals);
  CHECK(rel_close(-x[0], d_star, 1e-6));
  CHECK(std::abs(x[1]) < 1e-7);
  CHECK(std::abs(x[2]) < 1e-12);  // no tangential motion from a vertical drop
}

TEST_CASE("slope with tan(theta) < mu: the mass sticks") {
  PointMassOnGround f;
  f.theta = 30.0 * std::numbers::pi / 180.0;  // tan = 0.577 < mu = 1
  mi::ImplicitTrapezoidal<5> s{contact_options()};
  const double m = f.m, g = f.g, Kn = f.ground.params().Kn, Kt = f.ground.params().Kt;
  // Start resting on the ground at the static normal depth, tangential spring unloaded.
  const double d0 = std::pow(m * g * std::cos(f.theta) / Kn, 2.0 / 3.0);
  double t = 0.0;
  Vec5 x;
  x << -d0, 0.0, 0.0, 0.0, 0.0;
  x = run(s, f, x, 0.5, t);
  const Vec5 x_half = x;
  x = run(s, f, x, 1.5, t);
  // Sticking loads the tangential spring until Kt u sqrt(d) = m g sin(theta); the point has
  // moved by exactly that deformation (x' = u' while sticking) and then stays.
  const double u_star = m * g * std::sin(f.theta) / (Kt * std::sqrt(d0));
  MESSAGE("x(0.5) " << x_half[2] << ", x(1.5) " << x[2] << ", drift " << x[2] - x_half[2]
                    << ", u* " << u_star << ", accepted " << s.stats().accepted);
  CHECK(std::abs(x[2] - x_half[2]) < 1e-9);
  CHECK(std::abs(x[3]) < 1e-8);
  CHECK(rel_close(x[2], u_star, 1e-4));
  CHECK(rel_close(x[4], u_star, 1e-4));
  CHECK_FALSE(f.ground.force(x[0], x[3], x[1], x[4]).slipping);
}

TEST_CASE("slope with tan(theta) > mu: the mass slips at g (sin theta - mu cos theta)") {
  PointMassOnGround f;
  f.theta = 60.0 * std::numbers::pi / 180.0;  // tan = 1.73 > mu = 1
  mi::ImplicitTrapezoidal<5> s{contact_options()};
  const double m = f.m, g = f.g, Kn = f.ground.params().Kn, mu = f.ground.params().mu;
  const double d0 = std::pow(m * g * std::cos(f.theta) / Kn, 2.0 / 3.0);
  double t = 0.0;
  Vec5 x;
  x << -d0, 0.0, 0.0, 0.0, 0.0;
  x = run(s, f, x, 0.5, t);
  const Vec5 x1 = x;
  x = run(s, f, x, 1.0, t);
  const double a_measured = (x[3] - x1[3]) / 0.5;
  const double a_expected = g * (std::sin(f.theta) - mu * std::cos(f.theta));
  MESSAGE("slip acceleration " << a_measured << " vs " << a_expected << " (rel. err "
                               << (a_measured - a_expected) / a_expected << "), accepted "
                               << s.stats().accepted << ", rejected " << s.stats().rejected);
  CHECK(rel_close(a_measured, a_expected, 1e-6));
  CHECK(f.ground.force(x[0], x[3], x[1], x[4]).slipping);
  CHECK(rel_close(-x[0], d0, 1e-6));  // still supported, at the same depth
}

TEST_CASE("thrown up from the ground: apex v^2 / (2 g), and u relaxes in flight") {
  const PointMassOnGround f;
  mi::ImplicitTrapezoidal<5> s{contact_options()};
  const double v = 2.0, u0 = 1e-5;
  double t = 0.0;
  Vec5 x;
  x << 0.0, v, 0.0, 0.0, u0;  // at y = 0 (d = 0): no contact force
  PointMassOnGround sys = f;
  const auto vertical_velocity = [](double, const Vec5& s) { return s[1]; };
  mi::EventHit<5, double> apex{};
  for (int i = 0; i < 100000 && !apex.found; ++i) {
    REQUIRE(s.step(sys, t, x, 1.0) == mi::StepStatus::ok);
    apex = mi::locate_event(s.last_step(), vertical_velocity, mi::Direction::falling);
  }
  REQUIRE(apex.found);
  const double Kt = f.ground.params().Kt, Dt = f.ground.params().Dt;
  MESSAGE("apex " << apex.x[0] << " vs " << v * v / (2 * f.g) << " at t " << apex.t << " vs "
                  << v / f.g << "; u " << apex.x[4] << " vs " << u0 * std::exp(-Kt / Dt * apex.t));
  CHECK(rel_close(apex.x[0], v * v / (2 * f.g), 1e-9));
  CHECK(rel_close(apex.t, v / f.g, 1e-9));
  // u decays 4000-fold (time constant Dt/Kt = 24 ms): accurate to the absolute tolerance.
  CHECK(std::abs(apex.x[4] - u0 * std::exp(-Kt / Dt * apex.t)) < 1e-9);
  CHECK(apex.x[4] < u0 * 1e-3);
}
