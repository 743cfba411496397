// The concepts of monopod, each with its readable check: what a block, a plant, a robot
// model, the model of a contact plant and a stepper must provide.
//
// Each concept is the conjunction of named requirements; its check_...<T>() asserts them
// at the entry point that needs the concept (Chain, ClosedLoop, ContactPlant), the first
// missing member as one line ("monopod: block concept: a block must declare `using scalar
// = S;`") with the offending type named in the note (check::block_declares_scalar<B>).
//
//   Block               block concept (the members are described in block.hpp)   check_block<B>()
//   Plant               plant concept (plant.hpp, hybrid.hpp)                   check_plant<P>()
//   robots::RobotModel  robot model (robots/model.hpp: the equations of motion)  robots::check_robot_model<M>()
//   robots::ContactPlantModel
//                       a robot model a contact plant can simulate: nq == nv, an
//                       actuation signal, sensor signals and sense(q, v, F, y)   robots::check_contact_plant_model<M>()
//   integrators::System a right-hand side f(t, x, dxdt)                         integrators::detail::check_system<F, N, S>()
//   integrators::Stepper, FixedStepper, AdaptiveStepper, DenseOutputStepper
//                       what the closed-loop runner steps with                  integrators::check_stepper<I, X>()
//
// A stepper (integrators/stepper.hpp) has `StepStatus step(f, t, x, arg)`: for a fixed-step
// one arg is the step h (it takes exactly that step), for an adaptive one (declaring
// `static constexpr bool adaptive = true`) arg is the time it must not step past (it takes
// one accepted step of its own size). A stepper with dense output also keeps the record
// of its last step, `last_step()` (the end points and derivatives of a cubic Hermite
// interpolant), on which the runner locates events.
#pragma once

#include <concepts>
#include <cstddef>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/bus.hpp>
#include <monopod/integrators/step_status.hpp>
#include <monopod/types.hpp>

namespace monopod {

// ============================================================================ block
template <class B>
concept HasPorts = requires {
  typename B::inputs;
  typename B::outputs;
};
template <class B>
concept Block = HasPorts<B> && requires(const B& b) {
  typename B::scalar;
  typename B::state;
  { B::direct_feedthrough } -> std::convertible_to<bool>;
  { b.initial_state() } -> std::same_as<typename B::state>;
};

// A block with discrete state: update(state&, in, t, dt), one tick.
template <class B, class In>
concept HasUpdate = requires(const B& b, typename B::state& s, const In& in, double t) {
  b.update(s, in, t, t);
};

// The size of a block's continuous state (0 without one; block.hpp).
template <class B>
constexpr int continuous_size_of() {
  if constexpr (requires { B::continuous_size; }) {
    return B::continuous_size;
  } else {
    return 0;
  }
}

namespace check {
template <class B>
struct block_declares_scalar { static constexpr bool value = false; };
template <class B>
struct block_declares_state { static constexpr bool value = false; };
template <class B>
struct block_declares_direct_feedthrough { static constexpr bool value = false; };
template <class B>
struct block_has_initial_state { static constexpr bool value = false; };
template <class B>
struct block_has_continuous_interface { static constexpr bool value = false; };
}  // namespace check

template <class B>
constexpr bool check_block() {
  if constexpr (!requires { typename B::scalar; }) {
    static_assert(check::block_declares_scalar<B>::value,
                  "monopod: block concept: a block must declare `using scalar = S;`");
    return false;
  } else if constexpr (!requires { typename B::state; }) {
    static_assert(check::block_declares_state<B>::value,
                  "monopod: block concept: a block must declare `struct state {...};` (may be empty)");
    return false;
  } else if constexpr (!requires { { B::direct_feedthrough } -> std::convertible_to<bool>; }) {
    static_assert(check::block_declares_direct_feedthrough<B>::value,
                  "monopod: block concept: a block must declare `static constexpr bool direct_feedthrough`");
    return false;
  } else if constexpr (!requires(const B& b) { { b.initial_state() } -> std::same_as<typename B::state>; }) {
    static_assert(check::block_has_initial_state<B>::value,
                  "monopod: block concept: a block must have `state initial_state() const`");
    return false;
  } else if constexpr (continuous_size_of<B>() > 0 &&
                       !requires(const B& b) {
                         { b.initial_continuous() } -> std::convertible_to<Eigen::Matrix<typename B::scalar, continuous_size_of<B>(), 1>>;
                       }) {
    static_assert(check::block_has_continuous_interface<B>::value,
                  "monopod: block concept: a block with continuous_size > 0 must have initial_continuous(), "
                  "output(s, z, in, out, t) and derivative(s, z, in, dz, t)");
    return false;
  } else {
    return true;
  }
}

// ============================================================================ plant
template <class P>
concept Plant = requires {
  typename P::scalar;
  typename P::inputs;
  typename P::outputs;
  { P::state_size } -> std::convertible_to<int>;
};

namespace check {
template <class P>
struct plant_declares_scalar { static constexpr bool value = false; };
template <class P>
struct plant_declares_ports { static constexpr bool value = false; };
template <class P>
struct plant_declares_state_size { static constexpr bool value = false; };
}  // namespace check

// P::state_size, or 0 for a type that does not declare it: what loops size themselves with,
// so that a plant failing check_plant<P>() gives that one error and not one per use.
template <class P>
inline constexpr int plant_state_size = [] {
  if constexpr (requires { { P::state_size } -> std::convertible_to<int>; }) {
    return static_cast<int>(P::state_size);
  } else {
    return 0;
  }
}();

template <class P>
constexpr bool check_plant() {
  if constexpr (!requires { typename P::scalar; }) {
    static_assert(check::plant_declares_scalar<P>::value,
                  "monopod: plant concept: a plant must declare `using scalar = S;`");
    return false;
  } else if constexpr (!HasPorts<P>) {
    static_assert(check::plant_declares_ports<P>::value,
                  "monopod: plant concept: a plant must declare `using inputs = signals<...>;` and "
                  "`using outputs = signals<...>;`");
    return false;
  } else if constexpr (!requires { { P::state_size } -> std::convertible_to<int>; }) {
    static_assert(check::plant_declares_state_size<P>::value,
                  "monopod: plant concept: a plant must declare `static constexpr int state_size`");
    return false;
  } else {
    return true;
  }
}

}  // namespace monopod

