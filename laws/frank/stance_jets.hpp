// Time derivatives of FRANK's stance accelerations along the motion: the jets HOPFL
// (laws/frank/hopfl.hpp) and the hip PFL (laws/frank/hip_pfl.hpp) need.
//
// In stance (foot pinned) the accelerations are a(q, v, u) = Frank::stance_acceleration with
// the controller's friction smoothing width. Along a motion with inputs u(t) = (u_leg, u_hip(t)):
//     a0 = a(q, v, u)                                      (q'')
//     a1 = d/dt a = jerk q'''                               first order in t
//     a2 = d^2/dt^2 a = jounce q''''                         second order in t
// Each order evaluates the model once, on the state's truncated Taylor series in t
// (robots::Taylor<K>, robots/frank/taylor.hpp):
//     q(t) = q + v t + a0 t^2/2,  v(t) = v + a0 t + a1 t^2/2,  u_hip(t) = u + u' t + u'' t^2/2,
// and the result's coefficients are a0, a1 and a2 / 2: the same numbers as forward-mode dual
// numbers seeded with these jets (nested to depth 2 for the jounce), at fewer operations.
// u_leg is held constant in the jets: its rate would enter La''' only, and no component of
// a depends on La' except a_La itself (the SEA's friction), so L'''' = a2(L) is exact
// with it; other components of a2 are not used (they would miss nu u_leg'/me terms).
// The first-order response of a0 to (u_leg, u_hip, La) (Frank::stance_acceleration's
// response overload) tells how L'''' moves with u_leg and u_hip'' without evaluating the
// jets again (Hopfl::solve).
// A hip law h(q, v) templated on the scalar may be evaluated on the same jets (its u, u', u''):
// state_jet1 / state_jet2 build them, as Taylor series or as Eigen's dual numbers (Dual1, Dual2).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/taylor.hpp>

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
template <int K>
double d1(const robots::Taylor<K>& x) {
  return x.derivative(1);
}
inline double d2(const robots::Taylor<2>& x) { return x.derivative(2); }
}  // namespace detail

// The stance jets at u_leg = 0 along a hip input (u, u'): a0 = q'' with its first-order
// response (FrankStanceJets::Response) and a1 = q''', as the hip PFL computes them and HOPFL
// reads them (HipPfl::hip_input, Hopfl::solve_on: one evaluation of each for both laws).
struct FrankStanceJetValues {
  Eigen::Matrix<double, 6, 1> a0 = Eigen::Matrix<double, 6, 1>::Zero(), a1 = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 3> response = Eigen::Matrix<double, 6, 3>::Zero();
};

class FrankStanceJets {
 public:
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Jet1 = robots::Taylor<1>;
  using Jet2 = robots::Taylor<2>;
  // Columns d a / d u_leg, d a / d u_hip [m/s^2 per A], d a / d La [1/s^2].
  using Response = Eigen::Matrix<double, 6, 3>;
  FrankStanceJets(const robots::FrankParams& p, double width) : m0_{p}, m1_{p}, m2_{p}, width_{width} {}

  const robots::Frank<double>& model() const noexcept { return m0_; }
  double width() const noexcept { return width_; }

  // q'' at (q, v) with currents (u_leg, u_hip).
  Vec6 accel(const Vec6& q, const Vec6& v, double u_leg, double u_hip) const {
    return m0_.stance_acceleration(q, v, Eigen::Vector2d{u_leg, u_hip}, width_);
  }
  // The same, with its first-order response to (u_leg, u_hip, La) into `response`.
  Vec6 accel(const Vec6& q, const Vec6& v, double u_leg, double u_hip, Response& response) const {
    return m0_.stance_acceleration(q, v, Eigen::Vector2d{u_leg, u_hip}, width_, response);
  }
  // q''' given a0 = q'' and the hip current's rate.
  Vec6 jerk(const Vec6& q, const Vec6& v, const Vec6& a0, double u_leg, double u_hip, double du_hip) const {
    Eigen::Matrix<Jet1, 6, 1> qj, vj;
    state_jet1(q, v, a0, qj, vj);
    const Eigen::Matrix<Jet1, 2, 1> u{Jet1(u_leg), robots::taylor_jet(u_hip, du_hip)};
    const auto a = m1_.stance_acceleration(qj, vj, u, width_);
    Vec6 out;
    for (int i = 0; i < 6; ++i) out(i) = a(i).derivative(1);
    return out;
  }
  // q'''' (exact in its L component, see above) given a0, a1 and the hip current's jet.
  Vec6 jounce(const Vec6& q, const Vec6& v, const Vec6& a0, const Vec6& a1, double u_leg, double u_hip,
              double du_hip, double ddu_hip) const {
    Eigen::Matrix<Jet2, 6, 1> qj, vj;
    state_jet2(q, v, a0, a1, qj, vj);
    const Eigen::Matrix<Jet2, 2, 1> u{Jet2(u_leg), robots::taylor_jet(u_hip, du_hip, ddu_hip)};
    const auto a = m2_.stance_acceleration(qj, vj, u, width_);
    Vec6 out;
    for (int i = 0; i < 6; ++i) out(i) = a(i).derivative(2);
    return out;
  }

  // The jets of the state, for evaluating a hip law h(q, v) on them: truncated Taylor series
  // or nested duals (read u' = detail::d1(h), u'' = detail::d2(h) for either).
  static void state_jet1(const Vec6& q, const Vec6& v, const Vec6& a0, Eigen::Matrix<Jet1, 6, 1>& qj,
                         Eigen::Matrix<Jet1, 6, 1>& vj) {
    for (int i = 0; i < 6; ++i) {
      qj(i) = robots::taylor_jet(q(i), v(i));
      vj(i) = robots::taylor_jet(v(i), a0(i));
    }
  }
  static void state_jet2(const Vec6& q, const Vec6& v, const Vec6& a0, const Vec6& a1,
                         Eigen::Matrix<Jet2, 6, 1>& qj, Eigen::Matrix<Jet2, 6, 1>& vj) {
    for (int i = 0; i < 6; ++i) {
      qj(i) = robots::taylor_jet(q(i), v(i), a0(i));
      vj(i) = robots::taylor_jet(v(i), a0(i), a1(i));
    }
  }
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
  robots::Frank<Jet1> m1_;
  robots::Frank<Jet2> m2_;
  double width_;
};

}  // namespace monopod::laws
