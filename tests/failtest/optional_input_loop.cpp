// A block's optional input (a shared model evaluation) is a dependency like an input when
// some block of the chain writes it: written after its reader, the producer is evaluated
// first (the control build). When the producer in turn reads what the reader computes,
// the two form a cycle of direct-feedthrough blocks, an algebraic loop.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
MONOPOD_SIGNAL_TAG(shared, "-", "a value computed once per evaluation");
MONOPOD_SIGNAL_TAG(gain, "-", "a scheduled gain");
struct Publishes {
  using scalar = double;
#ifdef MONOPOD_FAILTEST
  using inputs = signals<sig::q<1>, signal<gain, 1>>;
#else
  using inputs = signals<sig::q<1>>;
#endif
  using outputs = signals<signal<shared, 1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<signal<shared, 1>>(out) = 2.0 * get<sig::q<1>>(in);
  }
};
struct ReadsIfThere {
  using scalar = double;
  using inputs = signals<sig::q<1>>;
  using optional_inputs = signals<signal<shared, 1>>;
  using outputs = signals<signal<gain, 1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    if constexpr (provides_v<signal<shared, 1>, In>) {
      get<signal<gain, 1>>(out) = get<signal<shared, 1>>(in);
    } else {
      get<signal<gain, 1>>(out) = 2.0 * get<sig::q<1>>(in);
    }
  }
};
}  // namespace failtest

int main() {
  auto controller = monopod::Chain<failtest::ReadsIfThere, failtest::Publishes, toy::PdLaw>{{}, {}, {}};
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, controller, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
