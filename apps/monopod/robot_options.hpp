// The robot selection shared by `inspect` and `balance-point`: ROBOT, --preset, --set.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <monopod/robots/springy_dip.hpp>

namespace monopod::cli {

struct RobotOptions {
  std::string robot;
  std::string preset = "icra2021";
  std::vector<std::string> sets;
};

// Registers the positional ROBOT (springy-dip), --preset and --set NAME=VALUE on cmd.
void add_robot_options(CLI::App* cmd, RobotOptions& options);

// The preset with every --set applied; a malformed assignment, an unknown preset or
// parameter name -> std::invalid_argument naming it and what is accepted.
robots::SpringyDipParams<double> robot_params(const RobotOptions& options);

}  // namespace monopod::cli
