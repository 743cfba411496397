#include "scenario.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace monopod::cli {

ParameterSet::ParameterSet(std::vector<Parameter> defaults) : params_{std::move(defaults)} {}

std::string ParameterSet::accepted_names() const {
  std::string names;
  for (const auto& p : params_) names += (names.empty() ? "" : ", ") + p.name;
  return names.empty() ? "(none)" : names;
}

void ParameterSet::set(std::string_view name, double value) {
  for (auto& p : params_) {
    if (p.name == name) {
      p.value = value;
      return;
    }
  }
  throw std::invalid_argument("unknown parameter '" + std::string(name) + "', accepted: " + accepted_names());
}

double parse_number(std::string_view word, std::string_view what) {
  double v = 0.0;
  const auto* first = word.data();
  const auto* last = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (word.empty() || ec != std::errc{} || ptr != last || !std::isfinite(v))
    throw std::invalid_argument("malformed value '" + std::string(word) + "' for " + std::string(what) +
                                ", should be a finite number");
  return v;
}

void ParameterSet::set_from_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw std::invalid_argument("malformed --set '" + std::string(assignment) + "', should be NAME=VALUE with NAME one of: " +
                                accepted_names());
  const auto name = assignment.substr(0, eq);
  set(name, parse_number(assignment.substr(eq + 1), name));
}

void ParameterSet::load_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read config file '" + path.string() + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument("config file '" + path.string() + "' is not valid JSON: " + e.what());
  }
  if (!j.is_object())
    throw std::invalid_argument("config file '" + path.string() + "' should hold a JSON object of name: number");
  for (const auto& [key, value] : j.items()) {
    if (!value.is_number())
      throw std::invalid_argument("config value of '" + key + "' should be a number, got " + value.dump());
    set(key, value.get<double>());
  }
}

double ParameterSet::operator[](std::string_view name) const {
  for (const auto& p : params_)
    if (p.name == name) return p.value;
  throw std::logic_error("scenario asked for undeclared parameter " + std::string(name));
}

}  // namespace monopod::cli
