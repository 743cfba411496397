// `monopod inspect ROBOT --preset P [--set N=V]... --base floating|fixed --q ... --dq ...`
// Prints the model quantities at one state as JSON, for any robot of robot_catalog.hpp:
// floating base (the model concept of robots/model.hpp, q of size nq, dq of size nv):
//   {"H": [[...]] nv x nv row-major, "C": [...] bias, "passive": [...] joint springs and
//    dampers, "com": [x, y], "kinetic_energy", "potential_energy", "contacts": [[x, y]...],
//    "L": angular momentum about the foot (when the model has it)}
// fixed base (the pinned-foot model of the DIP family, q of size fixed_dofs):
//   {"H", "C", "com", "L"}.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "commands.hpp"
#include "robot_catalog.hpp"
#include "robot_options.hpp"
#include "assignments.hpp"

namespace monopod::cli {

namespace {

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

// Floating base: everything the model concept provides.
template <class M>
nlohmann::json inspect_floating(const M& robot, const std::string& q_text, const std::string& dq_text) {
  using Q = Eigen::Matrix<double, M::nq, 1>;
  using V = Eigen::Matrix<double, M::nv, 1>;
  const auto qv = parse_list("--q", q_text, M::nq, "nq values for --base floating");
  const auto dqv = dq_text.empty() ? std::vector<double>(M::nv, 0.0)
                                   : parse_list("--dq", dq_text, M::nv, "nv values for --base floating");
  const Q q = Eigen::Map<const Q>(qv.data());
  const V dq = Eigen::Map<const V>(dqv.data());
  nlohmann::json out;
  out["H"] = matrix_json(robot.mass_matrix(q));
  out["C"] = vector_json(robot.bias(q, dq));
  out["passive"] = vector_json(robot.passive_forces(q, dq));
  out["com"] = vector_json(robot.com(q));
  out["kinetic_energy"] = robot.kinetic_energy(q, dq);
  out["potential_energy"] = robot.potential_energy(q);
  nlohmann::json contacts = nlohmann::json::array();
  for (int i = 0; i < M::contact_points; ++i) contacts.push_back(vector_json(robot.contact_position(q, i)));
  out["contacts"] = contacts;
  if constexpr (requires { robot.angular_momentum_about_foot(q, dq); })
    out["L"] = robot.angular_momentum_about_foot(q, dq);
  return out;
}

// Fixed base, for models that have one (the DIP family's pinned-foot model).
template <class M>
nlohmann::json inspect_fixed(const M& robot, const std::string& q_text, const std::string& dq_text) {
  constexpr int n = M::fixed_dofs;
  using Q = Eigen::Matrix<double, n, 1>;
  const auto qv = parse_list("--q", q_text, n, "fixed_dofs values for --base fixed");
  const auto dqv = dq_text.empty() ? std::vector<double>(n, 0.0) : parse_list("--dq", dq_text, n, "for --base fixed");
  const Q q = Eigen::Map<const Q>(qv.data());
  const Q dq = Eigen::Map<const Q>(dqv.data());
  nlohmann::json out;
  out["H"] = matrix_json(robot.mass_matrix_fixed(q));
  out["C"] = vector_json(robot.bias_fixed(q, dq));
  out["com"] = vector_json(robot.com_fixed(q));
  out["L"] = robot.angular_momentum_fixed(q, dq);
  return out;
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
      "inspect", "Print a robot's mass matrix, bias, CoM, energies and contacts at one state (JSON)");
  add_robot_options(cmd, args->robot);
  cmd->add_option("--base", args->base, "floating (q of the model concept) or fixed (foot pinned, DIP family)")
      ->check(CLI::IsMember({"floating", "fixed"}))
      ->capture_default_str();
  cmd->add_option("--q", args->q, "Configuration, comma-separated [m, rad]")->required();
  cmd->add_option("--dq", args->dq, "Velocities, comma-separated (default: zero)");
  cmd->callback([args] {
    with_robot(args->robot.robot, [&](auto entry) {
      using Entry = decltype(entry);
      const auto robot = Entry::make(entry_params<Entry>(args->robot));
      using M = std::remove_cvref_t<decltype(robot)>;
      nlohmann::json out;
      if (args->base == "floating") {
        out = inspect_floating(robot, args->q, args->dq);
      } else if constexpr (requires { M::fixed_dofs; }) {
        out = inspect_fixed(robot, args->q, args->dq);
      } else {
        throw std::invalid_argument("--base fixed: robot '" + std::string(Entry::name) + "' has no fixed-base model");
      }
      std::string inputs = "--q " + params::user_text(args->q);
      if (!args->dq.empty()) inputs += " --dq " + params::user_text(args->dq);
      if (const auto sets = robot_inputs_text(args->robot); !sets.empty()) inputs += " " + sets;
      require_finite_result(out, "inspect " + std::string(Entry::name), inputs);
      std::printf("%s\n", out.dump(2).c_str());
    });
  });
}

}  // namespace monopod::cli
