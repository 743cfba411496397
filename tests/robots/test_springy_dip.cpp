// SpringyDip: H and C against the Lagrangian by finite differences, the identities of
// eqs. (4), (6), (8), (9) of the ICRA 2021 paper, joint 0 vs floating base, energy rate.
#include <doctest/doctest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "sdip_reference.hpp"

using monopod::robots::SpringyDip;
using namespace sdip_test;

namespace {

// Cases: three presets and random parameter sets, each with random states.
template <class F>
void for_random_cases(int n, F&& f) {
  std::mt19937 rng(20210530);
  const Params bases[] = {monopod::robots::presets::icra2021(),
                          monopod::robots::presets::hosm(),
                          monopod::robots::presets::hosm_failed()};
  for (int k = 0; k < n; ++k) {
    const Params p = k < 3 ? bases[k] : random_params(rng, bases[k % 3]);
    const SpringyDip<double> robot(p);
    const State s = random_state(rng);
    f(robot, s);
  }
}

// dH/dq_k by central differences.
std::array<Mat5, 5> mass_matrix_gradient(const SpringyDip<double>& r, const Vec5& q) {
  const double h = 1e-6;
  std::array<Mat5, 5> dH;
  for (int k = 0; k < 5; ++k) {
    Vec5 e = Vec5::Zero();
    e(k) = h;
    dH[k] = (r.mass_matrix(q + e) - r.mass_matrix(q - e)) / (2 * h);
  }
  return dH;
}

}  // namespace

TEST_CASE("bias equals the Lagrangian velocity and gravity terms (finite differences)") {
  double worst = 0;
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const auto dH = mass_matrix_gradient(r, s.q);
    const auto& p = r.params();
    Vec5 C_ref = Vec5::Zero();
    const double h = 1e-6;
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 5; ++k)
          C_ref(i) += (dH[k](i, j) - 0.5 * dH[i](j, k)) * s.dq(j) * s.dq(k);
      Vec5 e = Vec5::Zero();
      e(i) = h;
      // gravity from the independent reference geometry, not from the model
      C_ref(i) += (gravity_potential_reference(p, s.q + e) -
                   gravity_potential_reference(p, s.q - e)) / (2 * h);
    }
    const double d = rel_diff(r.bias(s.q, s.dq), C_ref);
    worst = std::max(worst, d);
    CHECK(d < 1e-7);
  });
  MESSAGE("worst relative difference C vs Lagrangian FD: " << worst);
}

TEST_CASE("mass matrix is symmetric positive definite and matches the kinetic energy") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const Mat5 H = r.mass_matrix(s.q);
    CHECK((H - H.transpose()).cwiseAbs().maxCoeff() == 0.0);
    const Eigen::SelfAdjointEigenSolver<Mat5> eig(H);
    CHECK(eig.eigenvalues().minCoeff() > 0.0);
    // T = 1/2 sum m v^2 + 1/2 I w^2 from the reference geometry
    const auto& p = r.params();
    const double h = 1e-6;
    const Bodies bp = bodies(p, s.q + h * s.dq), bm = bodies(p, s.q - h * s.dq);
    double T = 0;
    for (int i = 0; i < 3; ++i) {
      const Vec2 v = (bp.r[i] - bm.r[i]) / (2 * h);
      const double w = (bp.angle[i] - bm.angle[i]) / (2 * h);
      T += 0.5 * mass(p, i) * v.squaredNorm() + 0.5 * inertia(p, i) * w * w;
    }
    CHECK(r.kinetic_energy(s.q, s.dq) == doctest::Approx(T).epsilon(1e-8));
  });
}

TEST_CASE("eq. (6): L = H11 dq1 + H12 dq2 + H13 dq3 is the angular momentum about the foot") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const auto& p = r.params();
    // fixed base: foot at rest at the origin
    Vec5 q = s.q, dq = s.dq;
    q.head<2>().setZero();
    dq.head<2>().setZero();
    const Vec3 qf = q.tail<3>(), dqf = dq.tail<3>();
    const double L_ref = angular_momentum_reference(p, q, dq);
    const double scale = 1.0 + std::abs(L_ref);
    const auto H = r.mass_matrix_fixed(qf);
    CHECK(std::abs(H.row(0).dot(dqf) - L_ref) < 1e-8 * scale);
    CHECK(std::abs(r.angular_momentum_fixed(qf, dqf) - L_ref) < 1e-8 * scale);
    // floating base, moving foot: L about the point coinciding with the foot
    const double Lf_ref = angular_momentum_reference(p, s.q, s.dq);
    CHECK(std::abs(r.angular_momentum_about_foot(s.q, s.dq) - Lf_ref) <
          1e-8 * (1.0 + std::abs(Lf_ref)));
  });
}

