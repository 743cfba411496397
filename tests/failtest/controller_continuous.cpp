// A sampled Controller around a block with continuous state.
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct Integral {
  using scalar = double;
  using inputs = signals<sig::q<1>>;
  using outputs = signals<sig::tau<1>>;
  static constexpr bool direct_feedthrough = false;
#ifdef MONOPOD_FAILTEST
  static constexpr int continuous_size = 1;
#endif
  struct state {};
  state initial_state() const { return {}; }
  Vec<double, 1> initial_continuous() const { return Vec<double, 1>::Zero(); }
  template <class In, class Out>
  void output(const state&, const In&, Out& out, double) const { get<sig::tau<1>>(out) = 0.0; }
  template <class In, class Out>
  void output(const state&, const Vec<double, 1>& z, const In&, Out& out, double) const { get<sig::tau<1>>(out) = -z(0); }
  template <class In>
  void derivative(const state&, const Vec<double, 1>&, const In& in, Vec<double, 1>& dz, double) const {
    dz(0) = get<sig::q<1>>(in);
  }
};
}  // namespace failtest

int main() {
  monopod::Controller ctrl{failtest::Integral{}, 1e-3};
  ctrl.initialize(0.0);
  return 0;
}
