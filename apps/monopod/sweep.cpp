// `monopod sweep SCENARIO --grid NAME=LO:HI:N ... [--random NAME=LO:HI ... --samples N
// --seed S] [--set NAME=VALUE ...] [--threads T | --mpi] [--figure NAME] [--no-report] --out DIR`:
// many closed-loop runs of one scenario over its parameters, on every core, or across
// machines under mpirun; then DIR/map.png and DIR/report.html (sweep_report.hpp).
//
// Runs: every combination of the --grid values (N points from LO to HI inclusive, the
// first --grid varying slowest), each combined with --samples seeded uniform draws of the
// --random parameters (all draws made up front in run order, so they do not depend on the
// thread or rank count); --set fixes other parameters for every run. Each run is the
// scenario's run() without files (scenario.hpp), classified
//     failed    the run failed, or its parameters were refused (with the reason)
//     fell      it completed and its summary says fell = true
//     survived  otherwise
// and written as one row of DIR/runs.csv: run index, the swept values, class, reason, then
// every scalar figure of its summary (nested names dotted; lists left out; null empty).
// Threads take runs one at a time from a shared counter (runs differ in cost); each has its
// own parameter set and loop, nothing mutable is shared but the counter and the row file.
// With --mpi, rank 0 hands run indices to the ranks that ask and gathers their rows
// (sweep_mpi.cpp). Rows are sorted by run index at the end, so runs.csv is byte-identical
// whatever the thread or rank count. Resumable: finished rows are appended to
// DIR/runs.partial.csv as they come; a sweep restarted with the same arguments
// (DIR/sweep.json) skips them.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/logger.hpp>
#include <monopod/config/json.hpp>
#include <scenarios/registry.hpp>

#include "assignments.hpp"
#include "commands.hpp"
#include "sweep.hpp"
#include "sweep_report.hpp"

namespace monopod::cli {

namespace {

struct Axis {
  std::string name;
  std::vector<double> values;  // grid
  double lo = 0, hi = 0;       // random
};

std::vector<Axis> parse_axes(const std::vector<std::string>& specs, bool grid) {
  std::vector<Axis> axes;
  for (const auto& spec : specs) {
    const std::string opt = grid ? "--grid" : "--random";
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("malformed " + opt + " " + params::user_text(spec) + ", should be NAME=" +
                                  (grid ? "LO:HI:N" : "LO:HI"));
    Axis a;
    a.name = spec.substr(0, eq);
    const std::string rest = spec.substr(eq + 1);
    std::vector<std::string> parts;
    std::stringstream ss(rest);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != (grid ? 3u : 2u))
      throw std::invalid_argument("malformed " + opt + " " + params::user_text(spec) + ", should be NAME=" +
                                  (grid ? "LO:HI:N" : "LO:HI"));
    a.lo = parse_number(parts[0], opt + " " + a.name + " LO");
    a.hi = parse_number(parts[1], opt + " " + a.name + " HI");
    if (grid) {
      const double n = parse_number(parts[2], opt + " " + a.name + " N");
      if (!(n >= 1 && n <= 1e6 && n == std::floor(n)))
        throw std::invalid_argument(opt + " " + a.name + ": N = " + parts[2] + ", should be a whole number in [1, 1e6]");
      for (int i = 0; i < static_cast<int>(n); ++i)
        a.values.push_back(n == 1 ? a.lo : a.lo + (a.hi - a.lo) * i / (n - 1));
    } else if (!(a.hi >= a.lo)) {
      throw std::invalid_argument(opt + " " + a.name + ": HI = " + parts[1] + ", should be >= LO = " + parts[0]);
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

// Scalar leaves of a JSON object, dotted; lists left out.
void flatten(const nlohmann::ordered_json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string name = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object()) flatten(v, name, out);
    else if (v.is_array()) continue;
    else if (v.is_null()) out.emplace_back(name, "");
    else if (v.is_string()) out.emplace_back(name, v.get<std::string>());
    else if (v.is_number_float()) out.emplace_back(name, params::format_number(v.get<double>()));
    else out.emplace_back(name, v.dump());
  }
}

std::string csv_field(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : c == '\n' ? std::string(" ") : std::string(1, c);
  return q + "\"";
}

}  // namespace

// Threads take runs one at a time from a shared counter (runs differ in cost); each has its
// own parameter set and loop, nothing mutable is shared but the counter and the rows.
void run_sweep_threads(const SweepJob& job, unsigned threads) {
  SweepRows rows{job};
  const auto& todo = rows.todo();
  std::atomic<long> next{0}, done{0};
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (long k; (k = next.fetch_add(1)) < static_cast<long>(todo.size());) {
        const long idx = todo[static_cast<std::size_t>(k)];
        rows.add(idx, job.run_line(idx));
        ++done;
      }
    });
  double last = 0;
  while (done.load() < static_cast<long>(todo.size())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w - last >= 1.0) {
      last = w;
      print_sweep_progress(job, done.load(), rows.resumed(), static_cast<long>(todo.size()), w);
    }
  }
  for (auto& th : pool) th.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rows.finish(wall, std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}