TEST_CASE("eq. (8): m cx' = H01 dq1 + H02 dq2 + H03 dq3, and the CoM velocity") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const double m = r.total_mass();
    const Vec3 qf = s.q.tail<3>(), dqf = s.dq.tail<3>();
    const auto fd = r.fixed_dynamics(qf, dqf);
    const double h = 1e-6;
    const Vec2 v_fd = (r.com_fixed(qf + h * dqf) - r.com_fixed(qf - h * dqf)) / (2 * h);
    const double sum = fd.H.row(0).tail<3>().dot(dqf);
    CHECK(std::abs(sum - m * v_fd.x()) < 1e-8 * (1 + std::abs(sum)));
    CHECK((r.com_velocity_fixed(qf, dqf) - v_fd).norm() < 1e-8 * (1 + v_fd.norm()));
    // floating
    const Vec2 vf_fd = (r.com(s.q + h * s.dq) - r.com(s.q - h * s.dq)) / (2 * h);
    CHECK((r.com_velocity(s.q, s.dq) - vf_fd).norm() < 1e-8 * (1 + vf_fd.norm()));
    // and the CoM itself against the reference bodies
    const Bodies b = bodies(r.params(), s.q);
    const Vec2 c_ref =
        (r.params().m1 * b.r[0] + r.params().m2 * b.r[1] + r.params().m3 * b.r[2]) / m;
    CHECK((r.com(s.q) - c_ref).norm() < 1e-14);
  });
}

TEST_CASE("eqs. (4) and (9): L' = -m g cx and tau0 = m cx'' on the pinned robot") {
  for_random_cases(100, [&](const SpringyDip<double>& r, const State& s) {
    const double m = r.total_mass(), g = r.params().g;
    const Vec3 q = s.q.tail<3>(), dq = s.dq.tail<3>();
    const double tau3 = 3.7;
    const Vec3 ddq = r.forward_dynamics_fixed(q, dq, tau3);
    const double h = 1e-6;
    // total derivatives along the motion: d/dt f(q, dq) = f_q dq + f_dq ddq
    const auto ddt_L = [&] {
      return (r.angular_momentum_fixed(q + h * dq, dq + h * ddq) -
              r.angular_momentum_fixed(q - h * dq, dq - h * ddq)) / (2 * h);
    };
    const double Ldot = ddt_L();
    CHECK(std::abs(Ldot + m * g * r.com_fixed(q).x()) < 1e-6 * (1 + std::abs(Ldot)));
    const auto fd = r.fixed_dynamics(q, dq);
    Eigen::Vector4d dd;
    dd << 0, ddq;
    const double tau0 = fd.H.row(0).dot(dd) + fd.C(0);
    const double cxdd = (r.com_velocity_fixed(q + h * dq, dq + h * ddq).x() -
                         r.com_velocity_fixed(q - h * dq, dq - h * ddq).x()) / (2 * h);
    CHECK(std::abs(tau0 - m * cxdd) < 1e-6 * (1 + std::abs(tau0)));
  });
}

TEST_CASE("fixed_dynamics equals the floating H and C with the y row and column removed") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    Vec5 q = s.q, dq = s.dq;
    dq.head<2>().setZero();  // joint 0 never moves; y is held by the ground
    const auto fd = r.fixed_dynamics(q.tail<3>(), dq.tail<3>());
    const Mat5 H = r.mass_matrix(q);
    const Vec5 C = r.bias(q, dq);
    const int keep[4] = {0, 2, 3, 4};
    for (int i = 0; i < 4; ++i) {
      CHECK(fd.C(i) == doctest::Approx(C(keep[i])).epsilon(1e-14).scale(1.0));
      for (int j = 0; j < 4; ++j) CHECK(fd.H(i, j) == doctest::Approx(H(keep[i], keep[j])));
    }
    CHECK((r.mass_matrix_fixed(q.tail<3>()) - H.bottomRightCorner<3, 3>()).norm() == 0.0);
    CHECK((r.bias_fixed(q.tail<3>(), dq.tail<3>()) - C.tail<3>()).norm() == 0.0);
    // the bias does not depend on the foot's position or velocity
    CHECK((r.bias(s.q, s.dq) - C).norm() < 1e-12 * C.norm());
  });
}

