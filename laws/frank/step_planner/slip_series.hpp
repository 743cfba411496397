// SlipSeries: the perturbation series of Piovan & Byl for the SLIP's leg angle in stance,
// eq. (12) of Terry, Piovan & Byl, derived here in closed form to any order N.
//
// With the leg length prescribed (HOPFL enforces it) as
//     L(t) = r + eps f(t),   f(t) = a cos(w t + beta) + v t,
// and the SLIP angle equation (eq. 2 with its signs restored for angles from the upward
// vertical, docs/modeling.md "FRANK": theta'' = (g sin theta - 2 L' theta') / L) plus the
// hip law's constant input u~ (eq. 20: theta'' = theta''_SLIP + u~), the substitution
// u = L theta removes the Coriolis term exactly:
//     u'' = L'' theta + 2 L' theta' + L theta'' = L'' theta + g sin theta + L u~.
// Small angles (sin theta -> theta) give the linear ODE the series solves:
//     u'' = ((g + L'') / L) u + u~ L.                                              (S)
// Expanding (g + eps f'') / (r (1 + eps f / r)) in eps:
//     (g + L'')/L = lambda^2 + sum_{j>=1} eps^j P_j(t),  lambda^2 = g / r,
//     P_j = (1/r) (-1/r)^(j-1) (f'' f^(j-1) - g f^j / r),
// and u = sum_i eps^i u_i with
//     u_0'' - lambda^2 u_0 = u~ r,
//     u_i'' - lambda^2 u_i = sum_{j=1..i} P_j u_{i-j} + [i = 1] u~ f,   i >= 1,
// u_0(0) = L(0) theta(0), u_0'(0) = L'(0) theta(0) + L(0) theta'(0), u_i(0) = u_i'(0) = 0.
// This is the paper's "u_i'' - lambda^2 u_i = -delta u_{i-1} cos(w t + beta)" with the
// drift v t, the higher P_j and the u~ forcing kept (the paper's form is the j = 1, v = 0,
// u~ = 0 case with delta = a (w^2 + g / r) / r after the sign of its eq. 2 is restored).
// Every u_i is a finite sum of t^n exp((s lambda + i k w) t), s in {-1, 0, 1}, |k| <= i,
// n <= 2 i; each term is solved exactly (the k = 0, s = +-1 terms are resonant and raise the
// degree by one). Truncated at order N the series solves (S) to O(eps^(N+1)) (tested:
// laws_slip_series). theta = u / L (eq. 12).
//
// Fixed-size, no allocation, no exceptions; compute() is bounded (O(N^2) products of
// sparse term tables). Not a block: the step-length planner (laws/frank/step_planner/planner.hpp)
// and the stance reference evaluate it.
#pragma once

#include <array>
#include <cmath>
#include <complex>

namespace monopod::laws {

// f(t) = sum c[s][k][n] t^n exp((s lambda + i k w) t), s in {-1, 0, 1}, |k| <= K, n <= D.
template <int K, int D>
struct ExpPolySum {
  using C = std::complex<double>;
  static constexpr int nk = 2 * K + 1, nn = D + 1;
  std::array<C, 3 * nk * nn> c{};
  C& at(int s, int k, int n) { return c[static_cast<std::size_t>(((s + 1) * nk + (k + K)) * nn + n)]; }
  const C& at(int s, int k, int n) const {
    return c[static_cast<std::size_t>(((s + 1) * nk + (k + K)) * nn + n)];
  }
  void clear() { c.fill(C{0.0, 0.0}); }
};

template <int N>
class SlipSeries {
 public:
  static constexpr int K = N + 1, D = 2 * N + 2;
  using Sum = ExpPolySum<K, D>;
  using C = std::complex<double>;

  struct Input {
    double r = 0.5;       // m, baseline leg length
    double a = 0.0;       // m, oscillation amplitude (times eps)
    double w = 17.0;      // rad/s
    double beta = 0.0;    // rad
    double v = 0.0;       // m/s, drift (times eps)
    double g = 9.81;      // m/s^2
    double u_tilde = 0.0; // rad/s^2, the hip law's constant input
    double u0 = 0.0;      // m rad, u(0) = L(0) theta(0)
    double du0 = 0.0;     // m rad/s, u'(0)
  };

