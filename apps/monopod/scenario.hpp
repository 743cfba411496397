// The scenario registry behind `monopod list` and `monopod run`.
//
// A scenario is a named experiment with a set of tunable numeric parameters (each with a
// default, unit and description). `run` takes values from --config FILE (a JSON object
// of name: number) and then from --set NAME=VALUE, rejecting unknown names and malformed
// numbers with a message naming the word and listing what is accepted.
#pragma once

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace monopod::cli {

struct Parameter {
  std::string name;
  double value;
  std::string unit;
  std::string description;
};

// Values of a scenario's parameters after defaults, --config and --set.
class ParameterSet {
 public:
  explicit ParameterSet(std::vector<Parameter> defaults);
  // Sets a known parameter; unknown name -> std::invalid_argument listing the accepted ones.
  void set(std::string_view name, double value);
  // Parses "NAME=VALUE"; malformed -> std::invalid_argument naming the word.
  void set_from_assignment(std::string_view assignment);
  void load_json_file(const std::filesystem::path& path);
  double operator[](std::string_view name) const;
  const std::vector<Parameter>& all() const noexcept { return params_; }
  std::string accepted_names() const;

 private:
  std::vector<Parameter> params_;
};

// Parses a finite double from the whole of `word`, or throws naming `what` and the word.
double parse_number(std::string_view word, std::string_view what);

struct Scenario {
  std::string name;
  std::string description;
  std::vector<Parameter> (*defaults)();
  // Runs into out_dir (created). Returns the process exit status (0: success).
  int (*run)(const ParameterSet& params, const std::filesystem::path& out_dir);
};

// All registered scenarios, in the order `list` shows them.
std::span<const Scenario> scenarios();

}  // namespace monopod::cli
