// What a scenario is, for the registry (<monopod/scenarios/registry.hpp>) and the CLI.
//
// A scenario is a type with
//   static constexpr std::string_view name, description;
//   using params = P;    a reflected parameter set (<monopod/params.hpp>), defaults = P{}
//   using summary = R;   a reflected struct of the run's figures (JSON: summary.json)
//   static Outcome<R> run(const P&, const std::filesystem::path& out_dir);
// run() gets validated parameters and an existing out_dir, writes its logs there and
// returns its figures with a status; the CLI writes summary.json from them.
#pragma once

#include <concepts>
#include <cstddef>
#include <filesystem>
#include <string_view>
#include <type_traits>

#include <monopod/params.hpp>

namespace monopod::scenarios {

enum class Status { ok, failed };

template <class Summary>
struct Outcome {
  Summary summary;
  Status status = Status::ok;
};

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
