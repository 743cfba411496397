// HosmObserver (laws/hosm/observer.hpp): convergence on synthetic systems with known
// parameters, no divergence without excitation, no NaN at e = 0, for both discretisations
// and both regressor models.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include <monopod/laws/hosm/observer.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "hosm_robot_trajectory.hpp"
#include "laws_test_support.hpp"

using namespace monopod;
using laws::HosmEstimator;
using laws::HosmStep;
using laws::RegressorModel;

namespace {
constexpr double h = 1e-3;  // s, the controller period

// The time after which both estimates stay within tol (relative) of theta until t_end, or
// +inf if they are outside at the end.
struct Convergence {
  double settled_at = std::numeric_limits<double>::infinity();
  double worst_after = 0.0;  // largest relative error after settled_at
  Eigen::Vector2d final_theta = Eigen::Vector2d::Zero();
  bool inside = false;
  // One sample: the estimate theta at t, with relative error err against the truth.
  void observe(double t, double err, double tol, const Eigen::Vector2d& theta) {
    if (err <= tol && !inside) {
      inside = true;
      settled_at = t;
      worst_after = 0.0;
    } else if (err > tol) {
      inside = false;
      settled_at = std::numeric_limits<double>::infinity();
    }
    if (inside) worst_after = std::max(worst_after, err);
    final_theta = theta;
  }
};

// Scalar channel w' = f + G theta with G = c (-q2, -q2'), q2 = A sin(om t) + B sin(om2 t),
// f = 0.3 cos 2t, integrated in closed form.
struct Synthetic {
  double c = 1.5, A = 0.03, B = 0.01, om = 2 * M_PI * 1.7, om2 = 2 * M_PI * 4.3;
  Eigen::Vector2d theta{1000.0, 8.0};
  double q2(double t) const { return A * std::sin(om * t) + B * std::sin(om2 * t); }
  double dq2(double t) const { return A * om * std::cos(om * t) + B * om2 * std::cos(om2 * t); }
  Eigen::Vector2d G(double t) const { return Eigen::Vector2d(-c * q2(t), -c * dq2(t)); }
  double f(double t) const { return 0.3 * std::cos(2 * t); }
  // w(t) = 0.15 sin 2t - c K int q2 - c D q2
  double w(double t) const {
    const double int_q2 = A / om * (1 - std::cos(om * t)) + B / om2 * (1 - std::cos(om2 * t));
    return 0.15 * std::sin(2 * t) - c * theta(0) * int_q2 - c * theta(1) * q2(t);
  }
};

template <HosmStep Step>
Convergence run_synthetic(const Synthetic& sys, double t_end, double tol, double h = 1e-3,
                          double* variation = nullptr) {
  const HosmEstimator est{};
  HosmEstimator::State s;
  Convergence c;
  for (int k = 0; k * h <= t_end; ++k) {
    const double t = k * h;
    const Eigen::Vector2d before = s.theta;
    est.step<Step>(s, sys.w(t), sys.G(t), sys.f(t), h);
    if (variation != nullptr && t > t_end - 5.0) *variation += std::abs(s.theta(1) - before(1));
    const double err = std::max(std::abs(s.theta(0) / sys.theta(0) - 1), std::abs(s.theta(1) / sys.theta(1) - 1));
    REQUIRE(std::isfinite(err));
    c.observe(t, err, tol, s.theta);
  }
  return c;
}
}  // namespace

TEST_CASE("HOSM estimator: a synthetic channel with persistent excitation converges within 1 % and stays") {
  const Synthetic sys;
  double var_imp = 0.0, var_exp = 0.0;
  const auto imp = run_synthetic<HosmStep::implicit>(sys, 20.0, 0.01, 1e-3, &var_imp);
  const auto exp = run_synthetic<HosmStep::explicit_euler>(sys, 20.0, 0.01, 1e-3, &var_exp);
  const auto exp_fine = run_synthetic<HosmStep::explicit_euler>(sys, 20.0, 0.01, 1e-4);
  MESSAGE("implicit, h = 1 ms: within 1 % from t = " << imp.settled_at << " s; final " << imp.final_theta.transpose()
                                                    << "; Ds_hat variation over the last 5 s " << var_imp);
  MESSAGE("explicit, h = 1 ms: final " << exp.final_theta.transpose() << "; Ds_hat variation over the last 5 s "
                                       << var_exp);
  MESSAGE("explicit, h = 0.1 ms: within 1 % from t = " << exp_fine.settled_at << " s; final "
                                                      << exp_fine.final_theta.transpose());
  CHECK(imp.settled_at < 10.0);       // finite-time convergence, then within 1 % to t = 20 s
  CHECK(exp_fine.settled_at < 10.0);  // forward Euler gets there too, at a 10x faster rate
  // At 1 ms forward Euler leaves an O(h) bias on the weakly excited Ds (the drift is held over
  // the tick) and its sgn term makes the estimate chatter: more total variation than the
  // implicit step, whose estimate is on the sliding surface and moves only with the data.
  CHECK(std::abs(exp.final_theta(1) / sys.theta(1) - 1) > std::abs(imp.final_theta(1) / sys.theta(1) - 1));
  CHECK(var_exp > 2.0 * var_imp);
}

