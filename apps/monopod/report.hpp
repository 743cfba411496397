// The figures and report.html of a run's folder: the scenario's figure script
// (scenarios/NAME/plot.py, when there is one) and scenarios/report/report.py, run by Debian's
// python3 (/usr/bin/python3 first, for its matplotlib) on DIR after `monopod run`.
//
// Where the scripts are: $MONOPOD_PLOTS_DIR, else <bindir>/../share/monopod/plots (the build
// tree and the installed tree both have them there, NAME.py copied from the scenario's
// folder), else the build tree the CLI was built in.
// Off with `--no-report` or MONOPOD_REPORT=off in the environment (batch jobs, the CLI tests).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace monopod::cli {

// Whether MONOPOD_REPORT asks for no report ("off", "0" or "no").
bool report_disabled_by_environment();

// Makes DIR's figures and DIR/report.html. Returns an empty string when it did, else one line
// saying why not (no python3, no matplotlib, a script that failed and its last message line).
std::string make_report(const std::string& scenario, const std::filesystem::path& dir);

// Runs `python3 PLOTS/script_name args...` (PLOTS found as above): empty when it exited 0,
// else one line saying why not (`monopod sweep`'s map: sweep_report.hpp).
std::string run_report_script(const std::string& script_name, const std::vector<std::string>& args);

}  // namespace monopod::cli
