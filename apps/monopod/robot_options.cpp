#include "robot_options.hpp"

#include <stdexcept>

#include <monopod/robots/dip/presets.hpp>

#include "assignments.hpp"
#include "robot_catalog.hpp"

namespace monopod::cli {

void add_robot_options(CLI::App* cmd, RobotOptions& options) {
  std::string names;
  for (const auto& n : robot_names()) names += (names.empty() ? "" : ", ") + n;
  cmd->add_option("robot", options.robot, "Robot model: " + names)->required()->check(CLI::IsMember(robot_names()));
  cmd->add_option("--preset", options.preset, "Parameter set (default: the robot's first): " + robot_presets());
  cmd->add_option("--set", options.sets, "Override a parameter, NAME=VALUE (repeatable)")->take_all();
}

robots::SpringyDipParams<double> robot_params(const RobotOptions& options) {
  auto p = robots::presets::by_name(options.preset.empty() ? "icra2021" : options.preset);
  params::Spelling spelling;
  apply_assignments(p, options.sets, spelling);
  params::validate(p, &spelling);
  return p;
}

}  // namespace monopod::cli
