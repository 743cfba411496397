// realtime_loop: the composed balance controller in a periodic real-time loop, against the
// simulated floating robot stepped in lock-step, sampled at 1 kHz two ways.
//
// Each tick: sleep to an absolute deadline (clock_nanosleep, CLOCK_MONOTONIC,
// TIMER_ABSTIME), sense (plant outputs into a sensor bus), compute (monopod::Controller,
// one tick() = evaluate + update: the timed "latency"), then let the simulated plant
// advance one tick under the held torque (RK4 substeps, as a real robot would move between
// samples). A tick whose work ends after the next deadline is a deadline miss. SCHED_FIFO
// and mlockall are requested and, when refused (no CAP_SYS_NICE / RLIMIT_MEMLOCK in a
// container), reported with the errno text: the loop then runs as an ordinary process and
// its jitter shows it.
// The two controllers (the torque is held between ticks in both, as firmware does):
//   held 1 kHz:  laws::icra_balance (Command | PreviewFilter | ZeroInsertion | BalanceLaw |
//                TorqueMap), everything at 1 kHz. It falls on fast commands: the first
//                time the foot unloads, the law becomes a loop too fast for a 1 ms hold.
//   sampled:     the preview window at 1 kHz (PreviewFilter inside monopod::Decimated), the
//                law and torque map at --inner-rate x 1 kHz, the torque of unloaded ticks
//                predicted one tick on (laws::SampledTorque); docs/modeling.md, "A sampled
//                controller at 1 kHz". The loop then wakes at the inner rate.
// --command icra runs the whole ICRA 2021 tracking sequence (the springy-leg scenario's).
// Nothing is allocated inside the loop: the sample buffers are sized before it starts.
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include <monopod/closed_loop.hpp>
#include <monopod/compose.hpp>
#include <monopod/controller.hpp>
#include <monopod/decimate.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>
#include <monopod/rename.hpp>

using namespace monopod;

