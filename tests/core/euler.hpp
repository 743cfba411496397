// Forward Euler, only so the core tests do not depend on the integrator family's steppers.
// A fixed-step stepper (concepts.hpp): step(f, t, x, h) takes exactly one step of size h.
#pragma once

#include <monopod/integrators/step_status.hpp>

namespace toy {
struct Euler {
  template <class F, class X>
  monopod::integrators::StepStatus step(F& f, double& t, X& x, double h) {
    X dx;
    f(t, x, dx);
    x += h * dx;
    t += h;
    return monopod::integrators::StepStatus::ok;
  }
};
}  // namespace toy
