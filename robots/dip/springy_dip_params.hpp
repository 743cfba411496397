// Physical parameters of the springy double inverted pendulum (SpringyDip), in the papers'
// symbols (Gamba & Featherstone, ICRA 2021, Table I). One reflected declaration
// (<monopod/params.hpp>) gives the fields, their units and bounds, set/get by name,
// validation, listing and config files.
//
// Why these bounds: masses, lengths and inertias must be positive for H to be positive
// definite; D = 0 is a legal undamped spring; K > 0 because a zero spring has no static
// balance; g is a positive magnitude (gravity points to -y). Cross-field (in
// validate_relations): a CoM outside its link segment [0, l_i] would contradict the link
// model (link 2 slides inside link 1's line, the hip sits at the top of link 2).
// l3 does not enter the dynamics (only c3 does); it is kept for drawing and completeness.
#pragma once

#include <monopod/params.hpp>
#include <monopod/scalar.hpp>

namespace monopod::robots {

template <class S>
struct SpringyDipParams {
  MONOPOD_PARAMS(SpringyDipParams,
    (S, m1, {}, "kg", positive, "link 1 (foot, lower leg) mass"),
    (S, m2, {}, "kg", positive, "link 2 (upper leg) mass"),
    (S, m3, {}, "kg", positive, "link 3 (torso) mass"),
    (S, l1, {}, "m", positive, "link 1 length"),
    (S, l2, {}, "m", positive, "link 2 length"),
    (S, l3, {}, "m", positive, "link 3 length"),
    (S, c1, {}, "m", non_negative, "link 1 CoM distance from the foot"),
    (S, c2, {}, "m", non_negative, "link 2 CoM distance from its bottom"),
    (S, c3, {}, "m", non_negative, "link 3 CoM distance from the hip"),
    (S, I1, {}, "kg m^2", positive, "link 1 inertia about its CoM"),
    (S, I2, {}, "kg m^2", positive, "link 2 inertia about its CoM"),
    (S, I3, {}, "kg m^2", positive, "link 3 inertia about its CoM"),
    (S, K, {}, "N/m", positive, "leg spring stiffness"),
    (S, D, {}, "N s/m", non_negative, "leg spring damping"),
    (S, g, {}, "m/s^2", positive, "gravitational acceleration (magnitude)"))

  // Throws std::invalid_argument "m1 = -1 (kg), should be > 0" for the first bad value.
  void validate() const { params::validate(*this); }

  // c_i in [0, l_i], named as the user wrote them.
  void validate_relations(const params::Names& n) const {
    const auto within = [&](std::string_view c, const S& cv, std::string_view l, const S& lv) {
      const double x = monopod::value_of(cv), lx = monopod::value_of(lv);
      params::require(*this, n, c, x >= 0.0 && x <= lx,
                      "in [0, " + n(l) + " = " + params::format_number(lx) + "]");
    };
    within("c1", c1, "l1", l1);
    within("c2", c2, "l2", l2);
    within("c3", c3, "l3", l3);
  }

  // Same parameters in another scalar type (e.g. a dual number for derivatives).
  template <class T>
  [[nodiscard]] SpringyDipParams<T> cast() const {
    return {T(m1), T(m2), T(m3), T(l1), T(l2), T(l3), T(c1), T(c2), T(c3),
            T(I1), T(I2), T(I3), T(K),  T(D),  T(g)};
  }
};

}  // namespace monopod::robots
