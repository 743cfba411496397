// What a scenario is, for the registry (<monopod/scenarios/registry.hpp>) and the CLI.
//
// A scenario is a type with
//   static constexpr std::string_view name, description;
//   using params = P;    a reflected parameter set (<monopod/params.hpp>), defaults = P{}
//   using summary = R;   a reflected struct of the run's figures (JSON: summary.json)
//   static Outcome<R> run(const P&, const std::filesystem::path& out_dir);
// run() gets validated parameters and an existing out_dir, writes its logs there and
// returns its figures with a status; the CLI writes summary.json from them. A failed run
// says why in `failure` (what failed, at what simulated time, in which phase): the CLI
// prints it as one line and writes it to summary.json; the scenario keeps its logs up to
// the failure and leaves every figure of a phase that did not complete empty (null).
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

#include <monopod/integrators/step_status.hpp>
#include <monopod/params.hpp>
#include <monopod/signal.hpp>

namespace monopod::scenarios {

enum class Status { ok, failed };

// Why a run failed: "the integrator refused the step (step_size_underflow)" at t_s, in
// `phase` ("landing", "tracking springy", ...).
struct Failure {
  std::string reason;
  double t_s = 0.0;  // s, simulated time the run reached
  std::string phase;
  // The one line the CLI prints.
  [[nodiscard]] std::string line() const {
    return reason + ", at t = " + params::format_number(t_s) + " s in the " + phase + " phase";
  }
};

// The reason for a set of faults raised by a loop, with the integrator's last StepStatus
// when the integrator refused a step: "the integrator refused the step (newton_failed);
// a block computed a non-finite output".
inline std::string fault_reason(Fault faults, integrators::StepStatus status = integrators::StepStatus::ok) {
  std::string r;
  for (std::uint32_t bit = 1; bit != 0 && bit <= static_cast<std::uint32_t>(faults); bit <<= 1) {
    const auto f = static_cast<Fault>(bit);
    if (!any(static_cast<Fault>(static_cast<std::uint32_t>(faults) & bit))) continue;
    r += (r.empty() ? "" : "; ") + std::string(describe(f));
    if (f == Fault::integrator_failure && status != integrators::StepStatus::ok)
      r += std::string(" (") + integrators::to_string(status) + ")";
  }
  return r.empty() ? std::string("no fault") : r;
}

template <class Summary>
struct Outcome {
  Summary summary;
  Status status = Status::ok;
  std::optional<Failure> failure;  // set when status == failed
};

// The failure of a loop phase that raised `faults` (none: no failure), at the time t it
// reached, with the integrator's last StepStatus.
inline std::optional<Failure> failure_of(Fault faults, integrators::StepStatus status, double t, std::string phase) {
  if (!any(faults)) return std::nullopt;
  return Failure{fault_reason(faults, status), t, std::move(phase)};
}

// A run's outcome: failed exactly when it has a failure.
template <class Summary>
Outcome<Summary> outcome(Summary s, std::optional<Failure> failure) {
  const Status st = failure ? Status::failed : Status::ok;
  return Outcome<Summary>{std::move(s), st, std::move(failure)};
}

template <class S>
concept Scenario = requires {
  { S::name } -> std::convertible_to<std::string_view>;
  { S::description } -> std::convertible_to<std::string_view>;
  typename S::params;
  typename S::summary;
} && params::Reflected<typename S::params> && params::Reflected<typename S::summary> &&
    requires(const typename S::params& p, const std::filesystem::path& out) {
      { S::run(p, out) } -> std::same_as<Outcome<typename S::summary>>;
    };

// A compile-time list of scenarios; for_each calls f(std::type_identity<S>{}) in order.
template <class... S>
struct scenario_list {
  static_assert((Scenario<S> && ...), "scenario_list: each entry should model monopod::scenarios::Scenario "
                                      "(name, description, params, summary, run)");
  static constexpr std::size_t size = sizeof...(S);
  template <class F>
  static void for_each(F&& f) {
    (f(std::type_identity<S>{}), ...);
  }
};

}  // namespace monopod::scenarios
