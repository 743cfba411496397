// Event location within the last step: a root t* in [t0, t1] of a scalar event function
// g(t, x(t)), where x(t) is the step's cubic Hermite interpolant
// (StepRecord::interpolate) and g changes sign across the step in the requested direction.
//
// Sign convention (so that an event found at the end of one step is not found again at the
// start of the next):  rising   g(t0) < 0 <= g(t1);   falling  g(t0) > 0 >= g(t1);
// either: one of the two.  A root exactly at t0 is not an event of this step.
//
// Method: the Illinois variant of regula falsi (Dowell & Jarratt 1971): the secant of a
// bracket [a, b] with g(a), g(b) of opposite sign, and the retained end's value halved when
// the same end is kept twice, which keeps the convergence superlinear (order ~1.44) and
// never lets the bracket stall; a trial within t_tol/2 of an end is moved to t_tol/2 from
// it, so that a converged secant closes the bracket from both sides. It stops when the bracket is shorter than
// max(t_tol, 4 eps |t|), when g == 0 exactly, or after max_iter evaluations of g.
// The returned t is the bracket's post-event end (g there has the sign of g(t1)), so a
// restart from (t, x) is already past the event; |t - t*| <= the final bracket width.
//
// The accuracy is that of the interpolant: exact for solutions that are cubic in t over the
// step (free flight), O(h^4) otherwise; t_tol only controls the root finding.
// Units: t in seconds, g in the user's units. No allocation; bounded by max_iter.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/integrators/step_status.hpp>

namespace monopod::integrators {

enum class Direction { rising, falling, either };

template <int N, class S = double>
struct EventHit {
  using vector = Eigen::Matrix<S, N, 1>;
  bool found = false;
  S t{0};                       // event time (s); t1 of the step when not found
  vector x = vector::Zero();    // interpolated state at t
  int iterations = 0;           // evaluations of g inside the root finder
};

template <int N, class S, class G>
[[nodiscard]] EventHit<N, S> locate_event(const StepRecord<N, S>& r, const G& g, Direction dir,
                                          S t_tol = S(1e-12), int max_iter = 64) {
  static_assert(std::is_invocable_r_v<S, const G&, S, const Eigen::Matrix<S, N, 1>&>,
                "monopod::integrators::locate_event: g must be callable as "
                "g(S t, const Eigen::Matrix<S,N,1>& x) -> S");
  EventHit<N, S> hit;
  hit.t = r.t1;
  hit.x = r.x1;
  if (!r.valid) return hit;

  S a = r.t0, b = r.t1;
  S ga = g(a, r.x0), gb = g(b, r.x1);
  const bool rising = ga < S(0) && gb >= S(0);
  const bool falling = ga > S(0) && gb <= S(0);
  const bool crossed = dir == Direction::rising    ? rising
                       : dir == Direction::falling ? falling
                                                   : (rising || falling);
  if (!crossed) return hit;
  hit.found = true;
  if (gb == S(0)) return hit;

  using std::abs;
  using std::max;
  const S eps = S(std::numeric_limits<S>::epsilon());
  int side = 0;  // which end was replaced last: -1 the post-event end b, +1 the end a
  for (int it = 0; it < max_iter; ++it) {
    const S width = b - a;
    if (!(width > max(t_tol, S(4) * eps * max(abs(a), abs(b))))) break;
    S c = (a * gb - b * ga) / (gb - ga);
    using std::isfinite;
    // Once the secant has converged it lands on (or, by rounding, beyond) the end next to
    // the root; step a little past the root instead, so that the bracket closes from both
    // sides. A non-finite secant (non-finite g) bisects.
    const S nudge = max(t_tol, S(4) * eps * max(abs(a), abs(b))) / S(2);
    if (!isfinite(c) || !(width > S(4) * nudge)) {
      c = a + width / S(2);
    } else {
      if (!(c >= a + nudge)) c = a + nudge;
      if (!(c <= b - nudge)) c = b - nudge;
    }
    const S gc = g(c, r.interpolate(c));
    ++hit.iterations;
    if (!isfinite(gc)) break;  // keep the bracket found so far
    if (gc == S(0)) {
      b = c;
      gb = gc;
      break;
    }
    if ((gc > S(0)) == (gb > S(0))) {  // same sign as the post-event end: replace b
      b = c;
      gb = gc;
      if (side == -1) ga /= S(2);
      side = -1;
    } else {  // same sign as the pre-event end: replace a
      a = c;
      ga = gc;
      if (side == +1) gb /= S(2);
      side = +1;
    }
  }
  hit.t = b;
  hit.x = r.interpolate(b);
  return hit;
}

}  // namespace monopod::integrators
