// Must abort: a dynamic Eigen allocation while Eigen's run-time check forbids it.
// Registered with WILL_FAIL, proving that CHECK_NO_ALLOC's Eigen arm can fire.
#include "support/eigen_no_malloc.hpp"

#include <csignal>
#include <unistd.h>

#include <Eigen/Core>

int main() {
  // The failed eigen_assert raises SIGABRT; report it as an ordinary non-zero exit.
  std::signal(SIGABRT, [](int) { _exit(3); });
  Eigen::internal::set_is_malloc_allowed(false);
  Eigen::MatrixXd m(8, 8);  // eigen_assert(is_malloc_allowed()) aborts here
  m.setZero();
  return static_cast<int>(m.sum());
}