namespace monopod::robots {

// ============================================================================ robot model
template <class M>
using model_config_t = Eigen::Matrix<typename M::Scalar, M::nq, 1>;
template <class M>
using model_velocity_t = Eigen::Matrix<typename M::Scalar, M::nv, 1>;
template <class M>
using model_input_t = Eigen::Matrix<typename M::Scalar, M::nu, 1>;
// Contact forces, one column (fx, fy) [N] per contact point.
template <class M>
using model_contact_forces_t = Eigen::Matrix<typename M::Scalar, 2, M::contact_points>;

template <class M>
concept model_has_sizes = requires {
  typename M::Scalar;
  requires std::same_as<std::remove_cv_t<decltype(M::nq)>, int>;
  requires std::same_as<std::remove_cv_t<decltype(M::nv)>, int>;
  requires std::same_as<std::remove_cv_t<decltype(M::nu)>, int>;
  requires M::nq >= 0 && M::nv >= 0 && M::nu >= 0;
};

template <class M>
concept model_has_mass_matrix = requires(const M& m, const model_config_t<M>& q) {
  { m.mass_matrix(q) } -> std::convertible_to<Eigen::Matrix<typename M::Scalar, M::nv, M::nv>>;
};

template <class M>
concept model_has_bias = requires(const M& m, const model_config_t<M>& q, const model_velocity_t<M>& v) {
  { m.bias(q, v) } -> std::convertible_to<model_velocity_t<M>>;
};

template <class M>
concept model_has_passive_forces =
    requires(const M& m, const model_config_t<M>& q, const model_velocity_t<M>& v) {
      { m.passive_forces(q, v) } -> std::convertible_to<model_velocity_t<M>>;
    };

template <class M>
concept model_has_actuation = requires(const M& m) {
  { m.actuation() } -> std::convertible_to<Eigen::Matrix<typename M::Scalar, M::nv, M::nu>>;
};

template <class M>
concept model_has_contact_points = requires(const M& m, const model_config_t<M>& q, int i) {
  requires std::same_as<std::remove_cv_t<decltype(M::contact_points)>, int>;
  requires M::contact_points >= 0;
  { m.contact_position(q, i) } -> std::convertible_to<Eigen::Matrix<typename M::Scalar, 2, 1>>;
  { m.contact_jacobian(q, i) } -> std::convertible_to<Eigen::Matrix<typename M::Scalar, 2, M::nv>>;
};

template <class M>
concept model_has_com = requires(const M& m, const model_config_t<M>& q) {
  { m.com(q) } -> std::convertible_to<Eigen::Matrix<typename M::Scalar, 2, 1>>;
};

template <class M>
concept model_has_energies =
    requires(const M& m, const model_config_t<M>& q, const model_velocity_t<M>& v) {
      { m.kinetic_energy(q, v) } -> std::convertible_to<typename M::Scalar>;
      { m.potential_energy(q) } -> std::convertible_to<typename M::Scalar>;
    };

// Optional: the model's own forward dynamics (robots::forward_dynamics uses it when present).
template <class M>
concept model_has_forward_dynamics =
    requires(const M& m, const model_config_t<M>& q, const model_velocity_t<M>& v,
             const model_input_t<M>& u, const model_contact_forces_t<M>& f) {
      { m.forward_dynamics(q, v, u, f) } -> std::convertible_to<model_velocity_t<M>>;
    };

// Optional: the name and SI unit of each coordinate (`static constexpr std::array<part, nq>
// coordinates`), from which a plant names the columns of its state.
template <class M>
concept model_names_coordinates = requires {
  requires M::coordinates.size() == static_cast<std::size_t>(M::nq);
  { M::coordinates[0].name } -> std::convertible_to<const char*>;
};

template <class M>
concept RobotModel = model_has_sizes<M> && model_has_mass_matrix<M> && model_has_bias<M> &&
                     model_has_passive_forces<M> && model_has_actuation<M> &&
                     model_has_contact_points<M> && model_has_com<M> && model_has_energies<M>;

// The first missing requirement as one line; the sizes first because every other check is
// phrased in them. Returns RobotModel<M>.
template <class M>
consteval bool check_robot_model() {
  if constexpr (!model_has_sizes<M>) {
    static_assert(model_has_sizes<M>,
                  "monopod: robot model: missing Scalar or static constexpr int nq, nv, nu (>= 0)");
    return false;
  } else if constexpr (!model_has_mass_matrix<M>) {
    static_assert(model_has_mass_matrix<M>, "monopod: robot model: missing mass_matrix(q)");
    return false;
  } else if constexpr (!model_has_bias<M>) {
    static_assert(model_has_bias<M>, "monopod: robot model: missing bias(q, v)");
    return false;
  } else if constexpr (!model_has_passive_forces<M>) {
    static_assert(model_has_passive_forces<M>, "monopod: robot model: missing passive_forces(q, v)");
    return false;
  } else if constexpr (!model_has_actuation<M>) {
    static_assert(model_has_actuation<M>, "monopod: robot model: missing actuation() (nv x nu)");
    return false;
  } else if constexpr (!model_has_contact_points<M>) {
    static_assert(model_has_contact_points<M>,
                  "monopod: robot model: missing contact_points, contact_position(q, i) or contact_jacobian(q, i)");
    return false;
  } else if constexpr (!model_has_com<M>) {
    static_assert(model_has_com<M>, "monopod: robot model: missing com(q)");
    return false;
  } else {
    static_assert(model_has_energies<M>,
                  "monopod: robot model: missing kinetic_energy(q, v) or potential_energy(q)");
    return RobotModel<M>;
  }
}

// ============================================================================ contact plant model
// What ContactPlant (robots/contact/contact_plant.hpp) needs of a robot model beyond the
// model concept: q' = v (nq == nv), the signal its actuator inputs u arrive on, and the
// signals it writes from (q, v, F) with sense(q, v, F, y), F the 2 x contact_points forces.
template <class M>
concept model_has_actuation_signal = requires { typename M::actuation_signal; } &&
                                     (M::actuation_signal::size == M::nu);
template <class M>
concept model_has_sensor_signals = requires { typename M::sensor_signals; };

// sense() is asked to write through a port view onto a bus of exactly its sensor signals,
// the narrowest view a plant may hand it.
template <class M>
using sensor_view_t = port_view<M, bus_of<typename M::Scalar, typename M::sensor_signals>,
                                typename M::sensor_signals, true>;
template <class M>
concept model_senses = model_has_sensor_signals<M> &&
                       requires(const M& m, const model_config_t<M>& q, const model_velocity_t<M>& v,
                                const model_contact_forces_t<M>& f, sensor_view_t<M>& y) {
                         m.sense(q, v, f, y);
                       };

template <class M>
concept ContactPlantModel = RobotModel<M> && (M::nq == M::nv) && model_has_actuation_signal<M> &&
                            model_has_sensor_signals<M> && model_senses<M>;

// The robot model check, then one line for the first missing contact-plant member.
template <class M>
consteval bool check_contact_plant_model() {
  if constexpr (!check_robot_model<M>()) {
    return false;
  } else if constexpr (M::nq != M::nv) {
    static_assert(M::nq == M::nv, "monopod: contact plant: the model needs nq == nv (q' = v)");
    return false;
  } else if constexpr (!model_has_actuation_signal<M>) {
    static_assert(model_has_actuation_signal<M>,
                  "monopod: contact plant: the model needs using actuation_signal = a signal of size nu");
    return false;
  } else if constexpr (!model_has_sensor_signals<M>) {
    static_assert(model_has_sensor_signals<M>,
                  "monopod: contact plant: the model needs using sensor_signals = signals<...> and sense(q, v, F, y)");
    return false;
  } else {
    static_assert(model_senses<M>,
                  "monopod: contact plant: the model needs sense(q, v, F, y) writing its sensor_signals "
                  "(F: 2 x contact_points forces, y: a port view)");
    return model_senses<M>;
  }
}

}  // namespace monopod::robots

