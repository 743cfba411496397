// Input checks of the hot loop: what a block reports about a value before it computes with it.
//
//   input_fault(x)         none, nonfinite_input (NaN, +-Inf) or implausible_input (finite,
//                          beyond monopod::sensor_limit) for a scalar (dual numbers: their
//                          value part) or every coefficient of an Eigen vector or matrix;
//   input_faults(x, y, ..) the faults of several inputs together (none: every value usable).
// They compute nothing that could trap (no arithmetic on the value), so a block may call them
// with floating-point traps enabled; a block that refuses its inputs this way cannot overflow
// in its own products.
#pragma once

#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/scalar.hpp>
#include <monopod/signal.hpp>

namespace monopod {

template <class S>
inline Fault input_fault(const S& x) noexcept
  requires(!std::is_base_of_v<Eigen::EigenBase<S>, S>)
{
  const double v = monopod::value_of(x);
  if (!std::isfinite(v)) return Fault::nonfinite_input;
  return (v <= sensor_limit && v >= -sensor_limit) ? Fault::none : Fault::implausible_input;
}
template <class Derived>
inline Fault input_fault(const Eigen::MatrixBase<Derived>& m) noexcept {
  Fault f = Fault::none;
  for (int i = 0; i < m.size(); ++i) f |= input_fault(m.derived().coeff(i));
  return f;
}
template <class... V>
inline Fault input_faults(const V&... v) noexcept {
  return (Fault::none | ... | input_fault(v));
}

}  // namespace monopod
