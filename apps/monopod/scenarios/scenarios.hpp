// Declarations of the scenario entry points registered in registry.cpp.
#pragma once

#include <filesystem>
#include <vector>

#include "../scenario.hpp"

namespace monopod::cli {
std::vector<Parameter> damped_oscillator_defaults();
int run_damped_oscillator(const ParameterSet& params, const std::filesystem::path& out);
std::vector<Parameter> springy_leg_defaults();
int run_springy_leg(const ParameterSet& params, const std::filesystem::path& out);
}  // namespace monopod::cli
