// `monopod run damped-oscillator`: the smallest complete pipeline (plant | PD law through
// the closed-loop runner and logger), compared with the closed-form response of the
// closed loop  m x'' + (c + kd) x' + (k + kp) x = kp r,  x(0) = x'(0) = 0. Writes log.csv.
#include <cmath>
#include <cstdio>

#include <monopod/integrators/rk4.hpp>
#include <monopod/monopod.hpp>
#include <scenarios/damped_oscillator/damped_oscillator.hpp>

namespace monopod {

scenarios::Outcome<scenarios::DampedOscillatorSummary> scenarios::DampedOscillator::run(
    const DampedOscillatorParams& p, const std::filesystem::path& out) {
  const toy::DampedOscillator plant{};
  const toy::PdLaw law{p.kp, p.kd, p.reference};
  sim::ClosedLoop loop{plant, law, integrators::Rk4<2>{}, {p.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  const auto rows = static_cast<std::size_t>(p.duration / p.tick) + 2;
  sim::Logger<sig::t, toy::position, toy::velocity, toy::force> log{rows};
  const Fault faults = loop.run_until(p.duration, [&](const auto& l) { log.record(l.bus()); });
  log.record(loop.bus());
  if (!out.empty()) log.write_csv((out / "log.csv").string());  // empty: compute only (sweeps)

  const double m = plant.m, c = plant.c + law.kd, k = plant.k + law.kp;
  const double x_ss = law.kp * law.reference / k;
  const double sigma = c / (2 * m), wd = std::sqrt(k / m - sigma * sigma);
  double max_err = 0.0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.value<sig::t>(r);
    const double exact = x_ss - x_ss * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    max_err = std::max(max_err, std::abs(log.value<sig::q<1>>(r) - exact));
  }
  DampedOscillatorSummary s;
  s.final_position_m = loop.state().x(0);
  s.steady_state_closed_form_m = x_ss;
  s.max_error_vs_closed_form_m = max_err;
  s.ticks = loop.state().ticks;
  s.rhs_evaluations = loop.integrator().stats().rhs_evals;
  s.faults = static_cast<unsigned>(faults);
  auto failure = failure_of(faults, loop.last_status(), loop.state().t, "run");
  if (failure) {
    s.max_error_vs_closed_form_m = NAN;  // not over the whole run: not a figure
  } else if (!out.empty()) {
    std::printf("damped-oscillator: final x = %.6f m (closed form %.6f), max error %.3g m, %ld ticks\n",
                s.final_position_m, x_ss, max_err, s.ticks);
  }
  return outcome(s, std::move(failure));
}

}  // namespace monopod