namespace monopod::integrators {

// ============================================================================ system
// A right-hand side: f(S t, const Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, 1>& dxdt).
template <class F, int N, class S>
concept System = std::invocable<F&, S, const Eigen::Matrix<S, N, 1>&, Eigen::Matrix<S, N, 1>&>;

// Optional analytic Jacobian: f.jacobian(t, x, J) writes df/dx.
template <class F, int N, class S>
concept HasJacobian = requires(F& f, S t, const Eigen::Matrix<S, N, 1>& x,
                               Eigen::Matrix<S, N, N>& J) { f.jacobian(t, x, J); };

namespace detail {
// The one concept check at every public step function, as one readable line.
template <class F, int N, class S>
constexpr void check_system() {
  static_assert(System<F, N, S>,
                "monopod::integrators: the system must be callable as f(S t, const "
                "Eigen::Matrix<S,N,1>& x, Eigen::Matrix<S,N,1>& dxdt) with the stepper's N and S");
}

template <int N, class S>
constexpr void check_size() {
  static_assert(N > 0, "monopod::integrators: the state size N must be a positive compile-time "
                       "constant (no Eigen::Dynamic)");
}

// The system a stepper concept is checked with: what the runner passes has this signature.
template <class X>
struct probe_system {
  void operator()(double, const X&, X&) const;
};
}  // namespace detail

// ============================================================================ stepper
template <class I, class X>
concept Stepper = requires(I& i, detail::probe_system<X>& f, double& t, X& x, double h) {
  { i.step(f, t, x, h) } -> std::same_as<StepStatus>;
};

// step(f, t, x, t_limit): one accepted step of the stepper's own size, never past t_limit.
template <class I, class X>
concept AdaptiveStepper = Stepper<I, X> && requires {
  requires static_cast<bool>(I::adaptive);
};

// step(f, t, x, h): exactly one step of size h.
template <class I, class X>
concept FixedStepper = Stepper<I, X> && !AdaptiveStepper<I, X>;

// The last accepted step as a StepRecord (end points, derivatives: a cubic Hermite
// interpolant), for event location.
template <class I>
concept DenseOutputStepper = requires(const I& i) {
  { i.last_step().interpolate(i.last_step().t0) };
  { i.last_step().valid } -> std::convertible_to<bool>;
};

namespace check {
template <class I>
struct stepper_has_step { static constexpr bool value = false; };
}  // namespace check

template <class I, class X>
constexpr bool check_stepper() {
  static_assert(Stepper<I, X> || check::stepper_has_step<I>::value,
                "monopod: stepper concept: an integrator must have `StepStatus step(f, t, x, h_or_t_limit)` "
                "for the loop's state vector");
  return Stepper<I, X>;
}

}  // namespace monopod::integrators
