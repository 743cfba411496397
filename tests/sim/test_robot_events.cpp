// Event location on the robot: the spring compression reaching 30 mm after a touchdown,
// and the first lift-off of the foot after that, located inside adaptive steps (bounded Illinois
// iterations on the step's Hermite interpolant) and checked against a fine fixed-step
// reference.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/rk4.hpp>

#include "floating_fixtures.hpp"

using namespace floating_fixtures;
using X = SpringyPlant::vector;

namespace {
// Landing straight down at 1.9 m/s in the pose with the CoM over the foot, no torque.
X touchdown() {
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, 0.0, 0.5393, 0.0, 0.0;
  dq << 0.0, -1.9, 0.0, 0.0, 0.0;
  return SpringyPlant::pack(q, dq);
}

// The plant with the hip torque held at zero, as an ODE right-hand side.
struct Passive {
  const SpringyPlant& plant;
  void operator()(double t, const X& x, X& dx) const {
    const bus<double, sig::tau3> zero_torque;
    const port_view<SpringyPlant, const bus<double, sig::tau3>, SpringyPlant::inputs, false> u{zero_torque};
    plant.derivative(t, x, u, dx);
  }
};

// Time at which g crosses zero in the given direction, by RK4 at h with linear
// interpolation between the two samples that bracket it (error O(h^2) at most).
template <class G>
double reference_time(const Passive& f, X x, G g, bool falling, double h, double t_after = 0.0) {
  integrators::Rk4<SpringyPlant::state_size> rk4;
  double t = 0.0;
  double g0 = g(x);
  for (int k = 0; k < 2000000; ++k) {
    const double t0 = t;
    REQUIRE(rk4.step(f, t, x, h) == integrators::StepStatus::ok);
    const double g1 = g(x);
    if (t0 >= t_after && (falling ? (g0 > 0 && g1 <= 0) : (g0 < 0 && g1 >= 0))) return t0 + h * g0 / (g0 - g1);
    g0 = g1;
  }
  return NAN;
}
}  // namespace

TEST_CASE("the spring compression reaching 30 mm and the foot's lift-off are located inside steps") {
  const SpringyPlant plant = make_plant(15.0);
  const Passive f{plant};
  const auto compression = [](const X& x) { return x(3) + 0.03; };  // q2 + 30 mm, falls through 0
  const auto foot_height = [](const X& x) { return x(1); };          // rises through 0 at lift-off

  integrators::AdaptiveOptions opts;
  opts.rtol = 1e-9;
  opts.atol = 1e-12;
  integrators::DormandPrince54<SpringyPlant::state_size> dp{opts};
  X x = touchdown();
  double t = 0.0;
  double t_compressed = NAN, t_lift = NAN;
  int max_iterations = 0;
  for (int k = 0; k < 200000 && t < 0.4 && std::isnan(t_lift); ++k) {
    REQUIRE(dp.step(f, t, x, 0.4) == integrators::StepStatus::ok);
    const auto& rec = dp.last_step();
    if (std::isnan(t_compressed)) {
      const auto hit = integrators::locate_event(
          rec, [&](double, const X& y) { return compression(y); }, integrators::Direction::falling);
      if (hit.found) t_compressed = hit.t, max_iterations = std::max(max_iterations, hit.iterations);
    } else {
      const auto hit = integrators::locate_event(
          rec, [&](double, const X& y) { return foot_height(y); }, integrators::Direction::rising);
      if (hit.found) t_lift = hit.t, max_iterations = std::max(max_iterations, hit.iterations);
    }
  }
  REQUIRE_FALSE(std::isnan(t_compressed));
  REQUIRE_FALSE(std::isnan(t_lift));
  const double ref_c = reference_time(f, touchdown(), compression, true, 2e-6);
  const double ref_l = reference_time(f, touchdown(), foot_height, false, 2e-6, ref_c);
  MESSAGE("30 mm compression at " << t_compressed << " s (reference " << ref_c << "), lift-off at " << t_lift
                                   << " s (reference " << ref_l << "), at most " << max_iterations << " iterations");
  CHECK(t_compressed == doctest::Approx(ref_c).epsilon(1e-6 / ref_c));
  CHECK(t_lift == doctest::Approx(ref_l).epsilon(1e-6 / ref_l));
  CHECK(max_iterations <= 64);
}