TEST_CASE("HOSM estimator: without excitation the estimates do not move or diverge") {
  const HosmEstimator est{};
  for (const bool implicit : {true, false}) {
    HosmEstimator::State s;
    // G = 0: nothing to learn; the channel is w' = f only, here with a constant offset in w.
    for (int k = 0; k < 20000; ++k) {
      const double t = k * h;
      const double w = 0.2 + 0.5 * std::sin(3 * t) / 3.0;  // w' = f = 0.5 cos 3t
      if (implicit)
        est.step<HosmStep::implicit>(s, w, Eigen::Vector2d::Zero(), 0.5 * std::cos(3 * t), h);
      else
        est.step<HosmStep::explicit_euler>(s, w, Eigen::Vector2d::Zero(), 0.5 * std::cos(3 * t), h);
      REQUIRE(s.theta.allFinite());
    }
    CHECK(s.theta.norm() == 0.0);  // G = 0 moves theta by exactly nothing
    CHECK(std::abs(s.e) < 1e-3);
  }
  // Weak excitation that vanishes (G -> 0 as exp(-t)): theta stays bounded.
  for (const bool implicit : {true, false}) {
    HosmEstimator::State s;
    double wmeas = 0.0;
    const Eigen::Vector2d theta(1000.0, 8.0);
    for (int k = 0; k < 20000; ++k) {
      const double t = k * h;
      const Eigen::Vector2d G = std::exp(-t) * Eigen::Vector2d(-0.01 * std::sin(5 * t), -0.05 * std::cos(5 * t));
      if (implicit)
        est.step<HosmStep::implicit>(s, wmeas, G, 0.0, h);
      else
        est.step<HosmStep::explicit_euler>(s, wmeas, G, 0.0, h);
      wmeas += h * G.dot(theta);
      REQUIRE(s.theta.allFinite());
      REQUIRE(s.theta.norm() < 2.0 * theta.norm());
    }
  }
}

TEST_CASE("HOSM estimator: no NaN from sgn and fractional powers at e = 0") {
  const HosmEstimator est{};
  CHECK(HosmEstimator::phi(0.0) == 0.0);
  CHECK(HosmEstimator::alpha(0.0, 0.0) == 0.0);
  CHECK(HosmEstimator::sqrt_sgn(-0.0) == 0.0);
  for (const bool implicit : {true, false}) {
    HosmEstimator::State s;
    // A channel that stays exactly on e = 0: w constant, G != 0 but theta_hat = theta = 0.
    for (int k = 0; k < 1000; ++k) {
      const Eigen::Vector2d G(0.01 * std::sin(k * 0.01), 0.2);
      if (implicit)
        est.step<HosmStep::implicit>(s, 0.7, G, 0.0, h);
      else
        est.step<HosmStep::explicit_euler>(s, 0.7, G, 0.0, h);
      REQUIRE(std::isfinite(s.x));
      REQUIRE(s.theta.allFinite());
      CHECK(s.e == 0.0);
    }
    CHECK(s.theta.norm() == 0.0);
  }
  // Implicit: a residual inside the set-valued band [-h^2 g/2, h^2 g/2] gives e = 0 exactly and
  // a Sgn selection in [-1, 1]; just outside it, e has the residual's sign and is small.
  {
    HosmEstimator::State s = est.initial(0.0, Eigen::Vector2d(0.0, 1.0), 0.0);  // g = k3
    const double beta = 0.5 * h * h * est.gains.k3;
    HosmEstimator::State in = s;
    est.step<HosmStep::implicit>(in, -0.5 * beta, Eigen::Vector2d(0.0, 1.0), 0.0, h);  // r = +beta/2
    CHECK(in.e == 0.0);
    CHECK(in.x == doctest::Approx(-0.5 * beta));
    // theta moved by -h (sigma/2) k3 G with sigma = r/beta = 1/2.
    CHECK(in.theta(1) == doctest::Approx(-h * 0.25 * est.gains.k3).epsilon(1e-12));
    HosmEstimator::State out = s;
    est.step<HosmStep::implicit>(out, -2.0 * beta, Eigen::Vector2d(0.0, 1.0), 0.0, h);  // r = 2 beta
    CHECK(out.e > 0.0);
    CHECK(out.e < 2.0 * beta);
    // The closed form solves the inclusion: e + h k1 phi(e) + h^2 g alpha(e) = r.
    const double g = est.gains.k3;
    const double lhs = out.e + h * est.gains.k1 * HosmEstimator::phi(out.e) +
                       h * h * g * HosmEstimator::alpha(out.e, 1.0);
    CHECK(lhs == doctest::Approx(2.0 * beta).epsilon(1e-12));
  }
}

