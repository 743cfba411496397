// Sensor faults and divergence of the HOSM observer (laws/hosm/observer.hpp), with
// FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped, on the pinned-foot robot's samples
// (tests/laws/hosm_robot_trajectory.hpp: the failed spring, K = 1000, D = 8).
//   - Each bad value (NaN, +Inf, -Inf, 1e300, -1e300, a denormal) in each input (q, q',
//     tau3, the foot force) at one update, after the estimates have converged: the fault is
//     reported in the same update, the estimates are held (bit-identical to the update
//     before) and finite. The observer has state, so after the fault clears it cannot be
//     bit-identical to a run that never saw it (it missed one update); it converges back:
//     the estimates at the end are within 1 % of the true spring, as the clean run's are.
//   - After a reset (initial_state()) it runs bit-identically to a new observer.
//   - Divergence: the explicit step at gains it cannot integrate (k2, k3 x 1e4): the guard
//     reports observer_divergence, every estimate passed on stays finite and inside the
//     plausible box, nothing traps.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <monopod/bus.hpp>
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "fp_traps.hpp"
#include "laws/hosm_robot_trajectory.hpp"

using namespace monopod;

namespace {
constexpr double h = 1e-3;
constexpr double t_end = 15.0;
using Bus = bus<double, sig::q<3>, sig::dq<3>, sig::tau3, sig::foot_force, sig::spring_hat, sig::hosm_error,
                sig::hosm_status>;
const robots::SpringyDip<double> nominal{robots::presets::hosm()};
const std::vector<laws_test::HosmSample>& samples() {
  static const auto s = laws_test::hosm_robot_trajectory(t_end, h);
  return s;
}
void load(Bus& b, const laws_test::HosmSample& x) {
  get<sig::q<3>>(b) = x.q;
  get<sig::dq<3>>(b) = x.dq;
  get<sig::tau3>(b) = x.tau3;
  get<sig::foot_force>(b) = x.foot_force;
}
constexpr int n_inputs = 3 + 3 + 1 + 2;
void inject(Bus& b, int input, double bad) {
  if (input < 3) get<sig::q<3>>(b)(input) = bad;
  else if (input < 6) get<sig::dq<3>>(b)(input - 3) = bad;
  else if (input == 6) get<sig::tau3>(b) = bad;
  else get<sig::foot_force>(b)(input - 7) = bad;
}
double relative_error(const Eigen::Vector2d& th) {
  return std::max(std::abs(th(0) / 1000.0 - 1), std::abs(th(1) / 8.0 - 1));
}
const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300, -1e300,
                             std::numeric_limits<double>::denorm_min()};
}  // namespace

TEST_CASE("HOSM observer: a bad sensor value is reported the same update, the estimates are held, and they converge back") {
  const laws::HosmObserver<> obs{nominal};
  const auto& xs = samples();
  const std::size_t k_fault = 13000;  // 13 s: the clean run has converged (within 1 % by 12 s)
  // The clean run.
  std::vector<Eigen::Vector2d> clean;
  {
    auto st = obs.initial_state();
    Bus b{};
    for (const auto& x : xs) {
      load(b, x);
      obs.update(st, b, x.t, h);
      REQUIRE(st.fault == Fault::none);
      clean.push_back(st.est.theta);
    }
  }
  REQUIRE(relative_error(clean.back()) < 0.01);
  double worst_end = 0.0;
  for (const double bad : bad_values) {
    for (int input = 0; input < n_inputs; ++input) {
      CAPTURE(bad);
      CAPTURE(input);
      const fault_test::Traps traps;
      auto st = obs.initial_state();
      Bus b{};
      for (std::size_t k = 0; k < k_fault; ++k) {
        load(b, xs[k]);
        obs.update(st, b, xs[k].t, h);
      }
      const Eigen::Vector2d before = st.est.theta;
      load(b, xs[k_fault]);
      inject(b, input, bad);
      obs.update(st, b, xs[k_fault].t, h);
      obs.output(st, b, b, xs[k_fault].t);
      CHECK(get<sig::spring_hat>(b).allFinite());
      if (std::fpclassify(bad) == FP_SUBNORMAL) {
        CHECK(get<sig::hosm_status>(b) == Fault::none);  // a valid tiny number
      } else {
        CHECK((get<sig::hosm_status>(b) == Fault::nonfinite_input || get<sig::hosm_status>(b) == Fault::implausible_input));
        CHECK(st.est.theta == before);  // held, bit for bit
      }
      for (std::size_t k = k_fault + 1; k < xs.size(); ++k) {
        load(b, xs[k]);
        obs.update(st, b, xs[k].t, h);
        REQUIRE(st.est.theta.allFinite());
      }
      CHECK(st.fault == Fault::none);
      CHECK(relative_error(st.est.theta) < 0.01);
      worst_end = std::max(worst_end, (st.est.theta - clean.back()).cwiseQuotient(clean.back()).cwiseAbs().maxCoeff());
      // Reset: bit-identical to a new observer.
      st = obs.initial_state();
      bool identical = true;
      for (std::size_t k = 0; k < 2000; ++k) {
        load(b, xs[k]);
        obs.update(st, b, xs[k].t, h);
        identical = identical && st.est.theta == clean[k];
      }
      CHECK(identical);
    }
  }
  MESSAGE("largest relative difference from the clean run 2 s after the fault: " << worst_end);
}

TEST_CASE("HOSM observer: a diverging explicit step is refused, the estimates passed on stay finite and plausible") {
  laws::HosmGains g;
  g.k2 *= 1e4;
  g.k3 *= 1e4;
  const laws::HosmObserver<laws::HosmStep::explicit_euler> obs{nominal, g};
  const fault_test::Traps traps;
  auto st = obs.initial_state();
  Bus b{};
  int diverged = 0;
  bool finite_and_plausible = true;
  for (const auto& x : samples()) {
    load(b, x);
    obs.update(st, b, x.t, h);
    obs.output(st, b, b, x.t);
    if (any(get<sig::hosm_status>(b) & Fault::observer_divergence)) ++diverged;
    const Eigen::Vector2d th = get<sig::spring_hat>(b);
    finite_and_plausible = finite_and_plausible && th.allFinite() && g.plausible(th) &&
                           std::isfinite(get<sig::hosm_error>(b));
  }
  MESSAGE("updates refused as divergent: " << diverged << " of " << samples().size());
  CHECK(diverged > 0);
  CHECK(finite_and_plausible);
  // The same data at the paper's gains: no divergence reported.
  const laws::HosmObserver<laws::HosmStep::explicit_euler> paper{nominal};
  auto sp = paper.initial_state();
  int paper_diverged = 0;
  for (const auto& x : samples()) {
    load(b, x);
    paper.update(sp, b, x.t, h);
    if (sp.fault == Fault::observer_divergence) ++paper_diverged;
  }
  CHECK(paper_diverged == 0);
}

TEST_CASE("HOSM observer: the plausible box is validated") {
  laws::HosmGains g;
  g.Ks_max = 0.0;
  CHECK_THROWS_WITH_AS(laws::HosmObserver<>(nominal, g), "Ks_max = 0, should be finite and > 0", std::invalid_argument);
  g = {};
  g.theta0 = Eigen::Vector2d(2e6, 0.0);
  CHECK_THROWS_AS(laws::HosmObserver<>(nominal, g), std::invalid_argument);
}
