// Umbrella header of the HOSM family: the high-order sliding-mode observer of the spring's
// stiffness and damping and of the absolute torso angle, and the measured spring force
// that feeds the torque map once the spring has failed. See docs/modeling.md, "HOSM".
#pragma once
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/laws/hosm/measured_spring.hpp>
#include <monopod/catalog.hpp>

namespace monopod::laws {
// The family's catalog: every block of laws/hosm/.
struct hosm_family {
  static constexpr std::string_view name = "hosm";
  using blocks = type_list<
      catalog::entry<HosmObserver<>, "laws/hosm/observer.hpp", "spring stiffness and damping estimate">,
      catalog::entry<SpringForceEstimate, "laws/hosm/observer.hpp", "spring force from the estimate">,
      catalog::entry<MeasuredSpringForce, "laws/hosm/measured_spring.hpp", "spring force as measured">>;
};
}  // namespace monopod::laws
