// `monopod list`, `monopod run SCENARIO --out DIR [--config FILE.toml|FILE.json]
// [--set NAME=VALUE]... [--print-config] [--quiet]` for every scenario of the registry, and
// `monopod run all --out DIR` (every scenario into DIR/NAME/, then one table of key figures).
//
// Parameters: the scenario's defaults, then the config file, then each --set, then
// validation (messages name a parameter as the user wrote it). --print-config prints the
// resulting set as TOML (which --config reads back) and runs nothing. A run writes
// DIR/config.toml (the parameters, as --print-config prints them) and
// DIR/summary.json: {"scenario", "status": "ok"|"failed", "failure"?, "parameters": {...},
// figures..., "paper_table"?: [{quantity, paper, ours, unit, note, key}]}, then its figures
// and DIR/report.html (report.hpp; --no-report or MONOPOD_REPORT=off: none). Progress goes to
// stderr (redrawn on a terminal, plain lines otherwise) for runs longer than a second.
// One run owns DIR (run_folder.hpp): it locks it (a second run there is refused), removes
// what an earlier run wrote there before it starts, and lists what it wrote in
// DIR/manifest.json. `run all` takes and checks every scenario's folder before the first run.
// Validation is scenarios::validate (bounds, relations, then the run's length).
// Exit status: 2 bad input (main), 1 the run failed.
#include <cmath>
#include <cstdio>
#include <string_view>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/logger.hpp>
#include <monopod/config/json.hpp>
#include <scenarios/registry.hpp>

#include "assignments.hpp"
#include "config_file.hpp"
#include "commands.hpp"
#include "report.hpp"
#include "run_folder.hpp"
#include "run_summary.hpp"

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
  bool quiet = false;
  bool no_report = false;
};

// What one run produced, for the `run all` table.
struct RunReport {
  std::string scenario;
  bool ok = false;
  std::string failure;  // the one line of a failed run
  std::vector<scenarios::FigureRow> figures;
};

std::string figure_text(const scenarios::FigureRow& r, bool failed) {
  if (!r.ours) return failed ? "not reached (the run failed)" : "none";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g %s", *r.ours, r.unit.c_str());
  return buf;
}

void print_table(std::string_view title, const std::vector<scenarios::FigureRow>& rows, bool failed) {
  if (rows.empty()) return;
  std::printf("%s\n  %-44s %-22s %s\n", std::string(title).c_str(), "quantity", "paper", "monopod");
  for (const auto& r : rows)
    std::printf("  %-44s %-22s %s\n", r.quantity.c_str(), r.paper.c_str(), figure_text(r, failed).c_str());
}

// Parameters: defaults, then the config file, then each --set, then validation.
template <class S>
typename S::params resolved_params(const RunArgs& a) {
  typename S::params p{};
  params::Spelling spelling;
  if (!a.config.empty()) params::apply_entries(p, read_config_file(a.config), &spelling);
  apply_assignments(p, a.sets, spelling);
  scenarios::validate<S>(p, &spelling);
  return p;
}

// Runs S with parameters p into `out`: prints the table, writes summary.json and
// config.toml (the parameters that ran, as --print-config prints them). Never throws
// for a run that fails (that is the report's `ok`); throws for bad input only.
template <class S>
RunReport run_into(const typename S::params& p, OwnedFolder& folder, bool quiet, bool report_page) {
  const std::filesystem::path& out = folder.dir();
  folder.claim();
  scenarios::progress().configure(quiet ? scenarios::Progress::Style::off
                                        : (isatty(fileno(stderr)) ? scenarios::Progress::Style::terminal
                                                                  : scenarios::Progress::Style::lines));
  auto run = run_summary<S>(p, out);  // a run that throws is a failed run: exit 1, not 2
  scenarios::progress().done();
  nlohmann::ordered_json& j = run.json;
  RunReport report;
  report.scenario = std::string(S::name);
  report.ok = run.ok;
  report.failure = run.failure;
  print_table(std::string(S::name) + ": the paper's figures beside ours", run.figures, !report.ok);
  report.figures = std::move(run.figures);
  try {  // before summary.json, which then says whether it could be written
    sim::write_whole_file(out / "config.toml", [&](std::ostream& f) { f << config_text<S>(p); });
  } catch (const std::exception& e) {
    if (report.ok) {
      report.failure = e.what();
      j["status"] = "failed";
      j["failure"] = {{"reason", e.what()}, {"t_s", nullptr}, {"phase", nullptr}};
    }
    report.ok = false;
  }
  std::string where = "logs up to the failure and summary.json in " + params::user_text(out.string());
  try {
    sim::write_whole_file(out / "summary.json", [&](std::ostream& f) { f << j.dump(2) << '\n'; });
  } catch (const std::exception& e) {  // a disk that filled: the run failed, not the input
    if (report.ok) report.failure = e.what();
    report.ok = false;
    where = std::string("and summary.json could not be written either: ") + e.what();
  }
  if (!report.ok)  // one line, whatever the reason holds
    std::fprintf(stderr, "monopod: %s failed: %s (%s)\n", std::string(S::name).c_str(),
                 one_line(report.failure).c_str(), where.c_str());
  if (report_page && std::filesystem::exists(out / "summary.json")) {  // a failed run's page says so
    std::fflush(stdout);
    const std::string why = make_report(std::string(S::name), out);
    if (why.empty())
      std::printf("figures and report: %s\n", (out / "report.html").string().c_str());
    else
      std::fprintf(stderr, "monopod: %s: figures and report.html not made: %s (--no-report skips them)\n",
                   std::string(S::name).c_str(), one_line(why).c_str());
  }
  try {
    folder.write_manifest();
  } catch (const std::exception& e) {
    if (report.ok)
      std::fprintf(stderr, "monopod: %s failed: %s\n", std::string(S::name).c_str(), one_line(e.what()).c_str());
    report.ok = false;
  }
  return report;
}