TEST_CASE("energy rate equals the power of the foot force, hip torque and damper") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const Vec2 f(11.0, 37.0);
    const double tau3 = -2.5;
    const Vec5 ddq = r.forward_dynamics(s.q, s.dq, tau3, f);
    const auto E = [&](const Vec5& q, const Vec5& dq) {
      return r.kinetic_energy(q, dq) + r.potential_energy(q);
    };
    const double h = 1e-6;
    const double Edot =
        (E(s.q + h * s.dq, s.dq + h * ddq) - E(s.q - h * s.dq, s.dq - h * ddq)) / (2 * h);
    const double P = f.dot(s.dq.head<2>()) + tau3 * s.dq(4) -
                     r.params().D * s.dq(3) * s.dq(3);
    CHECK(std::abs(Edot - P) < 1e-6 * (1 + std::abs(P)));
    // forward dynamics satisfies the equation of motion
    Vec5 tau = Vec5::Zero();
    tau << f, 0, r.spring_force(s.q(3), s.dq(3)), tau3;
    CHECK((r.mass_matrix(s.q) * ddq + r.bias(s.q, s.dq) - tau).norm() < 1e-10 * tau.norm() + 1e-9);
  });
}

TEST_CASE("potential energy: gravity of every link plus the spring") {
  for_random_cases(50, [&](const SpringyDip<double>& r, const State& s) {
    const auto& p = r.params();
    const double V = gravity_potential_reference(p, s.q) + 0.5 * p.K * s.q(3) * s.q(3);
    CHECK(r.potential_energy(s.q) == doctest::Approx(V).epsilon(1e-13));
    CHECK(r.spring_force(s.q(3), s.dq(3)) == -p.K * s.q(3) - p.D * s.dq(3));
  });
}

TEST_CASE("all-zero configuration: leg vertical, torso horizontal to +x") {
  const SpringyDip<double> r(monopod::robots::presets::icra2021());
  const auto& p = r.params();
  const Vec5 q = Vec5::Zero();
  const Vec2 c = r.com(q);
  CHECK(c.x() == doctest::Approx(p.m3 * p.c3 / r.total_mass()));
  CHECK(c.y() == doctest::Approx((p.m1 * p.c1 + p.m2 * (p.l1 + p.c2) + p.m3 * (p.l1 + p.l2)) /
                                 r.total_mass()));
  // positive q1 leans the leg to -x (counter-clockwise)
  Vec5 q1 = q;
  q1(2) = 0.1;
  CHECK(r.com(q1).x() < c.x());
  // positive q2 extends the leg
  Vec5 q2 = q;
  q2(3) = 0.01;
  CHECK(r.com(q2).y() == doctest::Approx(c.y() + 0.01 * (p.m2 + p.m3) / r.total_mass()));
}

TEST_CASE("fixed_dynamics' cx is the CoM x relative to the foot, and H(y, q1) = m cx") {
  for_random_cases(200, [&](const SpringyDip<double>& r, const State& s) {
    const auto fd = r.fixed_dynamics(s.q.tail<3>(), s.dq.tail<3>());
    const double cx = r.com_fixed(s.q.tail<3>())(0);
    CHECK(fd.cx == doctest::Approx(cx).epsilon(1e-12).scale(1.0));
    CHECK(r.mass_matrix(s.q)(1, 2) == doctest::Approx(r.total_mass() * cx).epsilon(1e-12).scale(1.0));
  });
}

TEST_CASE("mass_matrix_and_bias equals mass_matrix and bias exactly (one trigonometry)") {
  for_random_cases(50, [](const SpringyDip<double>& robot, const State& s) {
    const auto hc = robot.mass_matrix_and_bias(s.q, s.dq);
    CHECK(hc.H == robot.mass_matrix(s.q));
    CHECK(hc.C == robot.bias(s.q, s.dq));
  });
}

// forward_dynamics solves the Schur complement of the foot block by cofactors (one
// division); floating_solve<S, 3> by LDL^T: the two agree to rounding, and H ddq = rhs
// holds to rounding of the right-hand side's scale.
TEST_CASE("forward_dynamics: the cofactor solve equals the LDL^T solve and satisfies H ddq + C = tau") {
  for_random_cases(200, [](const SpringyDip<double>& robot, const State& s) {
    const Vec2 f(3.0, 40.0);
    const double tau3 = 1.7;
    const Vec5 ddq = robot.forward_dynamics(s.q, s.dq, tau3, f);
    const auto hc = robot.mass_matrix_and_bias(s.q, s.dq);
    Vec5 rhs = -hc.C;
    rhs(0) += f(0);
    rhs(1) += f(1);
    rhs(3) += robot.spring_force(s.q(3), s.dq(3));
    rhs(4) += tau3;
    const Vec5 ldlt = monopod::robots::detail::floating_solve<double, 3>(hc.H, rhs);
    const double scale = rhs.cwiseAbs().maxCoeff() + (hc.H.cwiseAbs() * ddq.cwiseAbs()).maxCoeff();
    CHECK((hc.H * ddq - rhs).cwiseAbs().maxCoeff() <= 1e-13 * scale);
    CHECK((ddq - ldlt).cwiseAbs().maxCoeff() <= 1e-12 * (ldlt.cwiseAbs().maxCoeff() + 1.0));
  });
}