namespace {

template <class S>
SweepJob sweep_job(const SweepArgs& a) {
  const auto grid = parse_axes(a.grid, true);
  const auto random = parse_axes(a.random, false);
  if (grid.empty() && random.empty())
    throw std::invalid_argument("sweep: give at least one --grid NAME=LO:HI:N or --random NAME=LO:HI");
  if (!(a.samples >= 1 && a.samples <= 100000000))
    throw std::invalid_argument("--samples = " + std::to_string(a.samples) + ", should be in [1, 1e8]");
  typename S::params base{};
  params::Spelling spelling;
  apply_assignments(base, a.sets, spelling);
  std::vector<std::string> names;  // full parameter paths, in column order
  for (const auto* axes : {&grid, &random})
    for (const auto& ax : *axes) names.push_back(params::resolve(base, ax.name));

  // Every run's values, in run order: grid combinations (first axis slowest) x samples.
  long n_grid = 1;
  for (const auto& ax : grid) n_grid *= static_cast<long>(ax.values.size());
  const long samples = random.empty() ? 1 : a.samples;
  const double n_runs = static_cast<double>(n_grid) * static_cast<double>(samples);
  if (n_runs > 1e8) throw std::invalid_argument("sweep: " + params::format_number(n_runs) + " runs, should be at most 1e8");
  std::vector<std::vector<double>> runs;
  runs.reserve(static_cast<std::size_t>(n_runs));
  std::mt19937_64 rng{a.seed};
  for (long g = 0; g < n_grid; ++g) {
    std::vector<double> v(grid.size());
    long rest = g;
    for (int i = static_cast<int>(grid.size()) - 1; i >= 0; --i) {
      const long n = static_cast<long>(grid[static_cast<std::size_t>(i)].values.size());
      v[static_cast<std::size_t>(i)] = grid[static_cast<std::size_t>(i)].values[static_cast<std::size_t>(rest % n)];
      rest /= n;
    }
    for (long k = 0; k < samples; ++k) {
      auto row = v;
      for (const auto& ax : random) row.push_back(std::uniform_real_distribution<double>(ax.lo, ax.hi)(rng));
      runs.push_back(std::move(row));
    }
  }

  // Columns: index, swept values, class, reason, every scalar summary figure.
  std::vector<std::pair<std::string, std::string>> figure_names;
  flatten(params::to_json(typename S::summary{}), "", figure_names);
  SweepJob job;
  job.scenario = std::string(S::name);
  job.dir = a.out;
  // The sweep's identity: a restart with other arguments must not mix rows.
  job.spec = {{"scenario", S::name}, {"grid", a.grid}, {"random", a.random},
              {"samples", samples}, {"seed", a.seed}, {"set", a.sets}};
  job.header = "run";
  for (const auto& n : names) job.header += "," + n;
  job.header += ",class,reason";
  for (const auto& [n, v] : figure_names) job.header += "," + csv_field(n);
  job.n_runs = runs.size();
  job.class_column = names.size() + 1;
  job.quiet = a.quiet;
  job.report = !a.no_report && !a.out.empty();
  job.figure = a.figure;
  job.run_line = [runs, base, spelling, names, figure_names](long idx) {
    const auto& v = runs[static_cast<std::size_t>(idx)];
    std::string cls = "failed", reason;
    std::vector<std::pair<std::string, std::string>> figures;
    try {
      typename S::params p = base;
      params::Spelling sp = spelling;
      for (std::size_t i = 0; i < names.size(); ++i) sp.add(params::set(p, names[i], params::format_number(v[i])), names[i]);
      params::validate(p, &sp);
      const auto o = S::run(p, {});
      flatten(params::to_json(o.summary), "", figures);
      if (o.status == scenarios::Status::failed) {
        reason = o.failure ? o.failure->line() : "the run failed";
      } else {
        cls = "survived";
        for (const auto& [n, val] : figures)
          if (n == "fell" && val == "true") cls = "fell";
      }
    } catch (const std::exception& e) {
      reason = e.what();
    }
    std::string line = std::to_string(idx);
    for (const double x : v) line += "," + params::format_number(x);
    line += "," + cls + "," + csv_field(reason);
    std::map<std::string, std::string> by_name(figures.begin(), figures.end());
    for (const auto& [n, unused] : figure_names) line += "," + csv_field(by_name.count(n) ? by_name[n] : "");
    return line;
  };
  return job;
}

}  // namespace

