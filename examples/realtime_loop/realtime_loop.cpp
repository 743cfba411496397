// realtime_loop: the composed balance controller in a periodic real-time loop, against the
// simulated floating robot stepped in lock-step, at 1 kHz and then at 10 kHz.
//
// Each tick: sleep to an absolute deadline (clock_nanosleep, CLOCK_MONOTONIC,
// TIMER_ABSTIME), sense (plant outputs into a sensor bus), compute (monopod::Controller
// over laws::icra_balance: Command | PreviewFilter | ZeroInsertion | BalanceLaw |
// TorqueMap, one tick() = evaluate + update: the timed "latency"), then let
// the simulated plant advance one tick under the held torque (RK4 substeps, as a real
// robot would move between samples). A tick whose work ends after the next deadline is a
// deadline miss. SCHED_FIFO and mlockall are requested and, when refused (no
// CAP_SYS_NICE / RLIMIT_MEMLOCK in a container), reported with the errno text: the loop
// then runs as an ordinary process and its jitter shows it.
// The controller output is held between ticks (zero-order hold, as firmware does), unlike
// the papers' continuous controller: with --command ramp the simulated robot falls at
// 1 kHz but not at 10 kHz (see bench/README.md); the timing figures are unaffected.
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
#include <monopod/integrators/rk4.hpp>
#include <monopod/laws/laws.hpp>
#include <monopod/robots/floating_plant.hpp>
#include <monopod/robots/presets.hpp>
#include <monopod/robots/static_balance.hpp>

using namespace monopod;

namespace {

using Robot = robots::SpringyDip<double>;
using SpringyPlant = robots::FloatingPlant<Robot>;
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
// 0.3 rad at 1 rad/s, holds 0.5 s and comes back.
auto make_controller(const Robot& robot, double tick, bool ramp) {
  laws::Schedule<double, 16> schedule(0.2, 0.0);
  if (ramp) schedule.ramp(1.0, 0.3).hold(0.5).ramp(1.0, 0.0);
  laws::IcraBalanceOptions o;
  o.qa_min = -1.5;
  o.qa_max = 1.5;
  return Controller{laws::icra_balance<kWindow>(robot, schedule, tick, o), tick};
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
  double rate_hz;
  long ticks, misses;
  Percentiles latency, jitter, plant;
  double final_q3, final_qc, final_foot_y;
  bool faulted;
};

RunResult run(const SpringyPlant& plant, double rate_hz, double seconds, double plant_dt, bool ramp) {
  const double tick = 1.0 / rate_hz;
  const int substeps = std::max(1, static_cast<int>(std::lround(tick / plant_dt)));
  auto ctrl = make_controller(plant.robot(), tick, ramp);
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
  bool faulted = false;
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
    get<sig::tau3>(actuators) = ctrl.output<sig::tau3>();
    if (!std::isfinite(get<sig::tau3>(actuators))) {
      get<sig::tau3>(actuators) = 0.0;
      faulted = true;
    }
    double ts_sim = t;
    for (int i = 0; i < substeps; ++i)
      if (rk4.step(f, ts_sim, x, tick / substeps) != integrators::StepStatus::ok) faulted = true;
    const std::int64_t done = now_ns();
    latency[static_cast<std::size_t>(k)] = c1 - c0;
    jitter[static_cast<std::size_t>(k)] = woke - deadline;
    plant_ns[static_cast<std::size_t>(k)] = done - c1;
    if (done > deadline + period) ++misses;
  }
  RunResult r{rate_hz, ticks, misses, percentiles(latency), percentiles(jitter), percentiles(plant_ns), x(4),
              ctrl.output<sig::qc>(), x(1), faulted};
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"monopod real-time loop: the balance controller at 1 kHz and 10 kHz against the simulated robot"};
  double seconds = 2.0, plant_dt = 1e-4;
  std::string command = "hold";
  app.add_option("--seconds", seconds, "duration of each run [s]")->check(CLI::PositiveNumber);
  app.add_option("--command", command, "hold (qc = 0) or ramp (0 -> 0.3 rad -> 0 at 1 rad/s)")
      ->check(CLI::IsMember({"hold", "ramp"}));
  app.add_option("--plant-dt", plant_dt, "RK4 substep of the simulated plant [s]")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  const bool ramp = command == "ramp";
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
  const RunResult runs[] = {run(plant, 1000.0, seconds, plant_dt, ramp), run(plant, 10000.0, seconds, plant_dt, ramp)};

  std::printf("\n%-8s %7s | %-26s | %-26s | %-10s | %7s | %s\n", "rate", "ticks", "controller latency us",
              "wake-up jitter us", "plant us", "missed", "end state");
  std::printf("%-8s %7s | %8s %8s %8s | %8s %8s %8s | %10s | %7s |\n", "", "", "p50", "p99", "max", "p50", "p99",
              "max", "p50", "");
  for (const auto& r : runs) {
    std::printf("%5.0f Hz %7ld | %8.2f %8.2f %8.2f | %8.1f %8.1f %8.1f | %10.2f | %7ld | q3 %.3f (qc %.3f) rad, foot y %.2e m%s\n",
                r.rate_hz, r.ticks, r.latency.p50, r.latency.p99, r.latency.max, r.jitter.p50, r.jitter.p99,
                r.jitter.max, r.plant.p50, r.misses, r.final_q3, r.final_qc, r.final_foot_y,
                r.faulted ? ", FAULT" : "");
  }
  return 0;
}
