// What a scenario is, for the registry (<scenarios/registry.hpp>) and the CLI.
//
// A scenario is a type with
//   static constexpr std::string_view name, description;
//   using params = P;    a reflected parameter set (<monopod/params.hpp>), defaults = P{}
//   using summary = R;   a reflected struct of the run's figures (JSON: summary.json)
//   static Outcome<R> run(const P&, const std::filesystem::path& out_dir);
//   static RunLength run_length(const P&);   how long a run is (see RunLength)
// run() gets parameters validate<S>() accepted and an existing out_dir, writes its logs there and
// returns its figures with a status; the CLI writes summary.json from them. With an empty
// out_dir it only computes: no file written, nothing printed (`monopod sweep` runs it so,
// many times, on several threads at once: run() must not touch shared mutable state). A failed run
// says why in `failure` (what failed, at what simulated time, in which phase): the CLI
// prints it as one line and writes it to summary.json; the scenario keeps its logs up to
// the failure and leaves every figure of a phase that did not complete empty (null).
#pragma once

#include <algorithm>
#include <chrono>
#include <concepts>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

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
    return reason + (std::isfinite(t_s) ? ", at t = " + params::format_number(t_s) + " s" : std::string()) +
           " in the " + phase + " phase";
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

// One row of a scenario's table of the paper's figures beside ours: the CLI prints it,
// `run all` gathers every scenario's, summary.json carries it ("paper_table"). `ours` is
// empty when the figure did not happen; `note` says in a sentence why ours differs.
struct FigureRow {
  std::string quantity;
  std::string paper;            // as the paper states it ("2.5091 s", "about 6 cm", "(figure only)")
  std::optional<double> ours;   // in `unit`
  std::string unit;
  std::string note;             // empty: no difference to explain
  bool key = false;             // one of the scenario's key figures (the `run all` table)
};

template <class Summary>
struct Outcome {
  Summary summary;
  Status status = Status::ok;
  std::optional<Failure> failure;  // set when status == failed
  std::vector<FigureRow> figures;  // the paper's figures beside ours (may be empty)
};

// Progress of a long run, on stderr, for whoever runs a scenario: scenarios report their
// phase and simulated time; the sink decides what to show. Per thread (runs on other
// threads show nothing unless their thread sets a sink), off unless the CLI turns it on.
// Cheap to call every tick: it looks at the wall clock every 256 calls.
class Progress {
 public:
  enum class Style { off, terminal, lines };
  void configure(Style style) noexcept { style_ = style; }
  // A new phase covering simulated time [t_from, t_to] (s).
  void phase(const char* name, double t_from, double t_to) noexcept {
    if (style_ == Style::off) return;
    finish_line();
    phase_ = name;
    t_from_ = t_from;
    t_to_ = t_to;
    if (started_ && style_ == Style::lines) print(t_from);
  }
  void at(double t) noexcept {
    if (style_ == Style::off || (++calls_ & 255u) != 0) return;
    const double w = wall();
    if (!started_) {
      if (w < 1.0) return;  // runs shorter than a second show nothing
      started_ = true;
    }
    if (w - last_print_ < (style_ == Style::terminal ? 0.1 : 5.0)) return;
    print(t);
  }
  // The run is over: end the line a terminal redraws.
  void done() noexcept { finish_line(); }

