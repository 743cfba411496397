// Heap-allocation counting for tests of the real-time path.
//
// Include <monopod/testing/counting_allocator.hpp> in exactly one translation unit of a
// test program: it replaces the global operator new/delete with versions that count.
// AllocationGuard then reports how many allocations happened while it was alive, and
// count_allocations(f) runs a callable and returns that number. Eigen's own runtime check
// (EIGEN_RUNTIME_NO_MALLOC) is armed too when the including TU defines that macro.
#pragma once

#include <cstddef>
#include <utility>

namespace monopod::testing {

namespace detail {
// Defined by counting_allocator.hpp. Relaxed atomics are not needed: tests are one thread.
std::size_t allocation_count() noexcept;
std::size_t deallocation_count() noexcept;
}  // namespace detail

class AllocationGuard {
 public:
  AllocationGuard() noexcept
      : news_at_start_{detail::allocation_count()}, deletes_at_start_{detail::deallocation_count()} {}
  [[nodiscard]] std::size_t allocations() const noexcept {
    return detail::allocation_count() - news_at_start_;
  }
  [[nodiscard]] std::size_t deallocations() const noexcept {
    return detail::deallocation_count() - deletes_at_start_;
  }

 private:
  std::size_t news_at_start_;
  std::size_t deletes_at_start_;
};

// Runs f() and returns the number of heap allocations plus deallocations it made.
template <class F>
[[nodiscard]] std::size_t count_allocations(F&& f) {
  const AllocationGuard guard;
  std::forward<F>(f)();
  return guard.allocations() + guard.deallocations();
}

}  // namespace monopod::testing
