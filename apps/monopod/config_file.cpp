#include "config_file.hpp"

#include <monopod/config/toml.hpp>

namespace monopod::cli {
std::vector<params::ConfigEntry> read_config_file(const std::filesystem::path& file) {
  return params::read_config_file(file);
}
}  // namespace monopod::cli
