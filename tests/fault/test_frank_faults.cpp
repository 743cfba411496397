// Sensor faults in FRANK's controllers, with the hopping one (leg-length reference | hip PFL |
// HOPFL | Raibert touchdown | flight law | current limit, as frank-hopping composes it) and the
// step-length one (step planner | planned hip PFL | HOPFL | flight law | current limit, as
// frank-step-length composes it),
// with FE_INVALID, FE_DIVBYZERO and FE_OVERFLOW trapped. The sensor values of one tick in
// stance and of one in flight are taken from a run of the closed loop; each bad value (NaN,
// +Inf, -Inf, 1e300, -1e300, a denormal) is put in each input the controller reads (every
// component of q and q', the mode clock and the mode flag), and:
//   - the fault is reported by status in the same tick (nonfinite_input or
//     implausible_input), except a denormal, which is a valid (tiny) number;
//   - both currents are finite and within the drives' limit; the safe value of the law that
//     read the bad value is the one its header documents (0 for HOPFL, the hip PFL and the
//     flight law; both currents 0 for a bad mode flag; the rest-length reference for a bad
//     mode clock);
//   - the controller is stateless, so the next clean tick is bit-identical to a controller
//     that never saw the fault.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <monopod/controller.hpp>
#include <scenarios/frank_hopping/simulation.hpp>
#include <scenarios/frank_step_length/simulation.hpp>

#include "fp_traps.hpp"

using namespace monopod;
namespace fh = scenarios::frank_hopping_detail;
using fh::F;
using fh::Vec6;
using FPlant = fh::Plant;

namespace {
struct Sensors {
  Vec6 q, v;
  Eigen::Vector2d clock;
  double stance;
};

const scenarios::FrankHoppingParams opts;
laws::RaibertParams raibert() {
  laws::RaibertParams rp;
  rp.K = opts.K_raibert;
  return rp;
}
struct Hopping {
  static auto make() { return Controller{fh::controller(opts, raibert()), opts.tick}; }
};
struct StepLength {
  static auto make() {
    const scenarios::FrankStepLengthParams o;
    return Controller{scenarios::frank_step_detail::controller(o), o.tick};
  }
};

// A stance tick and a flight tick of a hop from the drop (the closed loop of the scenario).
std::vector<Sensors> sample_ticks() {
  const F robot{opts.robot};
  const FPlant plant{robot};
  integrators::AdaptiveOptions io;
  io.rtol = opts.rtol;
  io.atol = opts.atol;
  sim::ClosedLoop loop{plant, fh::controller(opts, raibert()), integrators::DormandPrince54<FPlant::state_size>{io},
                       {opts.tick, sim::ControllerEvaluation::continuous, 1}};
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(F::iy) = opts.drop_height;
  q(F::iL) = opts.robot.l0;
  loop.reset(0.0, FPlant::pack(q, v), robots::frank_flight);
  std::vector<Sensors> picked;
  bool have_stance = false, have_flight = false;
  for (int k = 0; k < 2000 && !(have_stance && have_flight); ++k) {
    REQUIRE(!any(loop.step()));
    const auto& b = loop.bus();
    const Sensors s{get<sig::q<6>>(b), get<sig::dq<6>>(b), get<sig::mode_clock>(b), get<sig::stance>(b)};
    const bool stance = s.stance != 0.0;
    if (stance && !have_stance && s.clock(0) > 0.02) {
      picked.push_back(s);
      have_stance = true;
    } else if (!stance && !have_flight && s.v(F::iy) > 0.1) {  // rising, after a take-off
      picked.push_back(s);
      have_flight = true;
    }
  }
  REQUIRE(picked.size() == 2);
  return picked;
}

template <class Ctrl>
void sense(Ctrl& c, const Sensors& s) {
  c.template input<sig::q<6>>() = s.q;
  c.template input<sig::dq<6>>() = s.v;
  c.template input<sig::mode_clock>() = s.clock;
  c.template input<sig::stance>() = s.stance;
}
struct Outputs {
  double u_leg, u_hip, theta_td;
  Eigen::Matrix<double, 5, 1> ref;
  bool operator==(const Outputs&) const = default;
};
template <class Ctrl>
Outputs outputs(const Ctrl& c) {
  return {c.template output<sig::u_leg>(), c.template output<sig::u_hip>(), c.template output<sig::theta_td>(), c.template output<sig::leg_ref>()};
}
const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300, -1e300,
                             std::numeric_limits<double>::denorm_min()};
