// Signal tags added by the laws family (the core tags live in <monopod/signal.hpp>, the
// double inverted pendulum's qa, qc, af, u, tc, L, Lddd, tau3, tau_s in
// <monopod/robots/dip/signals.hpp>, included here because every law of this family reads them).
//
//   sig::qc_ahead        [rad] the command at the far end of the preview window,
//                        qc(t + horizon); published by laws::Command, read by
//                        laws::PreviewFilter::update (see preview_filter.hpp for the timing).
//   sig::preview_status  fault bits of laws::PreviewFilter
//   sig::zeros_status    fault bits of laws::ZeroInsertion
//   sig::law_status      fault bits of laws::BalanceLaw
//   sig::torque_status   fault bits of laws::TorqueMap
// Why one status tag per block: a chain has exactly one producer per signal (compose.hpp,
// "duplicate output"), so blocks that sit in the same chain cannot all write sig::status.
#pragma once

#include <cmath>
#include <type_traits>

#include <monopod/input_faults.hpp>
#include <monopod/robots/dip/signals.hpp>
#include <monopod/scalar.hpp>
#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(qc_ahead, "rad", "command at the far end of the preview window, qc(t + horizon)");
MONOPOD_SIGNAL_TAG(preview_status, "-", "fault bits of the acausal preview filter");
MONOPOD_SIGNAL_TAG(zeros_status, "-", "fault bits of the zero-insertion block");
MONOPOD_SIGNAL_TAG(law_status, "-", "fault bits of the balance law");
MONOPOD_SIGNAL_TAG(torque_status, "-", "fault bits of the torque map");
}  // namespace tag

namespace sig {
using qc_ahead = signal<tag::qc_ahead, 1>;
using preview_status = fault_signal<tag::preview_status>;
using zeros_status = fault_signal<tag::zeros_status>;
using law_status = fault_signal<tag::law_status>;
using torque_status = fault_signal<tag::torque_status>;
}  // namespace sig

namespace laws::detail {
// Finite-value test for any scalar, dual numbers included (the value part).
template <class S>
inline bool finite(const S& x) noexcept {
  return monopod::is_finite(x);
}
template <class Derived>
inline bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  for (int i = 0; i < m.size(); ++i)
    if (!finite(m.derived().coeff(i))) return false;
  return true;
}
// The input checks of <monopod/input_faults.hpp>, reached from the laws by their short names.
using monopod::input_fault;
using monopod::input_faults;

// Whether x (every coefficient) is finite and within +-sensor_limit: |x| <= sensor_limit by
// a quiet comparison (false for NaN and +-Inf, and no floating-point exception for them).
template <class S>
inline bool usable(const S& x) noexcept
  requires(!std::is_base_of_v<Eigen::EigenBase<S>, S>)
{
  return std::islessequal(std::fabs(monopod::value_of(x)), monopod::sensor_limit);
}
template <class Derived>
inline bool usable(const Eigen::MatrixBase<Derived>& m) noexcept {
  bool ok = true;
  for (int i = 0; i < m.size(); ++i) ok &= usable(m.derived().coeff(i));
  return ok;
}
// input_faults(v...) with the common case (every value usable) tested first, in one pass
// without branches per value; the same result.
template <class... V>
inline Fault screen_inputs(const V&... v) noexcept {
  if ((usable(v) & ...)) return Fault::none;
  return input_faults(v...);
}
}  // namespace laws::detail
}  // namespace monopod
