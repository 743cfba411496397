// The robots `inspect` and `balance-point` know: every robot model of the robots families'
// catalogs (robots::families in <monopod/robots/robots.hpp>), named by its type in kebab
// case (SpringyDip -> springy-dip) and described by its catalog entry. The commands dispatch
// over this list and read every size from the model (Model::nq, nv, fixed_dofs). A model
// added to a family's `models` list is a robot of the CLI: built as Model{params}, with its
// parameter set's defaults as its one preset, unless robot_cli<Model> below says otherwise.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include <monopod/robots/robots.hpp>

#include "catalog_names.hpp"

namespace monopod::cli {

// What the CLI adds to a model: how to build it from its parameters and the name of its
// one preset (the parameter set's defaults). The DIP family instead shares robots::presets
// (icra2021, hosm, hosm-failed: dip_presets, read by robot_options.cpp).
template <class Model>
struct robot_cli {
  using params = std::remove_cvref_t<decltype(std::declval<const Model&>().params())>;
  static constexpr bool dip_presets = false;
  static constexpr std::string_view preset_name = "default";
  static Model make(const params& p) { return Model{p}; }
};
template <>
struct robot_cli<robots::SpringyDip<double>> {
  using params = robots::SpringyDipParams<double>;
  static constexpr bool dip_presets = true;
  static robots::SpringyDip<double> make(const params& p) { return robots::SpringyDip<double>{p}; }
};
// The rigid leg of the ICRA paper: joint 2 locked where the springy robot balances at qa = 0.
template <>
struct robot_cli<robots::RigidDip<double>> {
  using params = robots::SpringyDipParams<double>;
  static constexpr bool dip_presets = true;
  static robots::RigidDip<double> make(const params& p) {
    const robots::SpringyDip<double> springy{p};
    return robots::RigidDip<double>{springy, robots::balance_point(springy, 0.0, robots::Angle::relative).q(1)};
  }
};
template <>
struct robot_cli<robots::Frank<double>> {
  using params = robots::FrankParams;
  static constexpr bool dip_presets = false;
  static constexpr std::string_view preset_name = "table1";  // the paper's Table I
  static robots::Frank<double> make(const params& p) { return robots::Frank<double>{p}; }
};
template <>
struct robot_cli<robots::ActiveSlip<double>> {
  using params = robots::ActiveSlipParams;
  static constexpr bool dip_presets = false;
  static constexpr std::string_view preset_name = "frank";  // FRANK's mB, K, l0
  static robots::ActiveSlip<double> make(const params& p) { return robots::ActiveSlip<double>{p}; }
};

// One robot of the CLI, from its catalog entry E.
template <class E>
struct RobotEntry {
  using model = typename E::type;
  using cli = robot_cli<model>;
  using params = typename cli::params;
  static inline const std::string name = kebab_case(short_name<model>());
  static constexpr std::string_view description = E::what;
  static constexpr std::string_view header = E::header;
  static model make(const params& p) { return cli::make(p); }
  // The presets --preset accepts for this robot, the first its default.
  static std::string presets() {
    if constexpr (cli::dip_presets) {
      std::string s;
      for (const auto n : robots::presets::names) s += (s.empty() ? "" : ", ") + std::string(n);
      return s;
    } else {
      return std::string(cli::preset_name);
    }
  }
  static params preset(std::string_view preset)
    requires(!cli::dip_presets)
  {
    if (preset.empty() || preset == cli::preset_name) return params{};
    throw std::invalid_argument("unknown preset '" + std::string(preset) + "' for " + name +
                                ", accepted: " + std::string(cli::preset_name));
  }
};

template <class List>
struct robot_entries;
template <class... E>
struct robot_entries<type_list<E...>> {
  using type = std::tuple<RobotEntry<E>...>;
};
using RobotCatalog = typename robot_entries<typename catalog::all_models<robots::families>::type>::type;

inline std::vector<std::string> robot_names() {
  std::vector<std::string> names;
  std::apply([&](auto... e) { (names.emplace_back(decltype(e)::name), ...); }, RobotCatalog{});
  return names;
}

// "springy-dip: icra2021, hosm, hosm-failed; ...; frank: table1": each robot's presets.
inline std::string robot_presets() {
  std::string s;
  std::apply([&](auto... e) { ((s += (s.empty() ? "" : "; ") + decltype(e)::name + ": " + decltype(e)::presets()), ...); },
             RobotCatalog{});
  return s;
}

// Calls f(Entry{}) for the entry called `name` (the CLI has checked that one is).
template <class F>
void with_robot(std::string_view name, F&& f) {
  std::apply([&](auto... e) { ((name == decltype(e)::name ? (f(e), 0) : 0), ...); }, RobotCatalog{});
}

}  // namespace monopod::cli
