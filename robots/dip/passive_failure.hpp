// PassiveFailurePlant<Model>: the contact plant of any robot model whose passive force on one
// joint (a spring-damper) fails once: the first time the joint coordinate crosses a limit it
// drops to a fraction of its value, for good. Generic over the model concept
// (robots/model.hpp): what fails is the row `dof` of passive_forces(q, v).
//
// Hybrid runner pattern (include/monopod/hybrid.hpp): a parameter that jumps is a state
// component with zero derivative, changed by a reset. The state is
//     x = (x_contact, s),  x_contact = (q, v, w) of ContactPlant<Model>,  s' = 0,
// s the factor on the failing row (1 intact, `fraction` after the failure), and the equations
// of motion are the contact plant's with that row scaled:
//     H v' + C = B u + S(s) tau_p + sum_i J_i^T f_i,   S(s) = diag(1, .., s (row dof), .., 1).
// Mode 0: intact; mode 1: failed. The guard "spring_failure" (g = q_dof - limit, direction
// `direction`, watched in mode 0 only) has the reset s = fraction, mode = 1: located on the
// integrator's step like any guard, reported with its time and state before and after.
// While s == 1 the model's own fast forward dynamics is used; after the failure that of the
// failed model when one is given (checked at construction to be the same model with the row
// scaled), else the generic LDL^T solve with the scaled row (generic_forward_dynamics' formula).
// For the DIP (SpringyDip) the failing row is the leg spring, dof = 3 (q2), limit -0.07 m
// (70 mm compression), direction falling: stiffness and damping both drop to `fraction`.
//
// Ports: inputs as ContactPlant<Model>; outputs ContactPlant<Model>'s plus sig::passive_scale
// (s). No direct feedthrough. Guards: the contact plant's (touchdown, liftoff witnesses) and
// spring_failure. energy() is not offered: the model's potential energy would still hold
// the unscaled spring. No allocation; all member functions const.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include <Eigen/Core>

#include <monopod/bus.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/model.hpp>
#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(passive_scale, "-", "factor on the failing joint's passive force (1 intact)");
}  // namespace tag
namespace sig {
using passive_scale = signal<tag::passive_scale, 1>;
}  // namespace sig
}  // namespace monopod

namespace monopod::robots {

namespace passive_failure_detail {
template <class List, class X>
struct append;
template <class... A, class X>
struct append<signals<A...>, X> {
  using type = signals<A..., X>;
};
}  // namespace passive_failure_detail

// Where and how the passive force fails.
struct PassiveFailure {
  int dof = 3;            // row of q, v and passive_forces that fails (SpringyDip: q2)
  double limit = -0.07;   // joint coordinate at which it fails [m or rad] (q2 = -70 mm)
  integrators::Direction direction = integrators::Direction::falling;  // q_dof falls through limit
  double fraction = 0.5;  // the passive force is multiplied by this from the failure on
  bool enabled = true;    // false: the guard never fires (an intact reference run)

  template <class Model>
  void validate() const {
    if (dof < 0 || dof >= Model::nv)
      throw std::invalid_argument("dof = " + std::to_string(dof) + ", should be in [0, " + std::to_string(Model::nv) +
                                  ")");
    if (!std::isfinite(limit)) throw std::invalid_argument("limit = " + std::to_string(limit) + ", should be finite");
    if (!(fraction >= 0.0) || !std::isfinite(fraction))
      throw std::invalid_argument("fraction = " + std::to_string(fraction) + ", should be finite and >= 0");
  }
};

template <class Model>
class PassiveFailurePlant {
 public:
  using inner_type = ContactPlant<Model>;
  using model_type = Model;
  using scalar = typename inner_type::scalar;
  using S = scalar;
  static constexpr int nq = inner_type::nq, nv = inner_type::nv, nu = inner_type::nu;
  static constexpr int contact_points = inner_type::contact_points;
  static constexpr int inner_size = inner_type::state_size;
  static constexpr int state_size = inner_size + 1;
  static constexpr int scale_index = inner_size;  // x(scale_index) = s
  using inputs = typename inner_type::inputs;
  using outputs = typename passive_failure_detail::append<typename inner_type::outputs, sig::passive_scale>::type;
  using vector = Eigen::Matrix<S, state_size, 1>;
  using inner_vector = typename inner_type::vector;
  using qvector = typename inner_type::qvector;
  using vvector = typename inner_type::vvector;

