// Scalar-generic helpers: the plain double value of a scalar and a finiteness test.
//
// Models and laws are templated on the scalar S so that a dual-number type gives forward-mode
// derivatives. monopod's dual number is Eigen's own Eigen::AutoDiffScalar<Eigen::Matrix<double,
// N, 1>> (fixed N, <unsupported/Eigen/AutoDiff>): it already has the math functions, NumTraits
// and Eigen integration, and fixed-size derivative vectors allocate nothing. What it lacks is
// a conversion to double (static_cast<double>(S) does not compile) and std::isfinite; these
// two functions fill that gap for any scalar with value() (AutoDiffScalar), real()
// (std::complex) or a conversion to double. The dual's derivative part is ignored by both:
// they serve branch decisions (thresholds, fault tests) and messages, which have no derivative.
// Rules for scalar-generic code, used across monopod:
//   - call math unqualified after `using std::sin;` etc., so that ADL finds Eigen's overloads;
//   - construct constants as S(1.5), never rely on an implicit double -> S in a ternary;
//   - compare through value_of() when the result picks a branch on a threshold in double.
#pragma once

#include <cmath>
#include <type_traits>

namespace monopod {

template <class S>
[[nodiscard]] constexpr double value_of(const S& s) noexcept {
  if constexpr (std::is_arithmetic_v<S>) {
    return static_cast<double>(s);
  } else if constexpr (requires { s.value(); }) {
    return value_of(s.value());
  } else if constexpr (requires { s.real(); }) {
    return value_of(s.real());
  } else {
    return static_cast<double>(s);
  }
}

// True when the value part is finite (the derivative part is not inspected).
template <class S>
[[nodiscard]] inline bool is_finite(const S& s) noexcept {
  return std::isfinite(value_of(s));
}

}  // namespace monopod
