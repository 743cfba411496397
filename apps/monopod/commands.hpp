// Subcommands of the monopod CLI. Each registers itself on the CLI11 app; its callback
// throws std::invalid_argument (or a CLI11 error) with a one-line message on bad input,
// which main() prints and turns into a non-zero exit status.
#pragma once

#include <CLI/CLI.hpp>

namespace monopod::cli {
void add_list(CLI::App& app);
void add_run(CLI::App& app);
void add_inspect(CLI::App& app);
void add_balance_point(CLI::App& app);
void add_sweep(CLI::App& app);
void add_blocks(CLI::App& app);
}  // namespace monopod::cli
