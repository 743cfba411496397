// The robots `inspect` and `balance-point` know: one entry per model, with its CLI name,
// its parameter set and presets, and how to build it. The commands dispatch over this list
// and read every size from the model (Model::nq, nv, fixed_dofs); a new robot is one entry
// here and one type in the list.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <monopod/robots/slip/active_slip.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace monopod::cli {

struct SpringyDipEntry {
  static constexpr std::string_view name = "springy-dip";
  static constexpr std::string_view description = "springy double inverted pendulum (ICRA 2021, Fig. 1)";
  using params = robots::SpringyDipParams<double>;
  using model = robots::SpringyDip<double>;
  static model make(const params& p) { return model{p}; }
};

// The rigid leg of the ICRA paper: joint 2 locked where the springy robot balances at qa = 0.
struct RigidDipEntry {
  static constexpr std::string_view name = "rigid-dip";
  static constexpr std::string_view description =
      "the same robot with the leg spring locked at its static balance for qa = 0 (ICRA 2021, Sec. III)";
  using params = robots::SpringyDipParams<double>;
  using model = robots::RigidDip<double>;
  static model make(const params& p) {
    const robots::SpringyDip<double> springy{p};
    return model{springy, robots::balance_point(springy, 0.0, robots::Angle::relative).q(1)};
  }
};

// FRANK, the series-elastic hopper (Terry, Piovan & Byl, Table I): q = (x, y, theta, phi, L, La).
struct FrankEntry {
  static constexpr std::string_view name = "frank";
  static constexpr std::string_view description =
      "FRANK, the series-elastic hopper (Terry, Piovan & Byl, Fig. 1, Table I); q = (x, y, theta, phi, L, La)";
  using params = robots::FrankParams;
  using model = robots::Frank<double>;
  static params preset(std::string_view name) {
    if (name.empty() || name == "table1") return params{};
    throw std::invalid_argument("unknown preset '" + std::string(name) + "' for frank, accepted: table1");
  }
  static model make(const params& p) { return model{p}; }
};

// The active SLIP (Terry, Piovan & Byl, eqs. 1-2) in stance: q = (theta, L) about the foot.
struct ActiveSlipEntry {
  static constexpr std::string_view name = "active-slip";
  static constexpr std::string_view description =
      "the active SLIP (Terry, Piovan & Byl, eqs. 1-2) in stance, FRANK's mB, K, l0; q = (theta, L) about the foot";
  using params = robots::ActiveSlipParams;
  using model = robots::ActiveSlip<double>;
  static params preset(std::string_view name) {
    if (name.empty() || name == "frank") return params{};
    throw std::invalid_argument("unknown preset '" + std::string(name) + "' for active-slip, accepted: frank");
  }
  static model make(const params& p) { return model{p}; }
};

using RobotCatalog = std::tuple<SpringyDipEntry, RigidDipEntry, FrankEntry, ActiveSlipEntry>;

inline std::vector<std::string> robot_names() {
  std::vector<std::string> names;
  std::apply([&](auto... e) { (names.emplace_back(decltype(e)::name), ...); }, RobotCatalog{});
  return names;
}

// Calls f(Entry{}) for the entry called `name` (the CLI has checked that one is).
template <class F>
void with_robot(std::string_view name, F&& f) {
  std::apply([&](auto... e) { ((name == decltype(e)::name ? (f(e), 0) : 0), ...); }, RobotCatalog{});
}

}  // namespace monopod::cli
