// The scenario's simulation entry points, compiled once (the scenario's library) for its
// run and its tests; declared in springy_leg/simulation.hpp.
#include <scenarios/springy_leg/simulation.hpp>

namespace monopod::scenarios {

SpringyLegResult simulate_springy_leg(const SpringyLegParams& o) {
  switch (o.integrator) {
    case SpringyLegIntegrator::trapezoidal:
      return springy_leg_detail::simulate<integrators::ImplicitTrapezoidal>(o);
    case SpringyLegIntegrator::esdirk32:
      return springy_leg_detail::simulate<integrators::Esdirk32>(o);
    case SpringyLegIntegrator::dormand_prince54:
    default:
      return springy_leg_detail::simulate<integrators::DormandPrince54>(o);
  }
}

}  // namespace monopod::scenarios