constexpr int n_inputs = 6 + 6 + 2 + 1;  // q, q', mode clock, mode flag
void inject(Sensors& s, int input, double bad) {
  if (input < 6) s.q(input) = bad;
  else if (input < 12) s.v(input - 6) = bad;
  else if (input < 14) s.clock(input - 12) = bad;
  else s.stance = bad;
}
}  // namespace

TEST_CASE_TEMPLATE("frank controllers: a bad sensor value is reported the same tick, the currents stay safe, the next tick is clean",
                   Setup, Hopping, StepLength) {
  const auto ticks = sample_ticks();
  const double umax = opts.robot.umax;
  for (const Sensors& clean : ticks) {
    const bool stance = clean.stance != 0.0;
    auto reference = Setup::make();
    reference.initialize(0.0);
    sense(reference, clean);
    REQUIRE(reference.tick() == Fault::none);
    const Outputs want = outputs(reference);
    for (const double bad : bad_values) {
      for (int input = 0; input < n_inputs; ++input) {
        CAPTURE(stance);
        CAPTURE(bad);
        CAPTURE(input);
        const fault_test::Traps traps;
        auto c = Setup::make();
        c.initialize(0.0);
        Sensors s = clean;
        inject(s, input, bad);
        sense(c, s);
        const Fault f = c.tick();
        const Outputs o = outputs(c);
        CHECK(std::isfinite(o.u_leg));
        CHECK(std::isfinite(o.u_hip));
        CHECK(std::abs(o.u_leg) <= umax);
        CHECK(std::abs(o.u_hip) <= umax);
        CHECK(std::isfinite(o.theta_td));
        CHECK(o.ref.allFinite());
        if (std::fpclassify(bad) == FP_SUBNORMAL) {
          if (input != 14) CHECK(f == Fault::none);  // a valid tiny number (a mode flag of 4.9e-324 is stance)
        } else {
          CHECK((any(f & Fault::nonfinite_input) || any(f & Fault::implausible_input)));
          const bool reads_state = input < 12;
          if (input == 14) {
            CHECK(o.u_leg == 0.0);  // a bad mode flag: both drives off
            CHECK(o.u_hip == 0.0);
          } else if (reads_state) {
            CHECK(o.u_leg == 0.0);  // HOPFL in stance, the flight law in flight: safe 0
            CHECK(o.u_hip == 0.0);  // the hip PFL in stance, the flight law in flight
          } else if (stance) {
            CHECK(o.ref(0) == opts.robot.l0);  // a bad clock: the rest-length reference
          }
        }
        sense(c, clean);
        CHECK(c.tick() == Fault::none);
        CHECK(outputs(c) == want);  // the fault leaves nothing behind
      }
    }
  }
}

TEST_CASE("frank controller: an absurdly long stance clock and a leg length that unhinges the hip law are flagged, not computed") {
  const auto ticks = sample_ticks();
  const fault_test::Traps traps;
  auto c = Hopping::make();
  c.initialize(0.0);
  Sensors s = ticks[0];  // stance
  s.clock(0) = 1e5;      // e^(sigma tau) would overflow
  sense(c, s);
  CHECK(any(c.tick() & Fault::implausible_input));
  CHECK(c.output<sig::leg_ref>()(0) == opts.robot.l0);
  // The hip PFL divides by Omega_theta(L), zero at L = -(mB l1^2 + JB)/(mB l1) < 0.
  const auto& r = opts.robot;
  s = ticks[0];
  s.q(F::iL) = -(r.mB * r.l1 * r.l1 + r.JB) / (r.mB * r.l1);
  sense(c, s);
  const Fault f = c.tick();
  CHECK(any(f & Fault::singular_configuration));
  CHECK(std::isfinite(c.output<sig::u_hip>()));
  CHECK(std::isfinite(c.output<sig::u_leg>()));
}
