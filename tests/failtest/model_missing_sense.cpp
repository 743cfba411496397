// A point-mass robot model (a ball with a vertical thruster) that declares its sensor
// signals but has no sense(q, v, F, y) to write them: ContactPlant must reject it with one
// line naming the missing function, not with an error deep inside its output().
#include <monopod/robots/contact/contact_plant.hpp>

namespace failtest {
using namespace monopod;
struct PointMass {
  using Scalar = double;
  static constexpr int nq = 2, nv = 2, nu = 1, contact_points = 1;
  using actuation_signal = sig::tau<1>;
  using sensor_signals = signals<sig::q<2>, sig::dq<2>>;
  using V = Eigen::Vector2d;
  double m = 1.0, g = 9.81;
  Eigen::Matrix2d mass_matrix(const V&) const { return m * Eigen::Matrix2d::Identity(); }
  V bias(const V&, const V&) const { return V(0.0, m * g); }
  V passive_forces(const V&, const V&) const { return V::Zero(); }
  V actuation() const { return V(0.0, 1.0); }
  V contact_position(const V& q, int) const { return q; }
  Eigen::Matrix2d contact_jacobian(const V&, int) const { return Eigen::Matrix2d::Identity(); }
  V com(const V& q) const { return q; }
  double kinetic_energy(const V&, const V& v) const { return 0.5 * m * v.squaredNorm(); }
  double potential_energy(const V& q) const { return m * g * q(1); }
#ifndef MONOPOD_FAILTEST
  template <class F, class Out>
  void sense(const V& q, const V& v, const F&, Out& y) const {
    get<sig::q<2>>(y) = q;
    get<sig::dq<2>>(y) = v;
  }
#endif
};
}  // namespace failtest

int main() {
  const monopod::robots::ContactPlant plant{failtest::PointMass{}, monopod::contact::Compliant{}};
  monopod::bus<double, monopod::sig::tau<1>> in{};
  get<monopod::sig::tau<1>>(in) = 1.0;
  decltype(plant)::vector x = decltype(plant)::vector::Zero(), dx;
  x(1) = -1e-3;
  plant.derivative(0.0, x, in, dx);
  monopod::bus<double, monopod::sig::q<2>, monopod::sig::dq<2>> sensed{};
  monopod::port_view<decltype(plant), decltype(sensed), decltype(plant)::outputs, true> y{sensed};
  plant.output(0.0, x, y);
  return dx.allFinite() ? 0 : 1;
}
