// `monopod balance-point springy-dip --preset P [--set N=V]... --qa VALUE [--absolute]`
// Prints the static balance point for the actuated angle qa (q3 by default, q1 + q3 with
// --absolute) and the balance-plant coefficients there, as JSON:
// {"q": [q1, q2, q3], "Tc": s, "Gv": m/rad, "Y1": ..., "Y2": ...} (ICRA 2021 eqs. 11-15).
#include <charconv>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/robots/presets.hpp>
#include <monopod/robots/static_balance.hpp>

#include "commands.hpp"

namespace monopod::cli {

namespace {

robots::SpringyDipParams<double> balance_params_from(const std::string& preset,
                                                     const std::vector<std::string>& sets) {
  auto p = robots::presets::by_name(preset);
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set '" + s + "': expected NAME=VALUE, NAME one of " +
                                  robots::SpringyDipParams<double>::accepted_names());
    }
    const std::string_view word = std::string_view(s).substr(eq + 1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (word.empty() || ec != std::errc{} || ptr != word.data() + word.size()) {
      throw std::invalid_argument("--set " + s.substr(0, eq) + ": '" + std::string(word) +
                                  "' is not a number");
    }
    p.set(std::string_view(s).substr(0, eq), v);
  }
  return p;
}

}  // namespace

void add_balance_point(CLI::App& app) {
  struct Args {
    std::string robot;
    std::string preset = "icra2021";
    std::vector<std::string> sets;
    double qa = 0;
    bool absolute = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "balance-point", "Static balance point and Tc, Gv, Y1, Y2 for an actuated angle (JSON)");
  cmd->add_option("robot", args->robot, "Robot model")
      ->required()
      ->check(CLI::IsMember({"springy-dip"}));
  cmd->add_option("--preset", args->preset, "Parameter set: icra2021, hosm, hosm-failed")
      ->capture_default_str();
  cmd->add_option("--set", args->sets, "Override a parameter, NAME=VALUE (repeatable)")
      ->take_all();
  cmd->add_option("--qa", args->qa, "Actuated angle [rad]: q3, or q1 + q3 with --absolute")
      ->required();
  cmd->add_flag("--absolute", args->absolute, "qa is the torso's absolute angle q1 + q3");
  cmd->callback([args] {
    const robots::SpringyDip<double> robot(balance_params_from(args->preset, args->sets));
    const auto angle = args->absolute ? robots::Angle::absolute : robots::Angle::relative;
    const auto bp = robots::balance_point(robot, args->qa, angle);
    if (!bp.converged) {
      throw std::invalid_argument("balance point for qa = " + std::to_string(args->qa) +
                                  " did not converge in " + std::to_string(bp.iterations) +
                                  " Newton iterations");
    }
    nlohmann::json out;
    out["q"] = {bp.q(0), bp.q(1), bp.q(2)};
    out["Tc"] = bp.Tc;
    out["Gv"] = bp.Gv;
    out["Y1"] = bp.Y1;
    out["Y2"] = bp.Y2;
    std::printf("%s\n", out.dump(2).c_str());
  });
}

}  // namespace monopod::cli
