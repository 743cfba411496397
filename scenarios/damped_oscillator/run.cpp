// `monopod run damped-oscillator`: the smallest complete pipeline (plant | PD law through
// the closed-loop runner and logger), compared with the closed-form response of the
// closed loop  m x'' + (c + kd) x' + (k + kp) x = kp r,  x(0) = x'(0) = 0. Writes log.csv.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <monopod/integrators/rk4.hpp>
#include <monopod/monopod.hpp>
#include <scenarios/damped_oscillator/damped_oscillator.hpp>

namespace monopod {

namespace {
// x(t) of m x'' + c x' + k x = k x_ss from rest at 0 (m, c, k > 0), for every damping ratio:
// with sigma = c / 2m and d = sigma^2 - k/m,
//   x / x_ss = 1 - e^(-sigma t) (cos(w t) + sigma sin(w t) / w),    w = sqrt(-d) (under-damped)
//            = 1 - e^(-sigma t) (1 + sigma t)                                    (critical)
//            = 1 - e^(-sigma t) (cosh(a t) + sigma sinh(a t) / a),  a = sqrt(d)  (over-damped),
// the last written with exponents that never overflow (a < sigma) and, for a t small, with
// expm1 so that sinh(a t) / a loses no digits near critical damping.
double closed_form(double m, double c, double k, double x_ss, double t) {
  const double sigma = c / (2 * m), d = sigma * sigma - k / m;
  double decay;  // e^(-sigma t) (...) above
  if (d < 0) {
    const double w = std::sqrt(-d);
    decay = std::exp(-sigma * t) * (std::cos(w * t) + sigma * std::sin(w * t) / w);
  } else if (d == 0) {
    decay = std::exp(-sigma * t) * (1 + sigma * t);
  } else {
    const double a = std::sqrt(d);
    const double slow = std::exp((a - sigma) * t), fast = std::exp(-(a + sigma) * t);
    const double cosh_part = 0.5 * (slow + fast);
    const double sinh_over_a = 2 * a * t > 1 ? (slow - fast) / (2 * a) : fast * std::expm1(2 * a * t) / (2 * a);
    decay = cosh_part + sigma * sinh_over_a;
  }
  return x_ss * (1 - decay);
}
}  // namespace

scenarios::Outcome<scenarios::DampedOscillatorSummary> scenarios::DampedOscillator::run(
    const DampedOscillatorParams& p, const std::filesystem::path& out) {
  const toy::DampedOscillator plant{};
  const toy::PdLaw law{p.kp, p.kd, p.reference};
  sim::ClosedLoop loop{plant, law, integrators::Rk4<2>{}, {p.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  // At most max_run_ticks rows: validate<DampedOscillator> refused longer runs.
  const auto rows = static_cast<std::size_t>(p.duration / p.tick) + 2;
  sim::Logger<sig::t, toy::position, toy::velocity, toy::force> log{rows};
  // One tick at a time, so that the run stops at the first fault: the tick-start bus is
  // logged only once its tick has gone through, and the failure's time is that tick's start.
  Fault faults = Fault::none;
  double t_fault = NAN;  // the start of the tick that raised the first fault
  while (loop.state().t < p.duration - 0.5 * p.tick) {
    const auto bus = loop.bus();
    const double t = loop.state().t;
    faults = loop.run_until(std::min(p.duration, t + p.tick));
    if (any(faults)) {
      t_fault = t;
      break;
    }
    log.record(bus);
  }
  if (!any(faults)) log.record(loop.bus());
  if (!out.empty()) log.write_csv((out / "log.csv").string());  // empty: compute only (sweeps)

  const double m = plant.m, c = plant.c + law.kd, k = plant.k + law.kp;
  const double x_ss = law.kp * law.reference / k;
  double max_err = 0.0;
  bool finite = true;  // an error that is not a number is not dropped by the max
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double err = std::abs(log.value<sig::q<1>>(r) - closed_form(m, c, k, x_ss, log.value<sig::t>(r)));
    finite = finite && std::isfinite(err);
    max_err = std::max(max_err, err);
  }
  if (!finite) max_err = NAN;
  DampedOscillatorSummary s;
  s.final_position_m = loop.state().x(0);
  s.steady_state_closed_form_m = x_ss;
  s.max_error_vs_closed_form_m = max_err;
  s.ticks = loop.state().ticks;
  s.rhs_evaluations = loop.integrator().stats().rhs_evals;
  s.faults = static_cast<unsigned>(faults);
  auto failure = failure_of(faults, loop.last_status(), t_fault, "run");
  if (failure) {
    s.max_error_vs_closed_form_m = NAN;  // not over the whole run: not a figure
  } else if (!out.empty()) {
    std::printf("damped-oscillator: final x = %.6f m (closed form %.6f), max error %.3g m, %ld ticks\n",
                s.final_position_m, x_ss, max_err, s.ticks);
  }
  return outcome(s, std::move(failure));
}

}  // namespace monopod
