// Toy scenario: the smallest complete pipeline (plant | PD law through the closed-loop
// runner and logger), compared with the closed-form response of the closed loop
//   m x'' + (c + kd) x' + (k + kp) x = kp r,  x(0) = x'(0) = 0.
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include <monopod/integrators/rk4.hpp>
#include <monopod/monopod.hpp>

#include <monopod/scenarios/damped_oscillator.hpp>
#include "scenarios.hpp"

namespace monopod::cli {

std::vector<Parameter> damped_oscillator_defaults() {
  return {{"kp", 12.0, "N/m", "proportional gain"},
          {"kd", 3.0, "N s/m", "derivative gain"},
          {"reference", 1.0, "m", "set point"},
          {"duration", 5.0, "s", "simulated time"},
          {"tick", 1e-3, "s", "controller period (continuous law, RK4 one step per tick)"}};
}

int run_damped_oscillator(const ParameterSet& p, const std::filesystem::path& out) {
  const toy::DampedOscillator plant{};
  const toy::PdLaw law{p["kp"], p["kd"], p["reference"]};
  sim::ClosedLoop loop{plant, law, integrators::Rk4<2>{}, {p["tick"], sim::Mode::continuous, 1}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  const auto rows = static_cast<std::size_t>(p["duration"] / p["tick"]) + 2;
  sim::Logger<sig::t, sig::q<1>, sig::dq<1>, sig::tau<1>> log{rows};
  const Fault faults = loop.run_until(p["duration"], [&](const auto& l) { log.record(l.bus()); });
  log.record(loop.bus());
  log.write_csv((out / "log.csv").string());

  // Closed form of the linear closed loop.
  const double m = plant.m, c = plant.c + law.kd, k = plant.k + law.kp;
  const double x_ss = law.kp * law.reference / k;
  const double sigma = c / (2 * m), wd = std::sqrt(k / m - sigma * sigma);
  double max_err = 0.0;
  for (std::size_t r = 0; r < log.rows(); ++r) {
    const double t = log.value<sig::t>(r);
    const double exact = x_ss - x_ss * std::exp(-sigma * t) * (std::cos(wd * t) + sigma / wd * std::sin(wd * t));
    max_err = std::max(max_err, std::abs(log.value<sig::q<1>>(r) - exact));
  }
  const nlohmann::json summary = {{"final_position_m", loop.state().x(0)},
                                  {"steady_state_closed_form_m", x_ss},
                                  {"max_error_vs_closed_form_m", max_err},
                                  {"ticks", loop.state().ticks},
                                  {"rhs_evaluations", loop.integrator().stats().rhs_evals},
                                  {"faults", static_cast<unsigned>(faults)}};
  std::ofstream(out / "summary.json") << summary.dump(2) << '\n';
  std::printf("damped-oscillator: final x = %.6f m (closed form %.6f), max error %.3g m, %ld ticks\n",
              loop.state().x(0), x_ss, max_err, loop.state().ticks);
  return any(faults) ? 1 : 0;
}

}  // namespace monopod::cli