  PassiveFailurePlant(Model model, contact::Compliant ground, const PassiveFailure& failure)
      : inner_{std::move(model), ground}, failure_{failure} {
    failure_.template validate<Model>();
  }
  // With the failed robot as a model of its own (e.g. a SpringyDip with K and D scaled by the
  // fraction): its fast forward dynamics is used while s == fraction. It must be the intact
  // model with row dof of passive_forces scaled by the fraction, and nothing else changed:
  // checked here at a few states (H, C and every passive row), else std::invalid_argument.
  PassiveFailurePlant(Model model, Model failed, contact::Compliant ground, const PassiveFailure& failure)
      : PassiveFailurePlant(std::move(model), ground, failure) {
    const Model& m = inner_.model();
    for (int k = 0; k < 4; ++k) {
      qvector q;
      vvector v;
      for (int i = 0; i < nq; ++i) q(i) = S(0.1 * (i + 1) * (k + 1) * (k % 2 == 0 ? 1 : -1) / nq);
      for (int i = 0; i < nv; ++i) v(i) = S(0.3 * (k + 1) - 0.2 * i);
      vvector want = m.passive_forces(q, v);
      want(failure_.dof) *= S(failure_.fraction);
      const auto close = [](const auto& a, const auto& b) {
        return monopod::value_of((a - b).cwiseAbs().maxCoeff()) <= 1e-12 * (1.0 + monopod::value_of(b.cwiseAbs().maxCoeff()));
      };
      if (!close(failed.passive_forces(q, v), want) || !close(failed.mass_matrix(q), m.mass_matrix(q)) ||
          !close(failed.bias(q, v), m.bias(q, v)))
        throw std::invalid_argument("failed model: should be the model with passive row dof = " +
                                    std::to_string(failure_.dof) + " scaled by fraction = " +
                                    std::to_string(failure_.fraction) + " and nothing else changed");
    }
    failed_.emplace(std::move(failed), ground);
  }

  const inner_type& contact_plant() const noexcept { return inner_; }
  const Model& model() const noexcept { return inner_.model(); }
  const Model& robot() const noexcept { return inner_.model(); }
  const contact::Compliant& ground() const noexcept { return inner_.ground(); }
  const PassiveFailure& failure() const noexcept { return failure_; }

  // Intact state from the contact plant's pieces: s = 1.
  static vector pack(const qvector& q, const vvector& v,
                     const typename inner_type::tangential_vector& w = inner_type::tangential_vector::Zero()) {
    vector x;
    x << inner_type::pack(q, v, w), S(1);
    return x;
  }
  static vector pack(const inner_vector& xc, const S& s = S(1)) {
    vector x;
    x << xc, s;
    return x;
  }
  static auto contact_state(const vector& x) { return x.template head<inner_size>(); }
  static auto positions(const vector& x) { return x.template head<nq>(); }
  static auto velocities(const vector& x) { return x.template segment<nv>(nq); }
  static S scale(const vector& x) { return x(scale_index); }

  template <class In>
  void derivative(S t, const vector& x, const In& in, vector& dx) const {
    const inner_vector xc = contact_state(x);
    const S s = scale(x);
    if (s == S(1) || (failed_ && s == S(failure_.fraction))) {
      inner_vector dxc;
      (s == S(1) ? inner_ : *failed_).derivative(t, xc, in, dxc);
      dx.template head<inner_size>() = dxc;
    } else {
      const auto c = inner_.contact_state(xc);
      const Model& m = inner_.model();
      Eigen::Matrix<S, nu, 1> u;
      if constexpr (nu == 1) {
        u(0) = S(get<typename inner_type::actuation_signal>(in));
      } else {
        u = get<typename inner_type::actuation_signal>(in).template cast<S>();
      }
      vvector tau_p = m.passive_forces(c.q, c.v);
      tau_p(failure_.dof) *= s;
      vvector tau = m.actuation() * u + tau_p - m.bias(c.q, c.v);
      for (int i = 0; i < contact_points; ++i) tau += m.contact_jacobian(c.q, i).transpose() * c.f.col(i);
      dx.template head<nq>() = c.v;
      dx.template segment<nv>(nq) = detail::ldlt_solve<S, nv>(m.mass_matrix(c.q), tau);
      dx.template segment<contact_points>(nq + nv) = c.dw;
    }
    dx(scale_index) = S(0);
  }

  template <class Out>
  void output(S t, const vector& x, Out& y) const {
    inner_.output(t, contact_state(x).eval(), y);
    get<sig::passive_scale>(y) = scale(x);
  }

  // The failure guard: g = q_dof - limit in the failure's direction, watched in mode 0.
  struct FailureGuard {
    static constexpr const char* name = "spring_failure";
    // value() is signed so that the crossing in the failure's direction is a rising one
    static constexpr integrators::Direction direction = integrators::Direction::rising;
    PassiveFailure f;
    double value(double /*t*/, const vector& x, int /*mode*/) const {
      const double g = monopod::value_of(x(f.dof)) - f.limit;
      return f.direction == integrators::Direction::falling ? -g : g;
    }
    bool active(int mode) const { return f.enabled && mode == 0; }
    void reset(double /*t*/, vector& x, int& mode) const {
      x(scale_index) = S(f.fraction);
      mode = 1;
    }
  };

  // The contact plant's guards, seen through the augmented state.
  template <class G>
  struct Forwarded {
    static constexpr const char* name = G::name;
    static constexpr integrators::Direction direction = G::direction;
    G g;
    double value(double t, const vector& x) const { return g.value(t, contact_state(x).eval()); }
  };

  auto guards() const {
    return std::tuple_cat(forward(inner_.guards(), std::make_index_sequence<std::tuple_size_v<decltype(inner_.guards())>>{}),
                          std::make_tuple(FailureGuard{failure_}));
  }

 private:
  template <class Tuple, std::size_t... I>
  static auto forward(const Tuple& t, std::index_sequence<I...>) {
    return std::make_tuple(Forwarded<std::tuple_element_t<I, Tuple>>{std::get<I>(t)}...);
  }

  inner_type inner_;
  PassiveFailure failure_;
  std::optional<inner_type> failed_;  // the failed robot's contact plant, when given
};

}  // namespace monopod::robots
