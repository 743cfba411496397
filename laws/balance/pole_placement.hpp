// Pole placement for the balance plant of Fig. 2 (Gamba & Featherstone, ICRA 2021, eqs. 16-18).
//
// Plant (state x = (L, L', L'', qa), input v = L'''):
//     d/dt (L, L', L'') = (L', L'', v),        qa' = Y1 L + Y2 L''            (eq. 13)
// Law (eq. 16 with the lost dots restored, docs/modeling.md, "Lost dots and the chain L -> cx"):
//     v = kdd L'' + kd L' + kL L + kq (qa - u)
// Derivation of eq. (17). In Laplace form, L''' = s^3 L and qa = (Y1 + Y2 s^2) L / s, so
//     s^3 L = kdd s^2 L + kd s L + kL L + kq (Y1 + Y2 s^2) L / s - kq u
//  => [s^4 - kdd s^3 - (kd + kq Y2) s^2 - kL s - kq Y1] L = -kq s u.
// The bracket is the closed-loop characteristic polynomial. Matching it with
//     prod_i (s - lambda_i) = s^4 + a3 s^3 + a2 s^2 + a1 s + a0                 (eq. 18)
// gives  kdd = -a3,  kL = -a1,  kq = -a0 / Y1,  kd = -a2 - kq Y2 = -a2 + a0 Y2 / Y1   (eq. 17).
// Transfer function u -> qa: qa = -kq (Y1 + Y2 s^2) u / P(s) = a0 (1 - Tc^2 s^2) u / P(s)
// with Tc^2 = -Y2/Y1. With lambda4 = -1/Tc the factor (1 + Tc s) cancels and
//     qa / u = (1 - Tc s) / [(1 - s/l1)(1 - s/l2)(1 - s/l3)],
// so u = AF(.) (1 - s/l2)(1 - s/l3) qc with AF = 1/(1 - Tc s) leaves qa / qc = 1/(1 - s/l1):
// the bandwidth pole is lambda1 (the printed eq. 20 names lambda4; erratum in docs/modeling.md, "Eq. (20) erratum").
//
// The coefficients are computed by expanding the product one root at a time, which is
// exact for repeated poles (no root-finding, no Ackermann/place_poles restriction).
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <monopod/scalar.hpp>

namespace monopod::laws {

// a = (a0, a1, a2, a3) with prod_{i=1..4} (s - lambda_i) = s^4 + a3 s^3 + a2 s^2 + a1 s + a0.
template <class S>
struct CharPoly {
  S a0, a1, a2, a3;
};

// Eq. (18), for any real poles (repeated or not).
template <class S>
[[nodiscard]] constexpr CharPoly<S> characteristic_coefficients(const S& l1, const S& l2,
                                                                const S& l3, const S& l4) noexcept {
  // c holds the monic polynomial's coefficients, lowest power first; multiply by (s - l).
  S c[5] = {S(1), S(0), S(0), S(0), S(0)};
  const S roots[4] = {l1, l2, l3, l4};
  for (int k = 0; k < 4; ++k) {
    for (int j = k + 1; j >= 1; --j) c[j] = c[j - 1] - roots[k] * c[j];
    c[0] = -roots[k] * c[0];
  }
  // After the loop c[4] = 1 (leading), c[0..3] = a0..a3.
  return {c[0], c[1], c[2], c[3]};
}

// Gains of eq. (16): L''' = kdd L'' + kd L' + kL L + kq (qa - u).
template <class S>
struct BalanceGains {
  S kdd, kd, kL, kq;
};

// Eq. (17) for the plant qa' = Y1 L + Y2 L'', from 1/Y1 (the balance law computes it once
// per evaluation). Y1 must be non-zero (checked by the caller: BalanceLaw flags a singular
// configuration and holds the last safe Y1, Y2).
template <class S>
[[nodiscard]] constexpr BalanceGains<S> balance_gains_inverse(const CharPoly<S>& a, const S& inv_Y1,
                                                              const S& Y2) noexcept {
  return {-a.a3, -a.a2 + a.a0 * (Y2 * inv_Y1), -a.a1, -a.a0 * inv_Y1};
}
// The same from Y1.
template <class S>
[[nodiscard]] constexpr BalanceGains<S> balance_gains(const CharPoly<S>& a, const S& Y1,
                                                      const S& Y2) noexcept {
  return balance_gains_inverse(a, S(1) / Y1, Y2);
}

// Eq. (16).
template <class S>
[[nodiscard]] constexpr S balance_lddd(const BalanceGains<S>& k, const S& L, const S& dL,
                                       const S& ddL, const S& qa, const S& u) noexcept {
  return k.kdd * ddL + k.kd * dL + k.kL * L + k.kq * (qa - u);
}

namespace detail {
inline std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
// "lambda1 = 3, should be < 0 (rad/s)" for a pole that is not a finite negative number.
inline void require_stable_pole(const char* name, double v) {
  if (!(v < 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(name) + " = " + number(v) +
                                ", should be < 0 and finite (rad/s)");
}
}  // namespace detail

// The three designer poles of the balance law; lambda4 = -1/Tc is set by the law itself.
//   lambda1: closed-loop bandwidth pole (qa follows 1/(1 - s/lambda1) of qc);
//   lambda2, lambda3: cancelled by the zeros of ZeroInsertion (give it the same values).
template <class S>
struct BalancePoles {
  S lambda1 = S(-20), lambda2 = S(-20), lambda3 = S(-20);
  void validate() const {
    detail::require_stable_pole("lambda1", monopod::value_of(lambda1));
    detail::require_stable_pole("lambda2", monopod::value_of(lambda2));
    detail::require_stable_pole("lambda3", monopod::value_of(lambda3));
  }
};

}  // namespace monopod::laws
