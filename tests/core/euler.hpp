// Forward Euler, only so the core tests do not depend on the integrator family.
#pragma once

namespace toy {
struct Euler {
  template <class F, class X>
  int step(F& f, double& t, X& x, double h) {
    X dx;
    f(t, x, dx);
    x += h * dx;
    t += h;
    return 0;
  }
};
}  // namespace toy
