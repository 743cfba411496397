#include "robot_options.hpp"

#include <stdexcept>
#include <string_view>

#include <monopod/robots/presets.hpp>

#include "scenario.hpp"

namespace monopod::cli {

void add_robot_options(CLI::App* cmd, RobotOptions& options) {
  cmd->add_option("robot", options.robot, "Robot model")->required()->check(CLI::IsMember({"springy-dip"}));
  cmd->add_option("--preset", options.preset, "Parameter set: icra2021, hosm, hosm-failed")->capture_default_str();
  cmd->add_option("--set", options.sets, "Override a parameter, NAME=VALUE (repeatable)")->take_all();
}

robots::SpringyDipParams<double> robot_params(const RobotOptions& options) {
  auto p = robots::presets::by_name(options.preset);
  for (const auto& s : options.sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set '" + s + "': expected NAME=VALUE, NAME one of " +
                                  robots::SpringyDipParams<double>::accepted_names());
    }
    const std::string_view name = std::string_view(s).substr(0, eq);
    p.set(name, parse_number(std::string_view(s).substr(eq + 1), "--set " + std::string(name)));
  }
  return p;
}

}  // namespace monopod::cli