bool wants_report(const RunArgs& a) { return !a.no_report && !report_disabled_by_environment(); }

template <class S>
void run_scenario(const RunArgs& a) {
  const auto p = resolved_params<S>(a);
  if (a.print_config) {
    std::printf("%s", config_text<S>(p).c_str());
    return;
  }
  if (a.out.empty()) throw std::invalid_argument("run " + std::string(S::name) + ": --out DIR is required");
  OwnedFolder folder{a.out, a.out, std::string(S::name)};
  if (!run_into<S>(p, folder, a.quiet, wants_report(a)).ok) throw CLI::RuntimeError(1);
}

// `run all --out DIR`: every scenario with its defaults into DIR/NAME/, then one table of
// each scenario's key figures beside the paper's. Exit 1 if any run failed.
void run_all(const RunArgs& a) {
  if (a.out.empty()) throw std::invalid_argument("run all: --out DIR is required");
  if (!a.config.empty() || !a.sets.empty() || a.print_config)
    throw std::invalid_argument("run all: runs every scenario with its defaults; --config, --set and --print-config "
                                "apply to one scenario (monopod run NAME ...)");
  // Every scenario's folder is taken and checked before the first run starts.
  const FolderLock top{a.out, a.out};
  std::vector<OwnedFolder> folders;
  scenarios::all::for_each([&](auto s) {
    using S = typename decltype(s)::type;
    const std::filesystem::path dir = std::filesystem::path(a.out) / std::string(S::name);
    try {
      folders.emplace_back(dir, dir.string(), std::string(S::name));
    } catch (const std::invalid_argument& e) {  // the path may be cut in the message: name the scenario
      throw std::invalid_argument("run all: the folder of " + std::string(S::name) + ": " + e.what());
    }
  });
  std::vector<RunReport> reports;
  std::size_t i = 0;
  scenarios::all::for_each([&](auto s) {
    using S = typename decltype(s)::type;
    std::printf("== %s: %s\n", std::string(S::name).c_str(), std::string(S::description).c_str());
    std::fflush(stdout);
    reports.push_back(run_into<S>(typename S::params{}, folders[i++], a.quiet, wants_report(a)));
  });
  std::printf("\nall scenarios: key figures, the paper's beside ours (every figure: DIR/NAME/summary.json)\n");
  std::printf("  %-20s %-40s %-22s %s\n", "scenario", "quantity", "paper", "monopod");
  int failed = 0;
  for (const auto& r : reports) {
    if (!r.ok) {
      ++failed;
      std::printf("  %-20s FAILED: %s\n", r.scenario.c_str(), r.failure.c_str());
    }
    for (const auto& f : r.figures)
      if (f.key)
        std::printf("  %-20s %-40s %-22s %s\n", r.scenario.c_str(), f.quantity.c_str(), f.paper.c_str(),
                    figure_text(f, !r.ok).c_str());
  }
  std::printf("  %zu scenarios, %d failed\n", reports.size(), failed);
  if (failed > 0) {
    std::fprintf(stderr, "monopod: run all: %d of %zu scenarios failed (see above)\n", failed, reports.size());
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
  cmd->add_option("scenario", args->scenario, "Scenario name (see `monopod list`), or all")->required();
  cmd->add_option("--out", args->out, "Output directory (created)");
  cmd->add_option("--config", args->config, "Parameters from FILE.toml (as --print-config writes) or FILE.json");
  cmd->add_option("--set", args->sets, "Override a parameter, NAME=VALUE (repeatable; NAME as in `monopod list`, "
                                       "or its last part when unique: K for robot.K)")
      ->take_all();
  cmd->add_flag("--print-config", args->print_config, "Print the parameters as TOML, with units, and run nothing");
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->add_flag("--no-report", args->no_report,
                "No figures and no report.html (also MONOPOD_REPORT=off); they need python3 with matplotlib");
  cmd->callback([args] {
    if (args->scenario == "all") return run_all(*args);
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
