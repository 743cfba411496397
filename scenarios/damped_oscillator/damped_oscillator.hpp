// The damped-oscillator scenario: the toy pipeline of <monopod/robots/toy/damped_oscillator.hpp>
// (a PD law on a damped oscillator) against its closed form.
#pragma once

#include <cmath>
#include <filesystem>
#include <string_view>

#include <monopod/monopod.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>
#include <monopod/params.hpp>
#include <scenarios/scenario.hpp>


namespace monopod::scenarios {

struct DampedOscillatorParams {
  MONOPOD_PARAMS(DampedOscillatorParams,
    (double, kp, 12.0, "N/m", non_negative, "proportional gain"),
    (double, kd, 3.0, "N s/m", non_negative, "derivative gain"),
    (double, reference, 1.0, "m", any, "set point"),
    (double, duration, 5.0, "s", positive, "simulated time"),
    (double, tick, 1e-3, "s", positive, "controller period (continuous law, RK4 one step per tick)"))
};

struct DampedOscillatorSummary {
  MONOPOD_PARAMS(DampedOscillatorSummary,
    (double, final_position_m, NAN, "m", any, "x at the end"),
    (double, steady_state_closed_form_m, NAN, "m", any, "kp r / (k + kp)"),
    (double, max_error_vs_closed_form_m, NAN, "m", any, "max |x - closed form| over the logged ticks"),
    (long, ticks, 0, "-", any, "controller ticks"),
    (long, rhs_evaluations, 0, "-", any, "right-hand side evaluations"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits raised"))
};

// The registry entry (see scenario.hpp); run() is scenarios/damped_oscillator/run.cpp.
struct DampedOscillator {
  static constexpr std::string_view name = "damped-oscillator";
  static constexpr std::string_view description =
      "Toy pipeline: PD law on a damped oscillator, against its closed form";
  using params = DampedOscillatorParams;
  using summary = DampedOscillatorSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  static RunLength run_length(const params& p) { return {p.duration, p.tick, {{"duration", p.duration, "s"}}}; }
};

}  // namespace monopod::scenarios