  // Builds u_0..u_N for the input; returns false when the input is not usable (r <= 0,
  // w <= 0, non-finite).
  bool compute(const Input& in) {
    in_ = in;
    ok_ = std::isfinite(in.r) && in.r > 0 && std::isfinite(in.a) && std::isfinite(in.w) && in.w > 0 &&
          std::isfinite(in.beta) && std::isfinite(in.v) && in.g > 0 && std::isfinite(in.u_tilde) &&
          std::isfinite(in.u0) && std::isfinite(in.du0);
    total_.clear();
    if (!ok_) return false;
    lambda_ = std::sqrt(in.g / in.r);
    // f and f''.
    Sum f, fdd;
    f.clear();
    fdd.clear();
    const C e_beta = std::polar(1.0, in.beta);
    f.at(0, 1, 0) = 0.5 * in.a * e_beta;
    f.at(0, -1, 0) = 0.5 * in.a * std::conj(e_beta);
    f.at(0, 0, 1) = in.v;
    fdd.at(0, 1, 0) = -in.w * in.w * f.at(0, 1, 0);
    fdd.at(0, -1, 0) = -in.w * in.w * f.at(0, -1, 0);
    // P_j, j = 1..N, through f^j.
    Sum fpow = f;  // f^j
    Sum fpow_prev; // f^(j-1)
    fpow_prev.clear();
    fpow_prev.at(0, 0, 0) = 1.0;
    double scale = 1.0 / in.r;  // (1/r)(-1/r)^(j-1)
    for (int j = 1; j <= N; ++j) {
      Sum t1 = multiply(fdd, fpow_prev);
      Sum& P = p_[static_cast<std::size_t>(j)];
      for (std::size_t m = 0; m < P.c.size(); ++m) P.c[m] = scale * (t1.c[m] - (in.g / in.r) * fpow.c[m]);
      fpow_prev = fpow;
      fpow = multiply(fpow, f);
      scale *= -1.0 / in.r;
    }
    // u_0.
    Sum rhs;
    for (int i = 0; i <= N; ++i) {
      rhs.clear();
      if (i == 0) rhs.at(0, 0, 0) = in.u_tilde * in.r;
      if (i == 1)
        for (std::size_t m = 0; m < rhs.c.size(); ++m) rhs.c[m] += in.u_tilde * f.c[m];
      for (int j = 1; j <= i; ++j) accumulate(rhs, p_[static_cast<std::size_t>(j)], u_[static_cast<std::size_t>(i - j)]);
      Sum& ui = u_[static_cast<std::size_t>(i)];
      particular(rhs, ui);
      const double target0 = i == 0 ? in.u0 : 0.0, target1 = i == 0 ? in.du0 : 0.0;
      C y0{0.0, 0.0}, y1{0.0, 0.0};
      for (int s = -1; s <= 1; ++s)
        for (int k = -K; k <= K; ++k) {
          const C z = exponent(s, k);
          y0 += ui.at(s, k, 0);
          y1 += z * ui.at(s, k, 0) + ui.at(s, k, 1);
        }
      const double A = 0.5 * ((target0 - y0.real()) + (target1 - y1.real()) / lambda_);
      const double B = 0.5 * ((target0 - y0.real()) - (target1 - y1.real()) / lambda_);
      ui.at(1, 0, 0) += A;
      ui.at(-1, 0, 0) += B;
      for (std::size_t m = 0; m < total_.c.size(); ++m) total_.c[m] += ui.c[m];
    }
    return true;
  }

  bool ok() const noexcept { return ok_; }
  double lambda() const noexcept { return lambda_; }
  const Input& input() const noexcept { return in_; }

  // u(t) and u'(t) of the series truncated at order `order` (<= N; default all).
  void evaluate(double t, double& u, double& du, int order = N) const {
    u = du = 0.0;
    if (!ok_) return;
    const Sum& S = order >= N ? total_ : partial(order);
    eval_sum(S, t, u, du);
  }
  // The order-i term alone.
  void evaluate_term(int i, double t, double& u, double& du) const { eval_sum(u_[static_cast<std::size_t>(i)], t, u, du); }

  // The leg length of the input at t, and its rate.
  double leg(double t) const { return in_.r + in_.a * std::cos(in_.w * t + in_.beta) + in_.v * t; }
  double leg_rate(double t) const { return -in_.a * in_.w * std::sin(in_.w * t + in_.beta) + in_.v; }

  // theta(t) = u / L and theta'(t) = (u' - L' theta) / L.
  void angle(double t, double& theta, double& dtheta, int order = N) const {
    double u, du;
    evaluate(t, u, du, order);
    const double L = leg(t), dL = leg_rate(t);
    theta = u / L;
    dtheta = (du - dL * theta) / L;
  }

 private:
  C exponent(int s, int k) const { return C{s * lambda_, k * in_.w}; }

