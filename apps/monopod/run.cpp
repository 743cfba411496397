// `monopod list` and `monopod run SCENARIO --out DIR [--config FILE.toml|FILE.json]
// [--set NAME=VALUE]... [--print-config]`, for every scenario of the registry.
//
// Parameters: the scenario's defaults, then the config file, then each --set, then
// validation (messages name a parameter as the user wrote it). --print-config prints the
// resulting set as TOML (which --config reads back) and runs nothing. A run writes
// DIR/summary.json: {"scenario", "status": "ok"|"failed", "parameters": {...}, figures...}.
// Exit status: 2 bad input (main), 1 the run failed.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/logger.hpp>
#include <monopod/params_io.hpp>
#include <monopod/scenarios/registry.hpp>

#include "assignments.hpp"
#include "config_file.hpp"
#include "commands.hpp"

namespace monopod::cli {

namespace {
std::string scenario_names() {
  std::string names;
  scenarios::all::for_each([&](auto s) { names += (names.empty() ? "" : ", ") + std::string(decltype(s)::type::name); });
  return names;
}

struct RunArgs {
  std::string scenario;
  std::string out;
  std::string config;
  std::vector<std::string> sets;
  bool print_config = false;
};

template <class S>
void run_scenario(const RunArgs& a) {
  typename S::params p{};
  params::Spelling spelling;
  if (!a.config.empty()) params::apply_entries(p, read_config_file(a.config), &spelling);
  apply_assignments(p, a.sets, spelling);
  params::validate(p, &spelling);
  if (a.print_config) {
    const std::string heading = std::string(S::name) + ": " + std::string(S::description) +
                                "\nmonopod run " + std::string(S::name) + " --out DIR --config THIS_FILE.toml";
    std::printf("%s", params::to_toml(p, heading).c_str());
    return;
  }
  if (a.out.empty()) throw std::invalid_argument("run " + std::string(S::name) + ": --out DIR is required");
  const std::filesystem::path out{a.out};
  // The output folder must take files before the run starts, not after an hour of it.
  try {
    std::filesystem::create_directories(out);
    const auto probe = out / ".monopod-write-probe";
    sim::write_whole_file(probe, [](std::ostream& f) { f << "probe\n"; });
    std::filesystem::remove(probe);
  } catch (const std::exception& e) {
    throw std::invalid_argument("--out " + a.out + ": the output folder cannot be written (" + e.what() + ")");
  }
  nlohmann::ordered_json j = {{"scenario", S::name}, {"status", "failed"}, {"parameters", params::to_json(p)}};
  std::string failure;  // the one line of a failed run
  try {
    const auto outcome = S::run(p, out);
    const bool ok = outcome.status == scenarios::Status::ok;
    j["status"] = ok ? "ok" : "failed";
    if (!ok) {
      const auto f = outcome.failure.value_or(scenarios::Failure{"the run reported a failure", NAN, "unknown"});
      j["failure"] = {{"reason", f.reason}, {"t_s", std::isfinite(f.t_s) ? nlohmann::json(f.t_s) : nlohmann::json()},
                      {"phase", f.phase}};
      failure = f.line();
    }
    j.update(params::to_json(outcome.summary));
  } catch (const std::exception& e) {  // valid input, failed run: exit 1, not 2
    j["failure"] = {{"reason", e.what()}, {"t_s", nullptr}, {"phase", nullptr}};
    failure = e.what();
  }
  sim::write_whole_file(out / "summary.json", [&](std::ostream& f) { f << j.dump(2) << '\n'; });
  if (!failure.empty()) {
    std::fprintf(stderr, "monopod: %s failed: %s (logs up to the failure and summary.json in %s)\n",
                 std::string(S::name).c_str(), failure.c_str(), out.string().c_str());
    throw CLI::RuntimeError(1);
  }
}
}  // namespace

void add_list(CLI::App& app) {
  auto* cmd = app.add_subcommand("list", "List the scenarios `run` accepts, with every parameter (value, unit, meaning)");
  cmd->callback([] {
    scenarios::all::for_each([](auto s) {
      using S = typename decltype(s)::type;
      std::printf("%-20s %s\n", std::string(S::name).c_str(), std::string(S::description).c_str());
      for (const auto& l : params::leaves(typename S::params{})) {
        const std::string unit = l.unit.empty() ? "-" : std::string(l.unit);
        std::printf("    %-28s %-14s %-10s %s (%s)\n", l.path.c_str(), l.value.c_str(), unit.c_str(),
                    std::string(l.description).c_str(), l.bound.c_str());
      }
    });
  });
}

void add_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Run a scenario; writes DIR/log.csv, DIR/summary.json and more");
  cmd->add_option("scenario", args->scenario, "Scenario name (see `monopod list`)")->required();
  cmd->add_option("--out", args->out, "Output directory (created)");
  cmd->add_option("--config", args->config, "Parameters from FILE.toml (as --print-config writes) or FILE.json");
  cmd->add_option("--set", args->sets, "Override a parameter, NAME=VALUE (repeatable; NAME as in `monopod list`, "
                                       "or its last part when unique: K for robot.K)")
      ->take_all();
  cmd->add_flag("--print-config", args->print_config, "Print the parameters as TOML, with units, and run nothing");
  cmd->callback([args] {
    bool found = false;
    scenarios::all::for_each([&](auto s) {
      using S = typename decltype(s)::type;
      if (found || args->scenario != S::name) return;
      found = true;
      run_scenario<S>(*args);
    });
    if (!found) throw std::invalid_argument("unknown scenario " + params::user_text(args->scenario) + ", accepted: " + scenario_names());
  });
}

}  // namespace monopod::cli
