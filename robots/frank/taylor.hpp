// Taylor<K>: a truncated Taylor polynomial in one variable t, x(t) = c_0 + c_1 t + ... + c_K t^K
// (normalised coefficients c_k = x^(k)(0) / k!), as a scalar type for FRANK's model
// (robots/frank/frank.hpp): evaluating the stance accelerations a(q(t), v(t), u(t)) on the
// state's Taylor jets gives a(t)'s coefficients, that is the jerk (1! c_1) and the jounce
// (2! c_2) that HOPFL and the hip PFL need (laws/frank/stance_jets.hpp), in one pass per order.
//
// The arithmetic is that of truncated power series (Griewank & Walther, "Evaluating
// Derivatives", 2nd ed., Ch. 13, Table 13.1 and 13.2): with c the result,
//   a b:      c_k = sum_{j=0..k} a_j b_{k-j}
//   a / b:    c_k = (a_k - sum_{j=1..k} b_j c_{k-j}) / b_0
//   sin, cos  (s' = cos(x) x', c' = -sin(x) x'):
//             s_k = (1/k) sum_{j=1..k} j x_j cos_{k-j},   cos_k = -(1/k) sum_{j=1..k} j x_j s_{k-j}
//   atan      (y' = x' / (1 + x^2)): y_k = (1/k) w_{k-1}, w = x' / (1 + x^2) to order K - 1
//   sqrt      (c^2 = a): c_0 = sqrt(a_0), c_k = (a_k - sum_{j=1..k-1} c_j c_{k-j}) / (2 c_0)
// Exact to round-off for polynomial and rational expressions and the functions above: the
// same numbers as K-th order nested dual numbers seeded with the same jets, at fewer
// operations (a product costs (K+1)(K+2)/2 multiplications: 6 for K = 2, where a nested
// dual of depth 2 costs 9 and carries the first coefficient twice). Fixed size, no
// allocation. value() is c_0 (monopod::value_of, branch decisions on the value part).
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace monopod::robots {

template <int K>
class Taylor {
  static_assert(K >= 0, "Taylor<K>: the order K must be >= 0");

 public:
  static constexpr int order = K;
  std::array<double, K + 1> c{};

  constexpr Taylor() = default;
  // A constant (implicit, as Eigen's expressions and the models' S(1.5) need).
  constexpr Taylor(double x) noexcept {  // NOLINT(google-explicit-constructor)
    c[0] = x;
  }

  [[nodiscard]] constexpr double value() const noexcept { return c[0]; }
  [[nodiscard]] constexpr double& operator[](int k) noexcept { return c[static_cast<std::size_t>(k)]; }
  [[nodiscard]] constexpr double operator[](int k) const noexcept { return c[static_cast<std::size_t>(k)]; }
  // The k-th derivative in t at t = 0: k! c_k.
  [[nodiscard]] constexpr double derivative(int k) const noexcept {
    double f = 1.0;
    for (int j = 2; j <= k; ++j) f *= j;
    return f * (*this)[k];
  }

  Taylor& operator+=(const Taylor& b) noexcept {
    for (int k = 0; k <= K; ++k) (*this)[k] += b[k];
    return *this;
  }
  Taylor& operator-=(const Taylor& b) noexcept {
    for (int k = 0; k <= K; ++k) (*this)[k] -= b[k];
    return *this;
  }
  Taylor& operator*=(const Taylor& b) noexcept { return *this = *this * b; }
  Taylor& operator/=(const Taylor& b) noexcept { return *this = *this / b; }
  Taylor& operator+=(double b) noexcept {
    c[0] += b;
    return *this;
  }
  Taylor& operator-=(double b) noexcept {
    c[0] -= b;
    return *this;
  }
  Taylor& operator*=(double b) noexcept {
    for (auto& x : c) x *= b;
    return *this;
  }
  Taylor& operator/=(double b) noexcept {
    for (auto& x : c) x /= b;
    return *this;
  }

  friend Taylor operator-(const Taylor& a) noexcept {
    Taylor r;
    for (int k = 0; k <= K; ++k) r[k] = -a[k];
    return r;
  }
  friend Taylor operator+(const Taylor& a) noexcept { return a; }
  friend Taylor operator+(Taylor a, const Taylor& b) noexcept { return a += b; }
  friend Taylor operator-(Taylor a, const Taylor& b) noexcept { return a -= b; }
  friend Taylor operator+(Taylor a, double b) noexcept { return a += b; }
  friend Taylor operator+(double a, Taylor b) noexcept { return b += a; }
  friend Taylor operator-(Taylor a, double b) noexcept { return a -= b; }
  friend Taylor operator-(double a, const Taylor& b) noexcept {
    Taylor r = -b;
    r[0] += a;
    return r;
  }
  friend Taylor operator*(const Taylor& a, const Taylor& b) noexcept {
    Taylor r;
    for (int k = 0; k <= K; ++k) {
      double s = 0.0;
      for (int j = 0; j <= k; ++j) s += a[j] * b[k - j];
      r[k] = s;
    }
    return r;
  }
  friend Taylor operator*(Taylor a, double b) noexcept { return a *= b; }
  friend Taylor operator*(double a, Taylor b) noexcept { return b *= a; }
  friend Taylor operator/(const Taylor& a, const Taylor& b) noexcept {
    Taylor r;
    for (int k = 0; k <= K; ++k) {
      double s = a[k];
      for (int j = 1; j <= k; ++j) s -= b[j] * r[k - j];
      r[k] = s / b[0];
    }
    return r;
  }
  friend Taylor operator/(Taylor a, double b) noexcept { return a /= b; }
  friend Taylor operator/(double a, const Taylor& b) noexcept { return Taylor(a) / b; }

  // Comparisons read the value part (branch decisions, as for Eigen's dual numbers).
  friend bool operator==(const Taylor& a, const Taylor& b) noexcept { return a.c == b.c; }
  friend bool operator!=(const Taylor& a, const Taylor& b) noexcept { return !(a == b); }
  friend bool operator<(const Taylor& a, const Taylor& b) noexcept { return a[0] < b[0]; }
  friend bool operator>(const Taylor& a, const Taylor& b) noexcept { return a[0] > b[0]; }
  friend bool operator<=(const Taylor& a, const Taylor& b) noexcept { return a[0] <= b[0]; }
  friend bool operator>=(const Taylor& a, const Taylor& b) noexcept { return a[0] >= b[0]; }

  // sin x and cos x together (the recurrences of the header share one sin/cos of c_0).
  friend void sincos(const Taylor& x, Taylor& s, Taylor& co) noexcept {
    s[0] = std::sin(x[0]);
    co[0] = std::cos(x[0]);
    for (int k = 1; k <= K; ++k) {
      double ss = 0.0, cc = 0.0;
      for (int j = 1; j <= k; ++j) {
        ss += j * x[j] * co[k - j];
        cc += j * x[j] * s[k - j];
      }
      s[k] = ss / k;
      co[k] = -cc / k;
    }
  }
  friend Taylor sin(const Taylor& x) noexcept {
    Taylor s, co;
    sincos(x, s, co);
    return s;
  }
  friend Taylor cos(const Taylor& x) noexcept {
    Taylor s, co;
    sincos(x, s, co);
    return co;
  }
  friend Taylor atan(const Taylor& x) noexcept {
    Taylor r;
    r[0] = std::atan(x[0]);
    if constexpr (K > 0) {
      // w = x' / (1 + x^2) to order K - 1.
      const Taylor p = 1.0 + x * x;
      std::array<double, K> w{};
      const double inv = 1.0 / p[0];
      for (int k = 0; k < K; ++k) {
        double s = (k + 1) * x[k + 1];
        for (int j = 1; j <= k; ++j) s -= p[j] * w[static_cast<std::size_t>(k - j)];
        w[static_cast<std::size_t>(k)] = s * inv;
        r[k + 1] = w[static_cast<std::size_t>(k)] / (k + 1);
      }
    }
    return r;
  }
  friend Taylor sqrt(const Taylor& a) noexcept {
    Taylor r;
    r[0] = std::sqrt(a[0]);
    const double inv = 0.5 / r[0];
    for (int k = 1; k <= K; ++k) {
      double s = a[k];
      for (int j = 1; j < k; ++j) s -= r[j] * r[k - j];
      r[k] = s * inv;
    }
    return r;
  }
  friend Taylor abs(const Taylor& a) noexcept { return a[0] < 0.0 ? -a : a; }
  friend bool isfinite(const Taylor& a) noexcept {
    for (double x : a.c)
      if (!std::isfinite(x)) return false;
    return true;
  }
};

// x0 + x1 t (+ x2 t^2): a state's jet from its value and its first (second) derivative in t.
inline Taylor<1> taylor_jet(double x0, double dx) {
  Taylor<1> r;
  r[0] = x0;
  r[1] = dx;
  return r;
}
inline Taylor<2> taylor_jet(double x0, double dx, double ddx) {
  Taylor<2> r;
  r[0] = x0;
  r[1] = dx;
  r[2] = 0.5 * ddx;
  return r;
}

template <class S>
inline constexpr bool is_taylor = false;
template <int K>
inline constexpr bool is_taylor<Taylor<K>> = true;

}  // namespace monopod::robots

namespace Eigen {
template <int K>
struct NumTraits<monopod::robots::Taylor<K>> : NumTraits<double> {
  using Real = monopod::robots::Taylor<K>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = double;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = K + 1,
    AddCost = K + 1,
    MulCost = (K + 1) * (K + 2) / 2
  };
};
}  // namespace Eigen
