// `monopod list` and `monopod run SCENARIO --out DIR [--config FILE] [--set NAME=VALUE]...`
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "scenario.hpp"

namespace monopod::cli {

namespace {
std::vector<std::string> scenario_names() {
  std::vector<std::string> names;
  for (const auto& s : scenarios()) names.push_back(s.name);
  return names;
}
const Scenario& find_scenario(const std::string& name) {
  for (const auto& s : scenarios())
    if (s.name == name) return s;
  std::string accepted;
  for (const auto& n : scenario_names()) accepted += (accepted.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown scenario '" + name + "', accepted: " + accepted);
}
}  // namespace

void add_list(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List the scenarios `run` accepts, with their parameters");
  cmd->callback([] {
    for (const auto& s : scenarios()) {
      std::printf("%-20s %s\n", s.name.c_str(), s.description.c_str());
      for (const auto& p : s.defaults())
        std::printf("    %-28s %-12g %-8s %s\n", p.name.c_str(), p.value, p.unit.c_str(), p.description.c_str());
    }
  });
}

void add_run(CLI::App& app) {
  struct Args {
    std::string scenario;
    std::string out;
    std::string config;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("run", "Run a scenario; writes DIR/log.csv, DIR/summary.json and more");
  cmd->add_option("scenario", args->scenario, "Scenario name (see `monopod list`)")->required();
  cmd->add_option("--out", args->out, "Output directory (created)")->required();
  cmd->add_option("--config", args->config, "JSON file of parameter: number overrides");
  cmd->add_option("--set", args->sets, "Override a parameter, NAME=VALUE (repeatable)")->take_all();
  cmd->callback([args] {
    const Scenario& scenario = find_scenario(args->scenario);
    ParameterSet params{scenario.defaults()};
    if (!args->config.empty()) params.load_json_file(args->config);
    for (const auto& s : args->sets) params.set_from_assignment(s);
    const std::filesystem::path out{args->out};
    std::filesystem::create_directories(out);
    const int rc = scenario.run(params, out);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace monopod::cli
