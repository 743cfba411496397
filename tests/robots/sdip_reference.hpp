// Test-side reference geometry of the SDIP, written independently of springy_dip.hpp from
// the link positions alone (ICRA 2021 Fig. 1 conventions), plus random states and
// finite-difference helpers. Only the tests use it.
#pragma once

#include <array>
#include <random>

#include <Eigen/Core>

#include <monopod/robots/dip/springy_dip.hpp>

namespace sdip_test {

using Params = monopod::robots::SpringyDipParams<double>;
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Mat5 = Eigen::Matrix<double, 5, 5>;

// CoM positions of links 1..3 and their absolute angles for floating q = (x, y, q1, q2, q3).
struct Bodies {
  std::array<Vec2, 3> r;
  std::array<double, 3> angle;
};

inline Bodies bodies(const Params& p, const Vec5& q) {
  const Vec2 foot(q(0), q(1));
  const Vec2 e1(-std::sin(q(2)), std::cos(q(2)));
  const Vec2 e3(std::cos(q(2) + q(4)), std::sin(q(2) + q(4)));
  const Vec2 hip = foot + (p.l1 + p.l2 + q(3)) * e1;
  Bodies b;
  b.r[0] = foot + p.c1 * e1;
  b.r[1] = foot + (p.l1 + q(3) + p.c2) * e1;
  b.r[2] = hip + p.c3 * e3;
  b.angle = {q(2), q(2), q(2) + q(4)};
  return b;
}

inline double mass(const Params& p, int i) { return i == 0 ? p.m1 : i == 1 ? p.m2 : p.m3; }
inline double inertia(const Params& p, int i) { return i == 0 ? p.I1 : i == 1 ? p.I2 : p.I3; }

// Angular momentum about the (fixed point at the) foot from its definition,
// sum m (r - p) x v + I w, with the velocities by central differences along dq.
inline double angular_momentum_reference(const Params& p, const Vec5& q, const Vec5& dq) {
  const double h = 1e-6;
  const Bodies b = bodies(p, q);
  const Bodies bp = bodies(p, q + h * dq);
  const Bodies bm = bodies(p, q - h * dq);
  double L = 0;
  for (int i = 0; i < 3; ++i) {
    const Vec2 d = b.r[i] - Vec2(q(0), q(1));
    const Vec2 v = (bp.r[i] - bm.r[i]) / (2 * h);
    const double w = (bp.angle[i] - bm.angle[i]) / (2 * h);
    L += mass(p, i) * (d.x() * v.y() - d.y() * v.x()) + inertia(p, i) * w;
  }
  return L;
}

inline double gravity_potential_reference(const Params& p, const Vec5& q) {
  const Bodies b = bodies(p, q);
  double V = 0;
  for (int i = 0; i < 3; ++i) V += mass(p, i) * p.g * b.r[i].y();
  return V;
}

// Every parameter perturbed by a factor in [0.5, 1.5]; c_i kept inside its link.
inline Params random_params(std::mt19937& rng, const Params& base) {
  std::uniform_real_distribution<double> f(0.5, 1.5);
  Params p = base;
  monopod::params::for_each_field(p, [&](std::string_view, double& v, const monopod::params::Info&) { v *= f(rng); });
  std::uniform_real_distribution<double> frac(0.05, 0.95);
  p.c1 = frac(rng) * p.l1;
  p.c2 = frac(rng) * p.l2;
  p.c3 = frac(rng) * p.l3;
  return p;
}

struct State {
  Vec5 q, dq;
};

inline State random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-1.0, 1.0), ang(-3.14159, 3.14159),
      slide(-0.1, 0.1), vel(-8.0, 8.0);
  State s;
  s.q << pos(rng), pos(rng), ang(rng), slide(rng), ang(rng);
  for (int i = 0; i < 5; ++i) s.dq(i) = vel(rng);
  s.dq(3) *= 0.3;  // spring rates of m/s, not tens
  return s;
}

// max |a - b| / max |b|
template <class A, class B>
double rel_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace sdip_test
