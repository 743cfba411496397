// Time derivatives of FRANK's stance accelerations along the motion, by forward-mode dual
// numbers: the jets HOPFL (laws/frank/hopfl.hpp) and the hip PFL (laws/frank/hip_pfl.hpp) need.
//
// In stance (foot pinned) the accelerations are a(q, v, u) = Frank::stance_acceleration with
// the controller's friction smoothing width. Along a motion with inputs u(t) = (u_leg, u_hip(t)):
//     a0 = a(q, v, u)                                      (q'')
//     a1 = d/dt a = jerk q'''                               first-order dual in t
//     a2 = d^2/dt^2 a = jounce q''''                         second-order (nested) dual in t
// Each order evaluates the model once more, on the state's Taylor jet in t:
//     q(t) = q + v t + a0 t^2/2,  v(t) = v + a0 t + a1 t^2/2,  u_hip(t) = u + u' t + u'' t^2/2,
// seeded as a dual of duals: x = (x0 + x1 e1) + (x1 + x2 e1) e2, whose e1 e2 part of f(x) is
// d^2 f/dt^2 = f'' x1^2 + f' x2 (Eigen::AutoDiffScalar nested, fixed-size, no allocation).
// u_leg is held constant in the jets: its rate would enter La''' only, and no component of
// a depends on La' except a_La itself (the SEA's friction), so L'''' = a2(L) is exact
// with it; other components of a2 are not used (they would miss nu u_leg'/me terms).
// A hip law h(q, v) templated on the scalar may be evaluated on the same jets (its u, u', u'').
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <monopod/robots/frank/frank.hpp>

namespace monopod::laws {

using Dual1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
using Dual2 = Eigen::AutoDiffScalar<Eigen::Matrix<Dual1, 1, 1>>;

namespace detail {
inline Dual1 jet1(double x0, double x1) { return Dual1(x0, Eigen::Matrix<double, 1, 1>(x1)); }
// x0 + x1 t + x2 t^2/2 as a nested dual (first and second derivative in t both seeded).
inline Dual2 jet2(double x0, double x1, double x2) {
  return Dual2(jet1(x0, x1), Eigen::Matrix<Dual1, 1, 1>(jet1(x1, x2)));
}
inline double d1(const Dual1& x) { return x.derivatives()(0); }
inline double d2(const Dual2& x) { return x.derivatives()(0).derivatives()(0); }
inline double d1(const Dual2& x) { return x.value().derivatives()(0); }
}  // namespace detail

class FrankStanceJets {
 public:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  FrankStanceJets(const robots::FrankParams& p, double width) : m0_{p}, m1_{p}, m2_{p}, width_{width} {}

  const robots::Frank<double>& model() const noexcept { return m0_; }
  double width() const noexcept { return width_; }

  // q'' at (q, v) with currents (u_leg, u_hip).
  Vec6 accel(const Vec6& q, const Vec6& v, double u_leg, double u_hip) const {
    return m0_.stance_acceleration(q, v, Eigen::Vector2d{u_leg, u_hip}, width_);
  }
  // q''' given a0 = q'' and the hip current's rate.
  Vec6 jerk(const Vec6& q, const Vec6& v, const Vec6& a0, double u_leg, double u_hip, double du_hip) const {
    Eigen::Matrix<Dual1, 6, 1> qj, vj;
    for (int i = 0; i < 6; ++i) {
      qj(i) = detail::jet1(q(i), v(i));
      vj(i) = detail::jet1(v(i), a0(i));
    }
    const Eigen::Matrix<Dual1, 2, 1> u{Dual1(u_leg), detail::jet1(u_hip, du_hip)};
    const auto a = m1_.stance_acceleration(qj, vj, u, width_);
    Vec6 out;
    for (int i = 0; i < 6; ++i) out(i) = detail::d1(a(i));
    return out;
  }
  // q'''' (exact in its L component, see above) given a0, a1 and the hip current's jet.
  Vec6 jounce(const Vec6& q, const Vec6& v, const Vec6& a0, const Vec6& a1, double u_leg, double u_hip,
              double du_hip, double ddu_hip) const {
    Eigen::Matrix<Dual2, 6, 1> qj, vj;
    for (int i = 0; i < 6; ++i) {
      qj(i) = detail::jet2(q(i), v(i), a0(i));
      vj(i) = detail::jet2(v(i), a0(i), a1(i));
    }
    const Eigen::Matrix<Dual2, 2, 1> u{Dual2(Dual1(u_leg)), detail::jet2(u_hip, du_hip, ddu_hip)};
    const auto a = m2_.stance_acceleration(qj, vj, u, width_);
    Vec6 out;
    for (int i = 0; i < 6; ++i) out(i) = detail::d2(a(i));
    return out;
  }

  // The jets of the state, for evaluating a hip law h(q, v) on them.
  static void state_jet1(const Vec6& q, const Vec6& v, const Vec6& a0, Eigen::Matrix<Dual1, 6, 1>& qj,
                         Eigen::Matrix<Dual1, 6, 1>& vj) {
    for (int i = 0; i < 6; ++i) {
      qj(i) = detail::jet1(q(i), v(i));
      vj(i) = detail::jet1(v(i), a0(i));
    }
  }
  static void state_jet2(const Vec6& q, const Vec6& v, const Vec6& a0, const Vec6& a1,
                         Eigen::Matrix<Dual2, 6, 1>& qj, Eigen::Matrix<Dual2, 6, 1>& vj) {
    for (int i = 0; i < 6; ++i) {
      qj(i) = detail::jet2(q(i), v(i), a0(i));
      vj(i) = detail::jet2(v(i), a0(i), a1(i));
    }
  }

 private:
  robots::Frank<double> m0_;
  robots::Frank<Dual1> m1_;
  robots::Frank<Dual2> m2_;
  double width_;
};

}  // namespace monopod::laws
