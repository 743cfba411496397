// Sensor faults in the hot loop of the ICRA balance controller (Command | PreviewFilter |
// ZeroInsertion | BalanceLaw | TorqueMap as one sampled Controller), with FE_INVALID,
// FE_DIVBYZERO and FE_OVERFLOW trapped. Each bad value (NaN, +Inf, -Inf, 1e300, -1e300,
// a denormal) is put in each sensor input (every component of q and dq) at one tick of a
// balanced run, and:
//   - the fault is reported by status in the same tick (nonfinite_input or
//     implausible_input), except a denormal, which is a valid (tiny) number;
//   - every output is finite, and the torque is the documented safe value 0;
//   - after the fault clears, every output is bit-identical to a run that never saw the
//     fault (the sensors do not enter the controller's state);
//   - after initialize(), a controller that saw the fault runs bit-identically to a new one.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <monopod/laws/balance/icra_balance.hpp>
#include <monopod/controller.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

#include "fp_traps.hpp"

using namespace monopod;

namespace {
constexpr double tick = 1e-3;
const robots::SpringyDip<double> robot{robots::presets::icra2021()};

auto make_controller() {
  laws::Schedule<double, 16> plan{0.05, 0.0};
  plan.ramp(0.5, 0.2).hold(0.3);
  return Controller{laws::icra_balance<256>(robot, plan, tick), tick};
}
using Ctrl = decltype(make_controller());

// Sensors of a robot near balance, moving a little: a deterministic function of the tick.
void sense(Ctrl& c, long k) {
  const auto bp = robots::balance_point(robot, 0.0, robots::Angle::relative);
  const double s = std::sin(0.01 * static_cast<double>(k));
  c.input<sig::q<3>>() = bp.q + Eigen::Vector3d(0.01 * s, 0.001 * s, 0.02 * s);
  c.input<sig::dq<3>>() = Eigen::Vector3d(0.1 * s, 0.01 * s, -0.2 * s);
}

struct Outputs {
  double tau3, Lddd, qa, u;
  Eigen::Vector3d L;
  bool operator==(const Outputs&) const = default;  // bit-identical (NaN never equal)
};
Outputs outputs(const Ctrl& c) {
  return {c.output<sig::tau3>(), c.output<sig::Lddd>(), c.output<sig::qa>(), c.output<sig::u>(), c.output<sig::L>()};
}
bool all_finite(const Outputs& o) {
  return std::isfinite(o.tau3) && std::isfinite(o.Lddd) && std::isfinite(o.qa) && std::isfinite(o.u) &&
         o.L.allFinite();
}

const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300, -1e300,
                             std::numeric_limits<double>::denorm_min()};
std::string describe(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
}  // namespace

TEST_CASE("a bad sensor value is reported the same tick, the output stays safe, and the run returns bit-identically") {
  constexpr long warmup = 200, after = 50;
  Ctrl clean = make_controller();
  clean.initialize(0.0);
  std::vector<Outputs> reference;
  for (long k = 0; k < warmup + 1 + after; ++k) {
    sense(clean, k);
    REQUIRE(clean.tick() == Fault::none);
    reference.push_back(outputs(clean));
  }

  for (const double bad : bad_values) {
    for (int input = 0; input < 6; ++input) {
      CAPTURE(describe(bad));
      CAPTURE(input);
      const fault_test::Traps traps;
      Ctrl c = make_controller();
      c.initialize(0.0);
      for (long k = 0; k < warmup; ++k) {
        sense(c, k);
        c.tick();
      }
      sense(c, warmup);
      if (input < 3) c.input<sig::q<3>>()(input) = bad;
      else c.input<sig::dq<3>>()(input - 3) = bad;
      const Fault f = c.tick();
      const Outputs o = outputs(c);
      CHECK(all_finite(o));
      if (std::fpclassify(bad) == FP_SUBNORMAL) {
        CHECK(f == Fault::none);  // a valid, tiny number
      } else {
        CHECK((any(f & Fault::nonfinite_input) || any(f & Fault::implausible_input)));
        CHECK(o.tau3 == 0.0);  // the documented safe torque
      }
      // The fault clears: from the next tick on, exactly the clean run.
      bool identical = true;
      for (long k = warmup + 1; k < warmup + 1 + after; ++k) {
        sense(c, k);
        c.tick();
        identical = identical && outputs(c) == reference[static_cast<std::size_t>(k)];
      }
      CHECK(identical);
      // After initialize(), bit-identical to a controller that never saw the fault.
      c.initialize(0.0);
      bool identical_after_reset = true;
      for (long k = 0; k < warmup + 1 + after; ++k) {
        sense(c, k);
        c.tick();
        identical_after_reset = identical_after_reset && outputs(c) == reference[static_cast<std::size_t>(k)];
      }
      CHECK(identical_after_reset);
    }
  }
}

TEST_CASE("the traps are on inside a Traps scope") {
  const fault_test::Traps traps;
  CHECK((fegetexcept() & fault_test::Traps::kinds) == fault_test::Traps::kinds);
}

TEST_CASE("singular and unbalanceable configurations: status singular, finite output, no trap") {
  // Every pose of a grid over the whole circle for q1 and q3 (the leg and the torso lying
  // flat, upside down, folded: D -> 0, Y1 -> 0, Tc^2 < 0) and three spring lengths, with
  // rates: the law must flag what it cannot use and never compute a NaN or an Inf.
  const fault_test::Traps traps;
  Ctrl c = make_controller();
  c.initialize(0.0);
  constexpr int n = 40;
  int singular = 0, evaluated = 0;
  bool finite = true;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      for (const double q2 : {-0.1, 0.0, 0.05}) {
        const double q1 = -M_PI + 2 * M_PI * i / n, q3 = -M_PI + 2 * M_PI * j / n;
        c.input<sig::q<3>>() = Eigen::Vector3d(q1, q2, q3);
        c.input<sig::dq<3>>() = Eigen::Vector3d(0.3, -0.05, 0.7);
        const Fault f = c.tick();
        ++evaluated;
        if (any(f & Fault::singular_configuration)) ++singular;
        finite = finite && all_finite(outputs(c));
        if (!all_finite(outputs(c))) {
          CAPTURE(q1);
          CAPTURE(q2);
          CAPTURE(q3);
          FAIL_CHECK("non-finite output");
        }
      }
    }
  }
  MESSAGE(singular << " of " << evaluated << " poses flagged singular");
  CHECK(finite);
  CHECK(singular > 0);          // the grid does reach configurations the law cannot use
  CHECK(singular < evaluated);  // and ones it can
}