SweepJob make_sweep_job(const SweepArgs& a) {
  std::optional<SweepJob> job;
  scenarios::all::for_each([&](auto s) {
    using S = typename decltype(s)::type;
    if (!job && a.scenario == S::name) job = sweep_job<S>(a);
  });
  if (!job) throw std::invalid_argument("unknown scenario " + params::user_text(a.scenario));
  job->figure = sweep_figure_column(*job, a.figure);
  return std::move(*job);
}

SweepRows::SweepRows(const SweepJob& job) : job_(job) {
  const std::filesystem::path& dir = job.dir;
  const std::string out = dir.string();
  std::filesystem::create_directories(dir);
  const auto spec_path = dir / "sweep.json";
  if (std::filesystem::exists(spec_path)) {
    std::ifstream in(spec_path);
    nlohmann::ordered_json old;
    try {
      in >> old;
    } catch (const std::exception&) {
    }
    if (old != job.spec)
      throw std::invalid_argument("--out " + out + " holds a different sweep (sweep.json); use another folder");
  } else {
    sim::write_whole_file(spec_path, [&](std::ostream& f) { f << job.spec.dump(2) << '\n'; });
  }
  // Rows already done (a restarted sweep), by index.
  const auto partial = dir / "runs.partial.csv";
  for (const auto& file : {dir / "runs.csv", partial}) {
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) continue;
    if (line != job.header)
      throw std::invalid_argument("--out " + out + ": " + file.filename().string() +
                                  " has other columns (another monopod version?); use another folder");
    while (std::getline(in, line)) {
      const long idx = std::strtol(line.c_str(), nullptr, 10);
      if (!line.empty() && idx >= 0 && idx < static_cast<long>(job.n_runs)) rows_[idx] = line;
    }
  }
  resumed_ = static_cast<long>(rows_.size());
  partial_.open(partial, std::ios::app);
  if (!partial_) throw std::invalid_argument("--out " + out + ": cannot write " + partial.string());
  if (std::filesystem::file_size(partial) == 0) partial_ << job.header << '\n' << std::flush;
  for (long i = 0; i < static_cast<long>(job.n_runs); ++i)
    if (!rows_.count(i)) todo_.push_back(i);
}

