// Floating-point traps for the fault tests: FE_INVALID (0/0, sqrt(-1), inf - inf),
// FE_DIVBYZERO and FE_OVERFLOW raise SIGFPE while a Traps object lives, so a law that
// computes a NaN or an Inf on its way to a safe output crashes the test instead of
// passing. glibc's feenableexcept.
#pragma once

#include <fenv.h>

namespace fault_test {
class Traps {
 public:
  static constexpr int kinds = FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW;
  Traps() {
    feclearexcept(FE_ALL_EXCEPT);
    previous_ = feenableexcept(kinds);
  }
  ~Traps() {
    fedisableexcept(kinds);
    feclearexcept(FE_ALL_EXCEPT);
    if (previous_ > 0) feenableexcept(previous_);
  }
  Traps(const Traps&) = delete;
  Traps& operator=(const Traps&) = delete;

 private:
  int previous_ = 0;
};
}  // namespace fault_test