namespace {

using Robot = robots::SpringyDip<double>;
using SpringyPlant = robots::ContactPlant<Robot>;
constexpr int NX = SpringyPlant::state_size;
constexpr int kWindow = 2048;  // preview samples (2.048 s at 1 kHz, 0.2048 s at 10 kHz)

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
timespec to_timespec(std::int64_t ns) {
  return timespec{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// hold: qc = 0 (the robot stands at its balance point); ramp: after 0.2 s, qc goes to
// 0.3 rad at 1 rad/s, holds 0.5 s and comes back; icra: the ICRA 2021 tracking sequence
// (ramps at 4, 2 and 1 rad/s between -1 and 1 rad, a 1 Hz sine) from t = 1 s, as in the
// springy-leg scenario (1 s after the controller starts), so that the preview can lean the
// robot before the first 4 rad/s ramp: started at 0.2 s its first lean is a step.
laws::Schedule<double, 16> make_schedule(const std::string& command) {
  if (command == "icra") return laws::icra2021_tracking<double>(1.0);
  laws::Schedule<double, 16> schedule(0.2, 0.0);
  if (command == "ramp") schedule.ramp(1.0, 0.3).hold(0.5).ramp(1.0, 0.0);
  return schedule;
}
laws::IcraBalanceOptions options() {
  laws::IcraBalanceOptions o;
  o.qa_min = -1.5;
  o.qa_max = 1.5;
  return o;
}
// Everything at `tick`, the torque held.
auto held_controller(const Robot& robot, double tick, const laws::Schedule<double, 16>& schedule) {
  return Controller{laws::icra_balance<kWindow>(robot, schedule, tick, options()), tick};
}
// The preview window at `tick`, the law and torque map `inner` times per tick, the unloaded
// ticks' torque predicted (fast-loop rate 9500 1/s, docs/modeling.md).
auto sampled_controller(const Robot& robot, double tick, int inner, const laws::Schedule<double, 16>& schedule) {
  const auto o = options();
  const laws::PreviewFilter<kWindow> filter{tick, laws::balanced_tc_table(robot, robots::Angle::relative, o.qa_min, o.qa_max)};
  const double inner_tick = tick / inner;
  auto chain = laws::Command{schedule, filter.preview_horizon()} | Decimated<laws::PreviewFilter<kWindow>>{filter, inner} |
               laws::ZeroInsertion<double>{o.zero2, o.zero3} |
               laws::BalanceLaw<double, robots::Angle::relative, Robot>{robot, o.poles} |
               rename<sig::tau3, tag::tau3_demand>(laws::TorqueMap<double, Robot>{robot}) |
               laws::SampledTorque<double>{true, 9500.0, inner_tick};
  return Controller{chain, inner_tick};
}
using Sensors = bus_of<double, SpringyPlant::outputs>;  // what the robot's sensors give
using Actuators = bus<double, sig::tau3>;               // what the controller commands

struct Percentiles {
  double p50, p99, max;
};
Percentiles percentiles(std::vector<std::int64_t>& v) {
  if (v.empty()) return {NAN, NAN, NAN};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return static_cast<double>(v[static_cast<std::size_t>(q * (v.size() - 1))]); };
  return {at(0.5) * 1e-3, at(0.99) * 1e-3, static_cast<double>(v.back()) * 1e-3};  // us
}

struct RunResult {
  const char* name;
  double rate_hz;  // loop rate
  long ticks, misses;
  Percentiles latency, jitter, plant;
  double final_q3, final_qc, final_foot_y, max_lag, t_fell;
  bool faulted, fell;
};

// rate_hz: the loop's rate; make(): the controller, ticked at that rate.
template <class MakeController>
RunResult run(const char* name, const SpringyPlant& plant, double rate_hz, double seconds, double plant_dt,
              MakeController&& make) {
  const double tick = 1.0 / rate_hz;
  const int substeps = std::max(1, static_cast<int>(std::lround(tick / plant_dt)));
  auto ctrl = make();
  ctrl.initialize(0.0);  // states reset, command and preview window primed

  // Standing at the balance point, foot at the static contact depth.
  const Eigen::Vector3d qj = robots::balance_point(plant.robot(), 0.0, robots::Angle::relative).q;
  const double weight = plant.robot().total_mass() * plant.robot().params().g;
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, -std::cbrt(std::pow(weight / plant.ground().params().Kn, 2.0)), qj(0), qj(1), 0.0;
  dq.setZero();
  SpringyPlant::vector x = SpringyPlant::pack(q, dq);

  Sensors sensors{};
  Actuators actuators{};
  integrators::Rk4<NX> rk4;
  const auto rhs = [&](double t, const SpringyPlant::vector& xs, SpringyPlant::vector& dx) {
    const port_view<SpringyPlant, Actuators, SpringyPlant::inputs, false> u{actuators};
    plant.derivative(t, xs, u, dx);
  };
  auto f = rhs;

  const long ticks = static_cast<long>(std::lround(seconds * rate_hz));
  std::vector<std::int64_t> latency(static_cast<std::size_t>(ticks)), jitter(latency.size()), plant_ns(latency.size());
  long misses = 0;
  bool faulted = false, fell = false;
  double max_lag = 0.0;  // rad, largest |q3 - qc| (the command leads qa by the lag 1/20 s)
  double t_fell = NAN;
  const auto period = static_cast<std::int64_t>(std::llround(tick * 1e9));
  const std::int64_t start = now_ns() + 10'000'000;  // first deadline 10 ms out
  for (long k = 0; k < ticks; ++k) {
    const std::int64_t deadline = start + k * period;
    const timespec ts = to_timespec(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
    const std::int64_t woke = now_ns();
    const double t = static_cast<double>(k) * tick;
    const port_view<SpringyPlant, Sensors, SpringyPlant::outputs, true> y{sensors};
    plant.output(t, x, y);
    const std::int64_t c0 = now_ns();
    ctrl.tick(sensors);  // evaluate at t, advance one period
    const std::int64_t c1 = now_ns();
    get<sig::tau3>(actuators) = ctrl.template output<sig::tau3>();
    if (!std::isfinite(get<sig::tau3>(actuators))) {
      get<sig::tau3>(actuators) = 0.0;
      faulted = true;
    }
    double ts_sim = t;
    for (int i = 0; i < substeps; ++i)
      if (rk4.step(f, ts_sim, x, tick / substeps) != integrators::StepStatus::ok) faulted = true;
    // Fallen: the torso past 1.6 rad from the leg, the foot 20 cm up, or a non-finite state.
    if (!fell && (!x.allFinite() || std::abs(x(4)) > 1.6 || x(1) > 0.2)) {
      fell = true;
      t_fell = t + tick;
    }
    max_lag = std::max(max_lag, std::abs(x(4) - ctrl.template output<sig::qc>()));
    const std::int64_t done = now_ns();
    latency[static_cast<std::size_t>(k)] = c1 - c0;
    jitter[static_cast<std::size_t>(k)] = woke - deadline;
    plant_ns[static_cast<std::size_t>(k)] = done - c1;
    if (done > deadline + period) ++misses;
  }
  RunResult r{name, rate_hz, ticks, misses, percentiles(latency), percentiles(jitter), percentiles(plant_ns), x(4),
              ctrl.template output<sig::qc>(), x(1), max_lag, t_fell, faulted, fell};
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"monopod real-time loop: the balance controller sampled at 1 kHz (held, and with the sampled design) "
               "against the simulated robot"};
  double seconds = 2.0, plant_dt = 1e-4;
  int inner = 10;
  std::string command = "hold";
  app.add_option("--seconds", seconds, "duration of each run [s] (icra: the whole sequence by default)")
      ->check(CLI::PositiveNumber);
  app.add_option("--command", command,
                 "hold (qc = 0), ramp (0 -> 0.3 rad -> 0 at 1 rad/s) or icra (the ICRA 2021 tracking sequence)")
      ->check(CLI::IsMember({"hold", "ramp", "icra"}));
  app.add_option("--inner-rate", inner, "sampled: law and torque map ticks per 1 ms preview tick")
      ->check(CLI::Range(1, 100));
  app.add_option("--plant-dt", plant_dt, "RK4 substep of the simulated plant [s]")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const auto schedule = make_schedule(command);
  if (command == "icra" && app.count("--seconds") == 0) seconds = schedule.t_end() + 0.5;
  constexpr int priority = 80;  // above ordinary real-time helpers, below the kernel's own

  // Before any large allocation, so that MCL_FUTURE covers the buffers too.
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0)
    std::printf("mlockall(MCL_CURRENT|MCL_FUTURE) refused: %s (pages may fault in the loop)\n", std::strerror(errno));
  else
    std::printf("mlockall: memory locked\n");
  sched_param sp{};
  sp.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
    std::printf("SCHED_FIFO priority %d refused: %s (running under the default scheduler)\n", priority,
                std::strerror(errno));
  else
    std::printf("SCHED_FIFO priority %d\n", priority);

  const SpringyPlant plant{Robot{robots::presets::icra2021()}, contact::Compliant{}};
  constexpr double preview_rate = 1000.0;  // Hz
  const Robot& robot = plant.robot();
  const RunResult runs[] = {
      run("held 1 kHz", plant, preview_rate, seconds, plant_dt,
          [&] { return held_controller(robot, 1.0 / preview_rate, schedule); }),
      run("sampled", plant, preview_rate * inner, seconds, plant_dt,
          [&] { return sampled_controller(robot, 1.0 / preview_rate, inner, schedule); })};

  std::printf("\ncommand %s, %.2f s; sampled: preview 1 kHz, law and torque map at %d kHz\n", command.c_str(), seconds,
              inner);
  std::printf("%-11s %8s %8s | %-26s | %-26s | %-10s | %7s | %s\n", "controller", "loop", "ticks",
              "controller latency us", "wake-up jitter us", "plant us", "missed", "end state");
  std::printf("%-11s %8s %8s | %8s %8s %8s | %8s %8s %8s | %10s | %7s |\n", "", "", "", "p50", "p99", "max", "p50",
              "p99", "max", "p50", "");
  for (const auto& r : runs) {
    if (r.fell) {
      std::printf("%-11s %5.0f Hz %8ld | %8.2f %8.2f %8.2f | %8.1f %8.1f %8.1f | %10.2f | %7ld | FELL at t = %.3f s%s\n",
                  r.name, r.rate_hz, r.ticks, r.latency.p50, r.latency.p99, r.latency.max, r.jitter.p50, r.jitter.p99,
                  r.jitter.max, r.plant.p50, r.misses, r.t_fell, r.faulted ? ", FAULT" : "");
      continue;
    }
    std::printf("%-11s %5.0f Hz %8ld | %8.2f %8.2f %8.2f | %8.1f %8.1f %8.1f | %10.2f | %7ld | tracks: q3 %.3f (qc %.3f) "
                "rad, max |q3 - qc| %.3f rad, foot y %.2e m%s\n",
                r.name, r.rate_hz, r.ticks, r.latency.p50, r.latency.p99, r.latency.max, r.jitter.p50, r.jitter.p99,
                r.jitter.max, r.plant.p50, r.misses, r.final_q3, r.final_qc, r.max_lag, r.final_foot_y,
                r.faulted ? ", FAULT" : "");
  }
  return 0;
}
