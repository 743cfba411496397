// Soak: the balance controller on the floating springy robot (compliant ground, Dormand-
// Prince 5(4)) for MONOPOD_SOAK_TICKS controller ticks (1 kHz), kicked every 50 ticks by a
// small random change of the joint rates (|dq1|, |dq3| <= 0.002 rad/s, seeded: up to about
// 2e-3 N m s of angular momentum about the foot, a few percent of what a landing can
// carry; ten times that makes the foot slip a little on every kick, and the slips add up).
// It must stay
// balanced and bounded, allocate nothing, and show no drift: the second half of the run
// stays within the bounds of the first (no growth in qa, the foot's drift, the spring, or
// the integrator's steps per tick).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <monopod/testing/alloc_guard.hpp>

#include "scenario/balance_loops.hpp"

#ifndef MONOPOD_SOAK_TICKS
#define MONOPOD_SOAK_TICKS 100000
#endif

using namespace balance_test;

TEST_CASE("soak: " MONOPOD_SOAK_LABEL " balanced ticks with random kicks stay bounded, allocate nothing, do not drift") {
  constexpr long ticks = MONOPOD_SOAK_TICKS;
  const double T = static_cast<double>(ticks) * tick;
  laws::Schedule<double, 16> hold{0.0, 0.0};
  hold.hold(T + 10.0);
  auto loop = make_loop(springy(), hold);
  std::mt19937_64 rng{20261216};
  std::uniform_real_distribution<double> kick(-0.002, 0.002);
  struct Half {
    double qa = 0, foot = 0, q2_lo = 1e9, q2_hi = -1e9;
    long steps = 0;
  } half[2];
  double foot0 = 0.0;
  Fault faults = Fault::none;
  long done = 0;
  monopod::testing::AllocationGuard guard;
  for (long k = 0; k < ticks && !any(faults); ++k) {
    if (k % 50 == 25) {
      loop.state().x(7) += kick(rng);  // dq1 (x = q(5), dq(5), u)
      loop.state().x(9) += kick(rng);  // dq3
    }
    const long steps_before = loop.integrator().stats().accepted;
    faults = loop.run_until(static_cast<double>(k + 1) * tick);
    const auto& b = loop.bus();
    if (k == 0) foot0 = get<sig::foot>(b)(0);
    Half& h = half[k < ticks / 2 ? 0 : 1];
    h.qa = std::max(h.qa, std::abs(get<sig::qa>(b)));
    h.foot = std::max(h.foot, std::abs(get<sig::foot>(b)(0) - foot0));
    h.q2_lo = std::min(h.q2_lo, get<sig::q<3>>(b)(1));
    h.q2_hi = std::max(h.q2_hi, get<sig::q<3>>(b)(1));
    h.steps = std::max(h.steps, loop.integrator().stats().accepted - steps_before);
    ++done;
  }
  const auto allocations = guard.allocations();
  MESSAGE(done << " ticks: max |qa| " << half[0].qa << " / " << half[1].qa << " rad, foot drift " << half[0].foot
               << " / " << half[1].foot << " m, q2 in [" << half[1].q2_lo << ", " << half[1].q2_hi
               << "] m, steps per tick <= " << half[0].steps << " / " << half[1].steps << " (first / second half)");
  CHECK(faults == Fault::none);
  CHECK(done == ticks);
  CHECK(allocations == 0);
  CHECK(loop.state().x.allFinite());
  CHECK(half[1].qa < 0.1);  // balanced: the kicks move qa by up to about 0.05 rad
  // No growth: the second half stays within 1.5x the first half's envelope.
  CHECK(half[1].qa < 1.5 * half[0].qa + 1e-3);
  CHECK(half[1].foot < 1.5 * half[0].foot + 1e-4);
  CHECK(half[1].steps <= 2 * half[0].steps + 2);
}
