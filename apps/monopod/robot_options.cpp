#include "robot_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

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

namespace {
// The path of the first number in j that is not finite ("H[1][2]", "Tc"), or empty.
std::string first_nonfinite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) return std::isfinite(j.get<double>()) ? std::string() : path;
  if (j.is_object()) {
    for (const auto& [k, v] : j.items())
      if (auto p = first_nonfinite(v, path.empty() ? k : path + "." + k); !p.empty()) return p;
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (auto p = first_nonfinite(j[i], path + "[" + std::to_string(i) + "]"); !p.empty()) return p;
  }
  return {};
}
}  // namespace

void require_finite_result(const nlohmann::json& result, const std::string& command, const std::string& inputs) {
  const std::string bad = first_nonfinite(result, "");
  if (bad.empty()) return;
  throw std::invalid_argument(command + ": " + bad + " is not a finite number at " + inputs +
                              ", should be finite: the model overflows or divides by zero there; refused");
}

std::string robot_inputs_text(const RobotOptions& options) {
  std::string s;
  for (const auto& a : options.sets) s += (s.empty() ? "" : " ") + std::string("--set ") + params::user_text(a);
  return s;
}

}  // namespace monopod::cli
