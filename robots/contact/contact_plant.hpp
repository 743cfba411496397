// ContactPlant<Model>: any robot model (robots/model.hpp) with a free (floating) base on
// compliant ground, as a plant block for the closed-loop runner.
//
// State x = (q, v, w), size nq + nv + nc, nc = Model::contact_points: q the generalised
// coordinates, v = q' (nq == nv is required), w_i [m] the tangential deformation of the
// ground under contact point i (robots/contact/compliant.hpp). Planar, x right, y up,
// gravity -y, ground y = 0.
//   q' = v
//   H(q) v' + C(q, v) = B u + tau_p(q, v) + sum_i J_i(q)^T f_i
//   f_i = (ft, fn) of the compliant contact at p_i = contact_position(q, i), with velocity
//         J_i v and deformation w_i; w_i' from the same law.
// The model's own forward_dynamics is used when it has one (SpringyDip, RigidDip), else the
// generic LDL^T of H (robots::forward_dynamics).
//
// Ports (no direct feedthrough: the contact forces depend on the state only):
//   in   Model::actuation_signal  size nu   the actuator inputs u (DIP family: sig::tau3)
//   out  Model::sensor_signals              written by model.sense(q, v, F, y), F the 2 x nc
//                                           contact forces (DIP family: sig::q<n>, sig::dq<n>,
//                                           sig::foot, sig::foot_force)
//
// Guards, for a hybrid runner (witnesses only: no reset map, the contact law is continuous):
// guards() returns a std::tuple with, per contact point i, a touchdown guard (direction
// falling) and a lift-off guard (direction rising) on the point's height y [m], named
// "touchdown"/"liftoff" for point 0 and "touchdown<i>"/"liftoff<i>" for i = 1..3. Each has
//   static constexpr const char* name;  static constexpr integrators::Direction direction;
//   double value(double t, const vector& x) const;
// Lift-off is where the point rises through y = 0; the compliant normal force may reach zero
// slightly before (when Kn d + Dn d' <= 0 at d > 0), see robots/contact/compliant.hpp.
//
// No allocation; all member functions const.
#pragma once

#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <monopod/bus.hpp>
#include <monopod/robots/contact/compliant.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/robots/model.hpp>
#include <monopod/scalar.hpp>

namespace monopod::robots {

namespace detail {
inline constexpr std::array<const char*, 4> touchdown_names{"touchdown", "touchdown1", "touchdown2",
                                                            "touchdown3"};
inline constexpr std::array<const char*, 4> liftoff_names{"liftoff", "liftoff1", "liftoff2", "liftoff3"};
}  // namespace detail

template <class Model>
class ContactPlant {
  static constexpr bool model_ok = check_contact_plant_model<Model>();  // concepts.hpp

 public:
  using model_type = Model;
  using scalar = typename Model::Scalar;
  using S = scalar;
  static constexpr int nq = Model::nq;
  static constexpr int nv = Model::nv;
  static constexpr int nu = Model::nu;
  static constexpr int contact_points = Model::contact_points;
  static constexpr int dofs = nv;  // generalised velocities
  static constexpr int state_size = nq + nv + contact_points;
  using actuation_signal = typename Model::actuation_signal;
  using inputs = signals<actuation_signal>;
  using outputs = typename Model::sensor_signals;
  using vector = Eigen::Matrix<S, state_size, 1>;
  using qvector = Eigen::Matrix<S, nq, 1>;
  using vvector = Eigen::Matrix<S, nv, 1>;
  using uvector = Eigen::Matrix<S, nu, 1>;
  using tangential_vector = Eigen::Matrix<S, contact_points, 1>;
  using forces = Eigen::Matrix<S, 2, contact_points>;  // column i: (fx, fy) on point i [N]

  ContactPlant(Model model, contact::Compliant ground) : model_{std::move(model)}, ground_{ground} {}

  const Model& model() const noexcept { return model_; }
  const Model& robot() const noexcept { return model_; }
  const contact::Compliant& ground() const noexcept { return ground_; }

