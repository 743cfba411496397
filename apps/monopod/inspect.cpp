// `monopod inspect springy-dip --preset P [--set N=V]... --base floating|fixed --q ... --dq ...`
// Prints the SpringyDip's H, C, CoM and angular momentum about the foot at one state, as
// JSON: {"H": [[...]] (5x5 floating, 3x3 fixed, row-major), "C": [...], "com": [x, y],
// "L": number}. Floating q = x,y,q1,q2,q3; fixed q = q1,q2,q3 (foot at the origin).
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/robots/presets.hpp>
#include <monopod/robots/springy_dip.hpp>

#include "commands.hpp"
#include "robot_options.hpp"
#include "assignments.hpp"

namespace monopod::cli {

namespace {

using robots::SpringyDip;

// "a,b,c" -> exactly n numbers.
std::vector<double> parse_list(std::string_view option, const std::string& text,
                               std::size_t n, std::string_view what) {
  std::vector<double> out;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    out.push_back(parse_number(rest.substr(0, comma), option));
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  if (out.size() != n) {
    throw std::invalid_argument(std::string(option) + ": expected " + std::to_string(n) +
                                " comma-separated values (" + std::string(what) + "), got " +
                                std::to_string(out.size()));
  }
  return out;
}

template <class M>
nlohmann::json matrix_json(const M& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

template <class V>
nlohmann::json vector_json(const V& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

}  // namespace

void add_inspect(CLI::App& app) {
  struct Args {
    RobotOptions robot;
    std::string base = "floating";
    std::string q;
    std::string dq;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "inspect", "Print H, C, CoM and angular momentum about the foot at one state (JSON)");
  add_robot_options(cmd, args->robot);
  cmd->add_option("--base", args->base, "floating (q = x,y,q1,q2,q3) or fixed (q = q1,q2,q3)")
      ->check(CLI::IsMember({"floating", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--q", args->q, "Configuration, comma-separated [m, rad]")->required();
  cmd->add_option("--dq", args->dq, "Velocities, comma-separated (default: zero)");
  cmd->callback([args] {
    const SpringyDip<double> robot(robot_params(args->robot));
    nlohmann::json out;
    if (args->base == "floating") {
      const auto qv = parse_list("--q", args->q, 5, "x,y,q1,q2,q3 for --base floating");
      const auto dqv = args->dq.empty()
                           ? std::vector<double>(5, 0.0)
                           : parse_list("--dq", args->dq, 5, "for --base floating");
      const SpringyDip<double>::Vec5 q = Eigen::Map<const SpringyDip<double>::Vec5>(qv.data());
      const SpringyDip<double>::Vec5 dq =
          Eigen::Map<const SpringyDip<double>::Vec5>(dqv.data());
      out["H"] = matrix_json(robot.mass_matrix(q));
      out["C"] = vector_json(robot.bias(q, dq));
      out["com"] = vector_json(robot.com(q));
      out["L"] = robot.angular_momentum_about_foot(q, dq);
    } else {
      const auto qv = parse_list("--q", args->q, 3, "q1,q2,q3 for --base fixed");
      const auto dqv = args->dq.empty() ? std::vector<double>(3, 0.0)
                                        : parse_list("--dq", args->dq, 3, "for --base fixed");
      const SpringyDip<double>::Vec3 q(qv[0], qv[1], qv[2]);
      const SpringyDip<double>::Vec3 dq(dqv[0], dqv[1], dqv[2]);
      out["H"] = matrix_json(robot.mass_matrix_fixed(q));
      out["C"] = vector_json(robot.bias_fixed(q, dq));
      out["com"] = vector_json(robot.com_fixed(q));
      out["L"] = robot.angular_momentum_fixed(q, dq);
    }
    std::printf("%s\n", out.dump(2).c_str());
  });
}

}  // namespace monopod::cli