  // a * b (the k index adds, s adds, n adds; terms out of range are dropped: they cannot
  // occur for the orders built here).
  static Sum multiply(const Sum& a, const Sum& b) {
    Sum out;
    out.clear();
    for (int sa = -1; sa <= 1; ++sa)
      for (int ka = -K; ka <= K; ++ka)
        for (int na = 0; na <= D; ++na) {
          const C ca = a.at(sa, ka, na);
          if (ca == C{0.0, 0.0}) continue;
          for (int sb = -1; sb <= 1; ++sb) {
            const int s = sa + sb;
            if (s < -1 || s > 1) continue;
            for (int kb = -K; kb <= K; ++kb) {
              const int k = ka + kb;
              if (k < -K || k > K) continue;
              for (int nb = 0; nb + na <= D; ++nb) {
                const C cb = b.at(sb, kb, nb);
                if (cb == C{0.0, 0.0}) continue;
                out.at(s, k, na + nb) += ca * cb;
              }
            }
          }
        }
    return out;
  }
  static void accumulate(Sum& out, const Sum& a, const Sum& b) {
    const Sum m = multiply(a, b);
    for (std::size_t i = 0; i < out.c.size(); ++i) out.c[i] += m.c[i];
  }

  // A particular solution y of y'' - lambda^2 y = rhs, term by term:
  // y = R(t) e^(z t), R'' + 2 z R' + (z^2 - lambda^2) R = Q.
  void particular(const Sum& rhs, Sum& y) const {
    y.clear();
    for (int s = -1; s <= 1; ++s)
      for (int k = -K; k <= K; ++k) {
        bool any = false;
        for (int n = 0; n <= D; ++n) any = any || rhs.at(s, k, n) != C{0.0, 0.0};
        if (!any) continue;
        const C z = exponent(s, k);
        const C q = z * z - lambda_ * lambda_;
        std::array<C, D + 3> R{};
        if (k == 0 && s != 0) {
          // Resonant: W = R', W' + 2 z W = Q, R_(n+1) = W_n / (n + 1).
          std::array<C, D + 2> W{};
          for (int n = D; n >= 0; --n)
            W[static_cast<std::size_t>(n)] = (rhs.at(s, k, n) - C(n + 1) * W[static_cast<std::size_t>(n + 1)]) / (2.0 * z);
          for (int n = 0; n < D; ++n) R[static_cast<std::size_t>(n + 1)] = W[static_cast<std::size_t>(n)] / C(n + 1);
        } else {
          for (int n = D; n >= 0; --n)
            R[static_cast<std::size_t>(n)] = (rhs.at(s, k, n) - 2.0 * z * C(n + 1) * R[static_cast<std::size_t>(n + 1)] -
                                              C((n + 2) * (n + 1)) * R[static_cast<std::size_t>(n + 2)]) /
                                             q;
        }
        for (int n = 0; n <= D; ++n) y.at(s, k, n) = R[static_cast<std::size_t>(n)];
      }
  }

  const Sum& partial(int order) const {
    partial_.clear();
    for (int i = 0; i <= order; ++i)
      for (std::size_t m = 0; m < partial_.c.size(); ++m) partial_.c[m] += u_[static_cast<std::size_t>(i)].c[m];
    return partial_;
  }

  void eval_sum(const Sum& S, double t, double& u, double& du) const {
    C acc{0.0, 0.0}, dacc{0.0, 0.0};
    const double el = std::exp(lambda_ * t);
    const C ew = std::polar(1.0, in_.w * t);
    std::array<C, 2 * K + 1> ek{};
    ek[K] = 1.0;
    for (int k = 1; k <= K; ++k) {
      ek[static_cast<std::size_t>(K + k)] = ek[static_cast<std::size_t>(K + k - 1)] * ew;
      ek[static_cast<std::size_t>(K - k)] = std::conj(ek[static_cast<std::size_t>(K + k)]);
    }
    const double es[3] = {1.0 / el, 1.0, el};
    for (int s = -1; s <= 1; ++s)
      for (int k = -K; k <= K; ++k) {
        const C z = exponent(s, k);
        C p{0.0, 0.0}, dp{0.0, 0.0};
        bool any = false;
        for (int n = D; n >= 0; --n) {
          const C cn = S.at(s, k, n);
          const C cn1 = n < D ? S.at(s, k, n + 1) : C{0.0, 0.0};
          any = any || cn != C{0.0, 0.0};
          p = p * t + cn;
          dp = dp * t + (z * cn + C(n + 1) * cn1);
        }
        if (!any) continue;
        const C e = es[s + 1] * ek[static_cast<std::size_t>(k + K)];
        acc += p * e;
        dacc += dp * e;
      }
    u = acc.real();
    du = dacc.real();
  }

  Input in_{};
  bool ok_ = false;
  double lambda_ = 1.0;
  std::array<Sum, N + 1> u_{};
  std::array<Sum, N + 1> p_{};
  Sum total_{};
  mutable Sum partial_{};
};

}  // namespace monopod::laws
