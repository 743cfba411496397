// Event location on the last step's Hermite interpolant: free fall from h0 with upward
// velocity v0 (apex and ground contact against closed forms), direction filtering, and a
// non-polynomial solution where the interpolant's O(h^4) error shows.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/trapezoidal.hpp>

namespace mi = monopod::integrators;

namespace {

using Vec2 = Eigen::Vector2d;
constexpr double g = 9.81, h0 = 1.2, v0 = 3.0;

// state (y, dy)
struct FreeFall {
  void operator()(double, const Vec2& x, Vec2& dx) const {
    dx[0] = x[1];
    dx[1] = -g;
  }
};

struct Found {
  mi::EventHit<2, double> apex{}, ground{};
};

// Integrates until the ground event, locating the apex on the way.
template <class Stepper>
Found fall(Stepper& s) {
  FreeFall f;
  double t = 0.0;
  Vec2 x(h0, v0);
  Found out;
  const auto height = [](double, const Vec2& x) { return x[0]; };
  const auto velocity = [](double, const Vec2& x) { return x[1]; };
  for (int i = 0; i < 100000 && !out.ground.found; ++i) {
    REQUIRE(s.step(f, t, x, 10.0) == mi::StepStatus::ok);
    const auto& r = s.last_step();
    // Rising events must not be reported for a falling quantity.
    CHECK_FALSE(mi::locate_event(r, height, mi::Direction::rising).found);
    if (!out.apex.found) out.apex = mi::locate_event(r, velocity, mi::Direction::falling);
    out.ground = mi::locate_event(r, height, mi::Direction::either);
  }
  return out;
}

}  // namespace

TEST_CASE_TEMPLATE("free fall: apex and ground-contact time and state match closed forms",
                   Stepper, mi::DormandPrince54<2>, mi::BogackiShampine32<2>,
                   mi::ImplicitTrapezoidal<2>) {
  mi::AdaptiveOptions o;
  o.h_max = 0.05;
  Stepper s{o};
  const Found e = fall(s);
  REQUIRE(e.apex.found);
  REQUIRE(e.ground.found);
  const double t_apex = v0 / g, y_apex = h0 + v0 * v0 / (2 * g);
  const double t_ground = (v0 + std::sqrt(v0 * v0 + 2 * g * h0)) / g;
  const double v_ground = -std::sqrt(v0 * v0 + 2 * g * h0);
  MESSAGE("apex t err " << e.apex.t - t_apex << " (" << e.apex.iterations << " its), y err "
                        << e.apex.x[0] - y_apex << "; ground t err " << e.ground.t - t_ground
                        << " (" << e.ground.iterations << " its), v err "
                        << e.ground.x[1] - v_ground);
  // Free flight is quadratic in t: every stepper here and the cubic interpolant are exact,
  // so only rounding and the root-finder tolerance remain.
  CHECK(std::abs(e.apex.t - t_apex) < 1e-11);
  CHECK(std::abs(e.apex.x[0] - y_apex) < 1e-11);
  CHECK(std::abs(e.apex.x[1]) < 1e-10);
  CHECK(std::abs(e.ground.t - t_ground) < 1e-11);
  CHECK(std::abs(e.ground.x[0]) < 1e-11);
  CHECK(std::abs(e.ground.x[1] - v_ground) < 1e-10);
  // Post-event side: the returned time is at or just after the root.
  CHECK(e.ground.x[0] <= 0.0);
  CHECK(e.apex.x[1] <= 0.0);
  CHECK(e.apex.iterations <= 64);
}

TEST_CASE("harmonic oscillator: zero crossings at pi/2 (falling) and 3pi/2 (rising)") {
  struct Oscillator {
    void operator()(double, const Vec2& x, Vec2& dx) const {
      dx[0] = x[1];
      dx[1] = -x[0];
    }
  } f;
  mi::AdaptiveOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  o.h_max = 0.2;
  mi::DormandPrince54<2> s{o};
  double t = 0.0;
  Vec2 x(1.0, 0.0);
  const auto position = [](double, const Vec2& x) { return x[0]; };
  mi::EventHit<2, double> falling{}, rising{};
  int max_iterations = 0;
  while (t < 5.0) {
    REQUIRE(s.step(f, t, x, 5.0) == mi::StepStatus::ok);
    const auto fa = mi::locate_event(s.last_step(), position, mi::Direction::falling);
    const auto ri = mi::locate_event(s.last_step(), position, mi::Direction::rising);
    if (fa.found) falling = fa;
    if (ri.found) rising = ri;
    max_iterations = std::max({max_iterations, fa.iterations, ri.iterations});
  }
  REQUIRE(falling.found);
  REQUIRE(rising.found);
  const double pi = std::numbers::pi;
  MESSAGE("falling err " << falling.t - pi / 2 << ", rising err " << rising.t - 3 * pi / 2
                         << ", max Illinois iterations " << max_iterations);
  // Limited by the Hermite interpolant (O(h^4), h <= 0.2) and the rtol 1e-10 solution.
  CHECK(std::abs(falling.t - pi / 2) < 1e-6);
  CHECK(std::abs(rising.t - 3 * pi / 2) < 1e-6);
  CHECK(max_iterations < 20);  // superlinear: far fewer than bisection's ~40
}

TEST_CASE("event bounded by max_iter, and no event without a sign change") {
  mi::StepRecord<2, double> r;
  r.t0 = 0.0;
  r.t1 = 1.0;
  r.x0 = Vec2(1.0, -1.0);
  r.f0 = Vec2(-1.0, 0.0);
  r.x1 = Vec2(0.0, -1.0);
  r.f1 = Vec2(-1.0, 0.0);
  r.valid = true;
  // x(t) = 1 - t along the first component; root of x - 0.3 at t = 0.7.
  const auto g1 = [](double, const Vec2& x) { return x[0] - 0.3; };
  const auto hit = mi::locate_event(r, g1, mi::Direction::falling, 1e-14, 3);
  CHECK(hit.found);
  CHECK(hit.iterations <= 3);
  const auto exact = mi::locate_event(r, g1, mi::Direction::falling);
  CHECK(exact.t == doctest::Approx(0.7).epsilon(1e-12));
  const auto none = mi::locate_event(r, [](double, const Vec2& x) { return x[0] + 1.0; },
                                     mi::Direction::either);
  CHECK_FALSE(none.found);
  CHECK(none.t == 1.0);
  mi::StepRecord<2, double> invalid;
  CHECK_FALSE(mi::locate_event(invalid, g1, mi::Direction::either).found);
}
