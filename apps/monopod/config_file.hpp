// --config FILE.toml|FILE.json, read in one translation unit (config_file.cpp) so that the
// TOML parser is compiled once.
#pragma once

#include <filesystem>
#include <vector>

#include <monopod/config/json.hpp>

namespace monopod::cli {
// params::read_config_file: the typed entries of the file, one-line errors naming it.
std::vector<params::ConfigEntry> read_config_file(const std::filesystem::path& file);
}  // namespace monopod::cli
