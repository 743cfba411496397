// ZeroInsertion<S>: the two zeros that cancel the poles lambda2, lambda3 of the balance law.
//
// Gamba & Featherstone, ICRA 2021, eq. (19), corrected (docs/modeling.md "Zero insertion"): the printed
// u = AF(qc - (l2 + l3) qc' + l2 l3 qc'') is dimensionally inconsistent. The zeros at l2, l3
// come from the factor (1 - s/l2)(1 - s/l3) = 1 - (1/l2 + 1/l3) s + s^2/(l2 l3), so
//     u = AF( qc - (1/l2 + 1/l3) qc' + qc''/(l2 l3) ).
// For constant Tc, AF and the zero polynomial commute (both are LTI), so the zeros are applied
// AFTER the filter, to y = AF(qc) and its derivatives from PreviewFilter:
//     u = y - (1/l2 + 1/l3) y' + y''/(l2 l3).
// This needs no qc'' (impulses at the corners of a ramp command): y'' is finite there.
// With Tc varying slowly the two orders differ by terms in Tc'; the paper's linear analysis
// (eq. 20) neglects them as it neglects the variation of Y1, Y2.
//
// Ports
//   inputs   sig::af   [rad, rad/s, rad/s^2]  3   (y, y', y'') from PreviewFilter
//   outputs  sig::u    [rad]                  1   balance-law input
//            sig::zeros_status                    nonfinite_input or implausible_input: u = y if y
//                                                 is usable, else 0
//   direct feedthrough: yes. Stateless.
#pragma once

#include <string_view>

#include <stdexcept>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/signals.hpp>

namespace monopod::laws {

template <class S = double>
struct ZeroInsertion {
  static constexpr std::string_view name = "zero_insertion";  // chain.named<"zero_insertion">()
  using scalar = S;
  using inputs = signals<sig::af>;
  using outputs = signals<sig::u, sig::zeros_status>;
  static constexpr bool direct_feedthrough = true;
  struct state {};

  // lambda2, lambda3 [rad/s] < 0: the same values as the balance law's lambda2, lambda3.
  ZeroInsertion(S lambda2, S lambda3) : l2_(lambda2), l3_(lambda3) {
    detail::require_stable_pole("lambda2", monopod::value_of(lambda2));
    detail::require_stable_pole("lambda3", monopod::value_of(lambda3));
    c1_ = S(1) / l2_ + S(1) / l3_;
    c2_ = S(1) / (l2_ * l3_);
  }
  explicit ZeroInsertion(const BalancePoles<S>& poles) : ZeroInsertion(poles.lambda2, poles.lambda3) {}

  state initial_state() const { return {}; }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const auto& af = get<sig::af>(in);
    if (const Fault bad = detail::input_faults(af); any(bad)) {
      get<sig::u>(out) = any(detail::input_faults(af(0))) ? S(0) : af(0);
      get<sig::zeros_status>(out) = bad;
      return;
    }
    get<sig::u>(out) = af(0) - c1_ * af(1) + c2_ * af(2);
    get<sig::zeros_status>(out) = Fault::none;
  }

  [[nodiscard]] S lambda2() const noexcept { return l2_; }
  [[nodiscard]] S lambda3() const noexcept { return l3_; }

 private:
  S l2_, l3_, c1_{}, c2_{};
};

}  // namespace monopod::laws
