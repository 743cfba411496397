// The robot selection shared by `inspect` and `balance-point`: ROBOT, --preset, --set.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <monopod/robots/dip/springy_dip.hpp>

#include "assignments.hpp"

namespace monopod::cli {

struct RobotOptions {
  std::string robot;
  std::string preset;  // empty: the robot's own default (icra2021 for the DIP family)
  std::vector<std::string> sets;
};

// Registers the positional ROBOT (springy-dip), --preset and --set NAME=VALUE on cmd.
void add_robot_options(CLI::App* cmd, RobotOptions& options);

// The preset with every --set applied; a malformed assignment, an unknown preset or
// parameter name -> std::invalid_argument naming it and what is accepted.
robots::SpringyDipParams<double> robot_params(const RobotOptions& options);

// Refuses a result that holds a number that is not finite (JSON would print it as null): throws
// std::invalid_argument "COMMAND: FIELD is not finite (...), should be finite: the model
// overflows or divides by zero at INPUTS", naming the first such field and the inputs as typed.
void require_finite_result(const nlohmann::json& result, const std::string& command, const std::string& inputs);

// The --set words as the user typed them, quoted ("--set 'g=1e-320'"), for messages.
std::string robot_inputs_text(const RobotOptions& options);

// The parameters of catalog entry E: its own presets (E::preset(name), "" for its default)
// when it has them, else the DIP family's; every --set applied, then validated.
template <class Entry>
typename Entry::params entry_params(const RobotOptions& options) {
  if constexpr (requires { Entry::preset(options.preset); }) {
    auto p = Entry::preset(options.preset);
    params::Spelling spelling;
    apply_assignments(p, options.sets, spelling);
    params::validate(p, &spelling);
    return p;
  } else {
    return robot_params(options);
  }
}

}  // namespace monopod::cli