void SweepRows::add(long index, std::string line) {
  std::lock_guard<std::mutex> lock(mu_);
  partial_ << line << '\n' << std::flush;
  rows_[index] = std::move(line);
}

void SweepRows::finish(double wall, const std::string& workers) {
  partial_.close();
  std::map<std::string, long> classes;
  sim::write_whole_file(job_.dir / "runs.csv", [&](std::ostream& f) {
    f << job_.header << '\n';
    for (const auto& [idx, line] : rows_) {
      f << line << '\n';
      std::size_t pos = 0;
      for (std::size_t c = 0; c < job_.class_column; ++c) pos = line.find(',', pos) + 1;
      ++classes[line.substr(pos, line.find(',', pos) - pos)];
    }
  });
  std::filesystem::remove(job_.dir / "runs.partial.csv");
  const double computed = static_cast<double>(todo_.size());
  std::printf("sweep %s: %zu runs (%ld resumed) on %s in %.1f s (%.2f runs/s): ", job_.scenario.c_str(), job_.n_runs,
              resumed_, workers.c_str(), wall, wall > 0 ? computed / wall : 0.0);
  for (const char* c : {"survived", "fell", "failed"}) std::printf("%s %ld  ", c, classes[c]);
  std::printf("\n  rows: %s\n", (job_.dir / "runs.csv").string().c_str());
  std::fflush(stdout);
  if (job_.report) make_sweep_report(job_);
}

void print_sweep_progress(const SweepJob& job, long done, long resumed, long todo, double wall) {
  if (job.quiet) return;
  const double rate = done / wall;
  std::fprintf(stderr, "  sweep %s: %ld / %zu runs, %.2f runs/s, ETA %.0f s\n", job.scenario.c_str(), done + resumed,
               job.n_runs, rate, rate > 0 ? static_cast<double>(todo - done) / rate : 0.0);
}

void add_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand("sweep", "Run a scenario over a grid or random samples of its parameters, on every "
                                          "core; writes DIR/runs.csv (one row per run), map.png and report.html");
  cmd->add_option("scenario", a->scenario, "Scenario name (see `monopod list`)")->required();
  cmd->add_option("--out", a->out, "Output directory (created; a restarted sweep resumes there)");
  cmd->add_option("--grid", a->grid, "NAME=LO:HI:N: N values from LO to HI (repeatable: every combination)")->take_all();
  cmd->add_option("--random", a->random, "NAME=LO:HI: uniform draws (repeatable), --samples per grid point")->take_all();
  cmd->add_option("--samples", a->samples, "Random draws per grid point (default 1)");
  cmd->add_option("--seed", a->seed, "Seed of the random draws (default 1)");
  cmd->add_option("--set", a->sets, "Fix a parameter for every run, NAME=VALUE (repeatable)")->take_all();
  cmd->add_option("--threads", a->threads, "Worker threads (default: every core)");
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("--mpi", a->mpi,
                "Across MPI ranks (mpirun -np N monopod sweep ... --mpi): rank 0 hands out runs and writes DIR; "
                "needs a monopod built with MONOPOD_MPI");
  cmd->add_option("--figure", a->figure, "A summary figure to map beside the class (map.png; NAME as in runs.csv)");
  cmd->add_flag("--no-report", a->no_report, "No map.png and no report.html (also MONOPOD_REPORT=off)");
  cmd->callback([a] {
    if (a->out.empty()) throw std::invalid_argument("sweep " + a->scenario + ": --out DIR is required");
    const SweepJob job = make_sweep_job(*a);
    if (a->mpi) {
      if (a->threads > 0)
        throw std::invalid_argument("--threads " + std::to_string(a->threads) +
                                    " with --mpi: an MPI sweep runs one run at a time per rank; start one rank per "
                                    "core (mpirun -np N)");
      run_sweep_mpi(job);
    } else {
      run_sweep_threads(job, a->threads > 0 ? a->threads : std::max(1u, std::thread::hardware_concurrency()));
    }
  });
}

}  // namespace monopod::cli