// ---------------------------------------------------------------- on the robot
namespace {
using Robot = robots::SpringyDip<double>;

// The observer on the pinned-foot robot's samples (hosm_robot_trajectory.hpp), updated
// every h.
template <RegressorModel Model, HosmStep Step>
Convergence run_robot(double t_end, double tol, double& max_abs_e) {
  const Robot nominal{robots::presets::hosm()};  // the observer's model: its K, D are unused
  const laws::HosmObserver<Step, Model> obs{nominal};
  auto st = obs.initial_state();
  Convergence c;
  max_abs_e = 0.0;
  for (const laws_test::HosmSample& x : laws_test::hosm_robot_trajectory(t_end, h)) {
    const double t = x.t;
    bus<double, sig::q<3>, sig::dq<3>, sig::tau3, sig::foot_force> b{};
    get<sig::q<3>>(b) = x.q;
    get<sig::dq<3>>(b) = x.dq;
    get<sig::tau3>(b) = x.tau3;
    get<sig::foot_force>(b) = x.foot_force;
    obs.update(st, b, t, h);
    const Eigen::Vector2d th = st.est.theta;
    const double err = std::max(std::abs(th(0) / 1000.0 - 1), std::abs(th(1) / 8.0 - 1));
    max_abs_e = std::max(max_abs_e, std::abs(st.est.e));
    c.observe(t, err, tol, th);
  }
  return c;
}
}  // namespace

TEST_CASE_TEMPLATE_DEFINE("HosmObserver on the robot: Ks, Ds of the failed spring within 1 % in finite time", T,
                          robot_convergence) {
  double max_e = 0.0;
  const auto c = run_robot<T::model, T::step>(15.0, 0.01, max_e);
  MESSAGE(std::string(T::model == RegressorModel::floating ? "floating" : "pinned") << ", "
                   << std::string(T::step == HosmStep::implicit ? "implicit" : "explicit") << ": within 1 % from "
                   << c.settled_at << " s, worst after " << c.worst_after << ", max |e| " << max_e << ", final " << c.final_theta.transpose());
  CHECK(c.settled_at < 12.0);
}
template <RegressorModel M, HosmStep S>
struct Case {
  static constexpr RegressorModel model = M;
  static constexpr HosmStep step = S;
};
TEST_CASE_TEMPLATE_INVOKE(robot_convergence, Case<RegressorModel::floating, HosmStep::implicit>,
                          Case<RegressorModel::pinned, HosmStep::implicit>);

TEST_CASE("HosmObserver: non-finite inputs hold the estimates and raise a fault") {
  const Robot nominal{robots::presets::hosm()};
  const laws::HosmObserver<> obs{nominal};
  auto st = obs.initial_state();
  bus<double, sig::q<3>, sig::dq<3>, sig::tau3, sig::foot_force, sig::spring_hat, sig::hosm_error, sig::hosm_status>
      b{};
  get<sig::q<3>>(b) = Eigen::Vector3d(0.4, -0.02, -0.4);
  get<sig::dq<3>>(b) = Eigen::Vector3d(0.1, 0.2, -0.1);
  get<sig::foot_force>(b) = Eigen::Vector2d(0.0, 25.0);
  obs.update(st, b, 0.0, h);
  obs.update(st, b, h, h);
  const auto before = st.est.theta;
  get<sig::tau3>(b) = std::numeric_limits<double>::quiet_NaN();
  obs.update(st, b, 2 * h, h);
  CHECK(st.est.theta == before);
  obs.output(st, b, b, 2 * h);
  CHECK(get<sig::hosm_status>(b) == Fault::nonfinite_input);
  CHECK(get<sig::spring_hat>(b).allFinite());
  CHECK_THROWS_WITH_AS(laws::HosmObserver<>(nominal, laws::HosmGains{-1.0}), "k1 = -1, should be finite and > 0",
                       std::invalid_argument);
}