 private:
  double wall() const noexcept {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void print(double t) noexcept {
    last_print_ = wall();
    const double span = t_to_ - t_from_;
    const double frac = span > 0 ? std::clamp((t - t_from_) / span, 0.0, 1.0) : 1.0;
    if (style_ == Style::terminal) {
      char bar[21];
      const int filled = static_cast<int>(frac * 20);
      for (int i = 0; i < 20; ++i) bar[i] = i < filled ? '#' : '.';
      bar[20] = 0;
      std::fprintf(stderr, "\r  [%s] %-18s t = %7.3f / %.3f s   wall %6.1f s ", bar, phase_, t, t_to_, last_print_);
      open_line_ = true;
    } else {
      std::fprintf(stderr, "  %s: t = %.3f / %.3f s (%3.0f %%), wall %.1f s\n", phase_, t, t_to_, 100 * frac,
                   last_print_);
    }
    std::fflush(stderr);
  }
  void finish_line() noexcept {
    if (open_line_) std::fprintf(stderr, "\n");
    open_line_ = false;
  }
  Style style_ = Style::off;
  const char* phase_ = "";
  double t_from_ = 0, t_to_ = 0, last_print_ = -1e9;
  unsigned calls_ = 0;
  bool started_ = false, open_line_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};
// The calling thread's progress sink (off by default).
inline Progress& progress() noexcept {
  thread_local Progress p;
  return p;
}

// The failure of a loop phase that raised `faults` (none: no failure), at the time t it
// reached, with the integrator's last StepStatus.
inline std::optional<Failure> failure_of(Fault faults, integrators::StepStatus status, double t, std::string phase) {
  if (!any(faults)) return std::nullopt;
  return Failure{fault_reason(faults, status), t, std::move(phase)};
}

// A run's outcome: failed exactly when it has a failure.
template <class Summary>
Outcome<Summary> outcome(Summary s, std::optional<Failure> failure, std::vector<FigureRow> figures = {}) {
  const Status st = failure ? Status::failed : Status::ok;
  return Outcome<Summary>{std::move(s), st, std::move(failure), std::move(figures)};
}

// How long a run is, for the one run-length check every run and every sweep point goes
// through (scenarios::validate, below): the simulated time whose logs are kept in memory
// together, the controller tick, and how many simulations one run makes (a map's cells and
// variants). Each scenario says so in `static RunLength run_length(const params&)`; the
// check is made in double, so no count wraps, before anything is allocated.
struct RunLength {
  // A parameter that sets the length: its path (the user's spelling is looked up), value, unit.
  struct From {
    std::string path;
    double value;
    std::string unit;
  };
  RunLength(double seconds_, double tick_, std::vector<From> from, std::string tick_path_ = "tick")
      : seconds(seconds_), tick(tick_), seconds_from(std::move(from)), tick_path(std::move(tick_path_)) {}
  double seconds = 0.0;                  // s, simulated time one simulation logs
  double tick = 0.0;                     // s, controller tick (one log row per tick)
  std::vector<From> seconds_from;        // what sets `seconds`, in the message's order
  std::string tick_path = "tick";
  double simulations = 1.0;              // simulations one run makes
  std::vector<From> simulations_from;    // what sets `simulations`
  std::string simulations_per = "";      // e.g. "6 per cell"
};

// A run logs at most this many ticks (one row each, allocated before it starts) ...
inline constexpr double max_run_ticks = 1e7;  // 10^4 s at 1 ms, about 4 GB of springy-leg logs
// ... and makes at most this many simulations.
inline constexpr double max_run_simulations = 1e5;

namespace detail {
inline std::string from_text(const std::vector<RunLength::From>& from, const params::Names& n) {
  std::string s;
  for (const auto& f : from)
    s += (s.empty() ? "" : ", ") + n(f.path) + " = " + params::format_number(f.value) +
         (f.unit.empty() || f.unit == "-" ? "" : " " + f.unit);
  return s;
}
}  // namespace detail

// Throws std::invalid_argument, naming the parameters as the user wrote them, unless the run
// is at least one tick and at most max_run_ticks long and makes at most max_run_simulations.
inline void check_run_length(const RunLength& r, const params::Names& n) {
  const double ticks = r.seconds / r.tick;  // finite positive inputs: inf at worst, never a wrap
  const std::string what = "the run would be " + params::format_number(r.seconds) + " s long (" +
                           detail::from_text(r.seconds_from, n) + (r.seconds_from.empty() ? "" : ", ") +
                           n(r.tick_path) + " = " + params::format_number(r.tick) + " s)";
  if (!(ticks <= max_run_ticks))
    throw std::invalid_argument(what + ": its logs would need " + params::format_number(std::floor(ticks)) +
                                " rows, should be at most " + params::format_number(max_run_ticks));
  if (!(ticks >= 1.0))
    throw std::invalid_argument(what + ": shorter than one tick, should be at least one tick (" + n(r.tick_path) +
                                " <= " + params::format_number(r.seconds) + " s)");
  if (!(r.simulations <= max_run_simulations))
    throw std::invalid_argument("the run would make " + params::format_number(r.simulations) + " simulations (" +
                                detail::from_text(r.simulations_from, n) +
                                (r.simulations_per.empty() ? "" : ", " + r.simulations_per) + "), should be at most " +
                                params::format_number(max_run_simulations));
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
      { S::run_length(p) } -> std::same_as<RunLength>;
    };

// The checks every run and every sweep point of S goes through before it starts: each
// parameter's bounds and relations (params::validate), then the run's length.
// A scenario may add `static void preflight(const params&, const params::Names&)`: checks of
// derived quantities (a robot that balances at all) that throw std::invalid_argument naming
// the parameters as the user wrote them, before the run rather than from inside it.
template <Scenario S>
void validate(const typename S::params& p, const params::Spelling* spelling = nullptr) {
  params::validate(p, spelling);
  const params::Names names{spelling, ""};
  check_run_length(S::run_length(p), names);
  if constexpr (requires { S::preflight(p, names); }) S::preflight(p, names);
}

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
