// One run of a scenario as `monopod run` reports it, shared by the CLI (run.cpp) and the
// Python module (python/): the run, its summary.json object, and the config.toml text.
//
// summary.json: {"scenario", "status": "ok"|"failed", "failure"?: {reason, t_s, phase},
// "parameters": {...}, figures..., "paper_table"?: [{quantity, paper, ours, unit, note, key}]}.
// A run that throws (valid input, failed run) is "failed" with the exception's message as
// its reason and null time and phase.
#pragma once

#include <cmath>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/config/json.hpp>
#include <scenarios/scenario.hpp>

namespace monopod::cli {

inline nlohmann::ordered_json table_json(const std::vector<scenarios::FigureRow>& rows) {
  auto t = nlohmann::ordered_json::array();
  for (const auto& r : rows)
    t.push_back({{"quantity", r.quantity}, {"paper", r.paper},
                 {"ours", r.ours ? nlohmann::ordered_json(*r.ours) : nlohmann::ordered_json()}, {"unit", r.unit},
                 {"note", r.note}, {"key", r.key}});
  return t;
}

struct RunSummary {
  nlohmann::ordered_json json;  // summary.json
  bool ok = false;
  std::string failure;  // the one line of a failed run
  std::vector<scenarios::FigureRow> figures;
};

// Runs S with validated parameters p into `out` (empty: computes only, scenario.hpp).
// Never throws for a run that fails.
template <class S>
RunSummary run_summary(const typename S::params& p, const std::filesystem::path& out) {
  RunSummary r;
  r.json = {{"scenario", S::name}, {"status", "failed"}, {"parameters", params::to_json(p)}};
  try {
    auto outcome = S::run(p, out);
    r.ok = outcome.status == scenarios::Status::ok;
    r.json["status"] = r.ok ? "ok" : "failed";
    if (!r.ok) {
      const auto f = outcome.failure.value_or(scenarios::Failure{"the run reported a failure", NAN, "unknown"});
      r.json["failure"] = {{"reason", f.reason},
                           {"t_s", std::isfinite(f.t_s) ? nlohmann::json(f.t_s) : nlohmann::json()},
                           {"phase", f.phase}};
      r.failure = f.line();
    }
    r.json.update(params::to_json(outcome.summary));
    if (!outcome.figures.empty()) r.json["paper_table"] = table_json(outcome.figures);
    r.figures = std::move(outcome.figures);
  } catch (const std::exception& e) {  // valid input, failed run
    r.json["failure"] = {{"reason", e.what()}, {"t_s", nullptr}, {"phase", nullptr}};
    r.failure = e.what();
  }
  return r;
}

// The parameters as --print-config prints them (TOML with units, read back by --config).
template <class S>
std::string config_text(const typename S::params& p) {
  const std::string heading = std::string(S::name) + ": " + std::string(S::description) +
                              "\nmonopod run " + std::string(S::name) + " --out DIR --config THIS_FILE.toml";
  return params::to_toml(p, heading);
}

}  // namespace monopod::cli
