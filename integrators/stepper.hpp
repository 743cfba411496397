// What the closed-loop runner asks of a stepper, and the step record it locates events on.
//
// The stepper concepts (Stepper, FixedStepper, AdaptiveStepper, DenseOutputStepper) and
// their check are in <monopod/concepts.hpp>:
//   fixed step    StepStatus step(f, t, x, h)         exactly one step of size h (Rk4)
//   adaptive      StepStatus step(f, t, x, t_limit)   one accepted step of its own size, never
//                 static constexpr bool adaptive = true  past t_limit (DormandPrince54,
//                                                     BogackiShampine32, ImplicitTrapezoidal)
//   dense output  last_step()                         the last accepted step as a StepRecord
//                                                     (its cubic Hermite interpolant)
// Optional: reset() (forget first-same-as-last derivatives and controller history after a
// discontinuity in f), invalidate_jacobian() (implicit steppers, after a jump of x).
//
// A stepper without dense output still gets its events located: step_record() builds the
// cubic Hermite interpolant from the step's end points and f there (two more evaluations of
// f, made only when a guard changed sign across the step).
#pragma once

#include <Eigen/Core>

#include <monopod/concepts.hpp>
#include <monopod/integrators/step_status.hpp>

namespace monopod::integrators {

// The step [t0, t1] from x0 to x1 as a StepRecord, its derivatives evaluated by f.
template <int N, class S, class F>
StepRecord<N, S> step_record(F& f, S t0, const Eigen::Matrix<S, N, 1>& x0, S t1,
                             const Eigen::Matrix<S, N, 1>& x1) {
  StepRecord<N, S> r;
  r.t0 = t0;
  r.t1 = t1;
  r.x0 = x0;
  r.x1 = x1;
  f(t0, x0, r.f0);
  f(t1, x1, r.f1);
  r.valid = true;
  return r;
}

// Forgets what a discontinuity in f invalidates, for a stepper that keeps such a thing.
template <class I>
void restart(I& stepper) {
  if constexpr (requires { stepper.reset(); }) stepper.reset();
}

}  // namespace monopod::integrators
