// `monopod balance-point ROBOT --preset P [--set N=V]... --qa VALUE [--absolute]`
// Prints the static balance point for the actuated angle qa (q3 by default, q1 + q3 with
// --absolute) and the balance-plant coefficients there, as JSON:
// {"q": [...] (the fixed-base joints), "Tc": s, "Gv": m/rad, "Y1": ..., "Y2": ...} (ICRA 2021
// eqs. 11-15), for the robots of robot_catalog.hpp that have a static balance.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

#include "commands.hpp"
#include "robot_catalog.hpp"
#include "robot_options.hpp"

namespace monopod::cli {


void add_balance_point(CLI::App& app) {
  struct Args {
    RobotOptions robot;
    double qa = 0;
    bool absolute = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "balance-point", "Static balance point and Tc, Gv, Y1, Y2 for an actuated angle (JSON)");
  add_robot_options(cmd, args->robot);
  cmd->add_option("--qa", args->qa, "Actuated angle [rad]: q3, or q1 + q3 with --absolute")
      ->required();
  cmd->add_flag("--absolute", args->absolute, "qa is the torso's absolute angle q1 + q3");
  cmd->callback([args] {
    with_robot(args->robot.robot, [&](auto entry) {
      using Entry = decltype(entry);
      const auto robot = Entry::make(entry_params<Entry>(args->robot));
      const auto angle = args->absolute ? robots::Angle::absolute : robots::Angle::relative;
      if constexpr (requires { robots::balance_point(robot, args->qa, angle); }) {
        const auto bp = robots::balance_point(robot, args->qa, angle);
        if (!bp.converged) {
          throw std::invalid_argument("balance point for qa = " + std::to_string(args->qa) +
                                      " did not converge in " + std::to_string(bp.iterations) +
                                      " Newton iterations");
        }
        nlohmann::json out;
        out["q"] = nlohmann::json::array();
        for (int i = 0; i < bp.q.size(); ++i) out["q"].push_back(bp.q(i));
        out["Tc"] = bp.Tc;
        out["Gv"] = bp.Gv;
        out["Y1"] = bp.Y1;
        out["Y2"] = bp.Y2;
        std::string inputs = "--qa " + params::format_number(args->qa);
        if (const auto sets = robot_inputs_text(args->robot); !sets.empty()) inputs += " " + sets;
        require_finite_result(out, "balance-point " + std::string(Entry::name), inputs);
        std::printf("%s\n", out.dump(2).c_str());
      } else {
        throw std::invalid_argument("robot '" + std::string(Entry::name) + "' has no static balance point");
      }
    });
  });
}

}  // namespace monopod::cli