  // Packs a state from q, v and the contact deformations w (zero by default).
  static vector pack(const qvector& q, const vvector& v, const tangential_vector& w = tangential_vector::Zero()) {
    vector x;
    x << q, v, w;
    return x;
  }
  static vector pack(const qvector& q, const vvector& v, const S& w)
    requires(contact_points == 1)
  {
    return pack(q, v, tangential_vector::Constant(w));
  }
  // The state's columns for logs (events.csv): the model's coordinates and their rates,
  // then w_i [m], the tangential contact deformation of point i.
  static std::vector<column> state_columns()
    requires model_names_coordinates<Model>
  {
    auto c = coordinate_columns<Model>();
    for (int i = 0; i < contact_points; ++i) {
      std::string name = "w";  // not "w" + to_string(i): GCC 12 warns falsely (-Wrestrict) on it
      name += std::to_string(i);
      c.push_back({std::move(name), "m"});
    }
    return c;
  }
  static auto positions(const vector& x) { return x.template head<nq>(); }
  static auto velocities(const vector& x) { return x.template segment<nv>(nq); }
  static auto tangential(const vector& x) { return x.template tail<contact_points>(); }

  // The compliant contact at point i.
  contact::ContactForce<S> contact_force(const vector& x, int i = 0) const {
    const qvector q = positions(x);
    const vvector v = velocities(x);
    return contact_at(q, v, x(nq + nv + i), i);
  }

  // All contact forces (2 x nc) and the deformation rates w'.
  void contact_forces(const qvector& q, const vvector& v, const tangential_vector& w, forces& f,
                      tangential_vector& dw) const {
    for (int i = 0; i < contact_points; ++i) {
      const auto c = contact_at(q, v, w(i), i);
      f(0, i) = c.fx;
      f(1, i) = c.fy;
      dw(i) = c.du;
    }
  }

  // q, v, the contact forces and the deformation rates at x: what both derivative and
  // output need.
  struct Contact {
    qvector q;
    vvector v;
    forces f;
    tangential_vector dw;
  };
  Contact contact_state(const vector& x) const {
    Contact c{positions(x), velocities(x), forces{}, tangential_vector{}};
    contact_forces(c.q, c.v, tangential(x), c.f, c.dw);
    return c;
  }

  template <class In>
  void derivative(S, const vector& x, const In& in, vector& dx) const {
    if constexpr (model_ok) {
      const Contact c = contact_state(x);
      dx.template head<nq>() = c.v;
      dx.template segment<nv>(nq) = robots::forward_dynamics(model_, c.q, c.v, input_vector(in), c.f);
      dx.template tail<contact_points>() = c.dw;
    }
  }

  template <class Out>
  void output(S, const vector& x, Out& y) const {
    if constexpr (model_ok) {
      const Contact c = contact_state(x);
      model_.sense(c.q, c.v, c.f, y);
    }
  }

  // Total mechanical energy T + V [J] (kinetic, gravity, the model's springs); the contact's
  // elastic energy is not included.
  S energy(const vector& x) const {
    const qvector q = positions(x);
    const vvector v = velocities(x);
    return model_.kinetic_energy(q, v) + model_.potential_energy(q);
  }

  // A guard on the height y [m] of contact point I (see the header comment).
  template <int I, bool Touchdown>
  struct ContactGuard {
    static_assert(I >= 0 && I < 4, "monopod: contact plant: guards are named for contact points 0..3");
    static constexpr const char* name = Touchdown ? detail::touchdown_names[I] : detail::liftoff_names[I];
    static constexpr integrators::Direction direction =
        Touchdown ? integrators::Direction::falling : integrators::Direction::rising;
    static constexpr int contact_point = I;
    Model model;
    double value(double /*t*/, const vector& x) const {
      return monopod::value_of(model.contact_position(positions(x), I)(1));
    }
  };

  // (touchdown, liftoff) of point 0, then of point 1, ...
  auto guards() const { return guards_of(std::make_integer_sequence<int, contact_points>{}); }

 private:
  contact::ContactForce<S> contact_at(const qvector& q, const vvector& v, const S& w, int i) const {
    const Eigen::Matrix<S, 2, 1> p = model_.contact_position(q, i);
    const Eigen::Matrix<S, 2, 1> pv = model_.contact_jacobian(q, i) * v;
    return ground_.force(p(1), pv(0), pv(1), w);
  }

  template <class In>
  static uvector input_vector(const In& in) {
    if constexpr (nu == 1) {
      uvector u;
      u(0) = S(get<actuation_signal>(in));
      return u;
    } else {
      return get<actuation_signal>(in).template cast<S>();
    }
  }

  template <int... I>
  auto guards_of(std::integer_sequence<int, I...>) const {
    return std::tuple_cat(std::make_tuple(ContactGuard<I, true>{model_}, ContactGuard<I, false>{model_})...);
  }

  Model model_;
  contact::Compliant ground_;
};

template <class Model>
ContactPlant(Model, contact::Compliant) -> ContactPlant<Model>;

}  // namespace monopod::robots
