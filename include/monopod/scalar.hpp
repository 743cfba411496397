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

// exp(x) - 1 without the cancellation near x = 0, for doubles and dual numbers alike:
// Eigen::AutoDiffScalar has exp but no expm1, so for a dual the value is std::expm1 of the
// value part and the derivative the chain rule's exp(x) x'.
template <class S>
[[nodiscard]] S expm1_of(const S& x) {
  if constexpr (std::is_arithmetic_v<S>) {
    return std::expm1(x);
  } else if constexpr (requires(S y) {
                         y.value() = x.value();
                         y.derivatives() = x.derivatives();
                       }) {
    S y = x;
    y.value() = std::expm1(x.value());
    y.derivatives() = x.derivatives() * std::exp(x.value());
    return y;
  } else {
    using std::expm1;
    return expm1(x);
  }
}

// atan(x) for doubles and dual numbers alike: Eigen::AutoDiffScalar has no atan, and its
// atan2 returns a dynamic-size derivative (a heap allocation per call). For a dual the value
// is atan of the value part (recursively, so nested duals work) and the derivative the chain
// rule's x' / (1 + x^2), in the dual's own fixed-size type.
template <class S>
[[nodiscard]] S atan_of(const S& x) {
  if constexpr (std::is_arithmetic_v<S>) {
    return std::atan(x);
  } else if constexpr (requires(S y) {
                         y.value() = x.value();
                         y.derivatives() = x.derivatives();
                       }) {
    using V = std::remove_cvref_t<decltype(x.value())>;
    S y = x;
    y.value() = atan_of<V>(x.value());
    const V one(1);
    y.derivatives() = x.derivatives() * (one / (one + x.value() * x.value()));
    return y;
  } else {
    using std::atan;
    return atan(x);
  }
}

}  // namespace monopod
