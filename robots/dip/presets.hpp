// Named parameter sets for SpringyDip, from the two Gamba papers.
//
//   icra2021     Gamba & Featherstone, ICRA 2021, Table I, K = 2000 N/m, D = 15 N s/m.
//                The inertias are used as printed: they are NOT thin-rod values
//                (a 0.2 kg, 0.2 m rod would have 6.7e-4 kg m^2, Table I says 2.7e-3).
//   hosm         Gamba, Leite & Featherstone (HOSM observer paper): thin uniform rods,
//                m 0.2/0.5/2.0 kg, l 0.2/0.3/0.5 m, c = l/2, I = m l^2 / 12,
//                K = 2000 N/m, D = 16 N s/m.
//   hosm-failed  the same robot after the spring "failure" of that paper: K = 1000, D = 8.
// All use g = 9.81 m/s^2. by_name() accepts the names above (and "hosm_failed").
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <string_view>

#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::robots::presets {

template <class S = double>
[[nodiscard]] SpringyDipParams<S> icra2021() {
  SpringyDipParams<S> p{};
  p.m1 = S(0.2);   p.m2 = S(0.3);    p.m3 = S(2.0);
  p.l1 = S(0.2);   p.l2 = S(0.3);    p.l3 = S(0.5);
  p.c1 = S(0.1);   p.c2 = S(0.15);   p.c3 = S(0.33);
  p.I1 = S(0.0027); p.I2 = S(0.0150); p.I3 = S(0.0800);
  p.K = S(2000.0); p.D = S(15.0);
  p.g = S(9.81);
  return p;
}

template <class S = double>
[[nodiscard]] SpringyDipParams<S> hosm() {
  SpringyDipParams<S> p{};
  p.m1 = S(0.2); p.m2 = S(0.5); p.m3 = S(2.0);
  p.l1 = S(0.2); p.l2 = S(0.3); p.l3 = S(0.5);
  p.c1 = p.l1 / S(2); p.c2 = p.l2 / S(2); p.c3 = p.l3 / S(2);
  p.I1 = p.m1 * p.l1 * p.l1 / S(12);
  p.I2 = p.m2 * p.l2 * p.l2 / S(12);
  p.I3 = p.m3 * p.l3 * p.l3 / S(12);
  p.K = S(2000.0); p.D = S(16.0);
  p.g = S(9.81);
  return p;
}

template <class S = double>
[[nodiscard]] SpringyDipParams<S> hosm_failed() {
  SpringyDipParams<S> p = hosm<S>();
  p.K = S(1000.0);
  p.D = S(8.0);
  return p;
}

inline constexpr std::array<std::string_view, 3> names{"icra2021", "hosm", "hosm-failed"};

template <class S = double>
[[nodiscard]] SpringyDipParams<S> by_name(std::string_view name) {
  if (name == "icra2021") return icra2021<S>();
  if (name == "hosm") return hosm<S>();
  if (name == "hosm-failed" || name == "hosm_failed") return hosm_failed<S>();
  throw std::invalid_argument("unknown preset '" + std::string(name) +
                              "', accepted: icra2021, hosm, hosm-failed");
}

}  // namespace monopod::robots::presets
