// `monopod sweep SCENARIO --grid NAME=LO:HI:N ... [--random NAME=LO:HI ... --samples N
// --seed S] [--set NAME=VALUE ...] [--threads T | --mpi] [--figure NAME] [--no-report] --out DIR`:
// many closed-loop runs of one scenario over its parameters, on every core, or across
// machines under mpirun; then DIR/map.png and DIR/report.html (sweep_report.hpp).
//
// Runs: every combination of the --grid values (N points from LO to HI inclusive, the
// first --grid varying slowest), each combined with --samples seeded uniform draws of the
// --random parameters (each run's draws from a generator seeded by the seed and the run's
// index, so they depend on neither the thread nor the rank count, and nothing is drawn up
// front); --set fixes other parameters for every run. Parsing, counting and the check of a
// resumed row are sweep_spec.hpp's. Before the first run, the fixed parameters and each
// value of each axis are validated (scenarios::validate: exit 2). Each run is the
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
// DIR/runs.partial.csv as they come, each with its checksum; a sweep restarted with the same
// arguments (DIR/sweep.json) skips those that pass the row check. One sweep owns DIR
// (a lock: run_folder.hpp); a row that cannot be written (a full disk) stops it, exit 1.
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
#include <system_error>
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
#include "sweep_spec.hpp"

namespace monopod::cli {

namespace {

// Scalar leaves of a JSON object, dotted; lists left out.
void flatten(const nlohmann::ordered_json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string name = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object()) flatten(v, name, out);
    else if (v.is_array()) continue;
    else if (v.is_null()) out.emplace_back(name, "");
    else if (v.is_string()) out.emplace_back(name, v.get<std::string>());
    else if (v.is_number_float())  // a figure that did not happen (NaN, null in summary.json): empty
      out.emplace_back(name, std::isfinite(v.get<double>()) ? params::format_number(v.get<double>()) : std::string());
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
  const long n_todo = static_cast<long>(todo.size());
  for (unsigned t = 0; t < threads; ++t) {
    try {
      pool.emplace_back([&] {
        for (long k; !rows.write_failed() && (k = next.fetch_add(1)) < n_todo;) {
          const long idx = todo[static_cast<std::size_t>(k)];
          rows.add(idx, job.run_line(idx));
          ++done;
        }
      });
    } catch (const std::system_error&) {  // the system gives fewer threads: run on those
      if (pool.empty()) throw std::runtime_error("sweep: no worker thread could be started");
      break;
    }
  }
  double last = 0;
  while (done.load() < n_todo && !rows.write_failed()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w - last >= 1.0) {
      last = w;
      print_sweep_progress(job, done.load(), rows.resumed(), static_cast<long>(todo.size()), w);
    }
  }
  for (auto& th : pool) th.join();
  rows.check_writes();  // a full disk: exit 1, the rows written so far kept for a resume
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rows.finish(wall, std::to_string(threads) + (threads == 1 ? " thread" : " threads"));
}

namespace {

// The job outlives this function (the Python module holds it): what its run_line and
// values_text read is held by value, the axes in shared, immutable vectors.
template <class S>
SweepJob sweep_job(const SweepArgs& a) {
  const auto grid_ptr = std::make_shared<const std::vector<Axis>>(parse_axes(a.grid, true));
  const auto random_ptr = std::make_shared<const std::vector<Axis>>(parse_axes(a.random, false));
  const std::vector<Axis>& grid = *grid_ptr;
  const std::vector<Axis>& random = *random_ptr;
  if (grid.empty() && random.empty())
    throw std::invalid_argument("sweep: give at least one --grid NAME=LO:HI:N or --random NAME=LO:HI");
  if (!(a.samples >= 1 && a.samples <= static_cast<long>(max_sweep_runs)))
    throw std::invalid_argument("--samples " + std::to_string(a.samples) + ", should be in [1, " +
                                params::format_number(max_sweep_runs) + "]");
  if (a.threads > max_sweep_threads)
    throw std::invalid_argument("--threads " + std::to_string(a.threads) + ", should be in [1, " +
                                std::to_string(max_sweep_threads) + "] (0 or none: every core)");
  typename S::params base{};
  params::Spelling spelling;
  apply_assignments(base, a.sets, spelling);
  std::vector<std::string> names;  // full parameter paths, in column order
  std::vector<const Axis*> axes;   // the same order
  for (const auto* list : {&grid, &random})
    for (const auto& ax : *list) {
      const std::string path = params::resolve(base, ax.name);
      for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == path)
          throw std::invalid_argument(params::user_text(ax.spec) + " sweeps " + params::user_text(ax.name) +
                                      " again (" + params::user_text(axes[i]->spec) +
                                      " sweeps it already), should be swept by one --grid or --random");
      names.push_back(path);
      axes.push_back(&ax);
    }

  // Overflow-safe (counted in double) and refused above the limit, before any allocation.
  const long samples = random.empty() ? 1 : a.samples;
  const std::size_t n_runs = count_runs(grid, !random.empty(), samples);
  const auto values_of = [grid_ptr, random_ptr, samples, seed = a.seed](std::size_t idx) {
    return run_values(*grid_ptr, *random_ptr, static_cast<std::size_t>(samples), seed, idx);
  };
  // The parameters of a run with swept values v, the names spelt as the user wrote them
  // (axes points into the vectors grid_ptr and random_ptr hold).
  const auto params_at = [base, names, axes, grid_ptr, random_ptr](const std::vector<double>& v, params::Spelling& sp) {
    typename S::params p = base;
    for (std::size_t i = 0; i < names.size(); ++i) sp.add(params::set(p, names[i], params::format_number(v[i])), axes[i]->name);
    return p;
  };
  // Checked before the first run (exit 2), not found in every row: the fixed parameters,
  // then each value of each axis (its grid values; its LO, HI and first draw), set alone
  // on them.
  const auto refusal = [&](const std::vector<std::pair<std::size_t, double>>& assigned) -> std::optional<std::string> {
    try {
      typename S::params p = base;
      params::Spelling sp = spelling;
      for (const auto& [i, x] : assigned) sp.add(params::set(p, names[i], params::format_number(x)), axes[i]->name);
      scenarios::validate<S>(p, &sp);
      return std::nullopt;
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
  };
  std::vector<std::pair<std::size_t, double>> first;
  for (std::size_t i = 0; i < axes.size(); ++i) first.emplace_back(i, axes[i]->values.empty() ? axes[i]->lo : axes[i]->values.front());
  // The swept parameters' defaults may be what a fixed one conflicts with: then the axes
  // are checked at the others' first values instead.
  const bool base_ok = !refusal({});
  if (!base_ok)
    if (const auto why = refusal(first))
      throw std::invalid_argument("sweep " + std::string(S::name) + ": the first run is refused (" + *why +
                                  "); every run would fail");
  for (std::size_t i = 0; i < axes.size(); ++i) {
    std::vector<double> candidates = axes[i]->values;
    if (candidates.empty())  // LO, HI and the first draw (an integer parameter takes no draw)
      candidates = {axes[i]->lo, axes[i]->hi, values_of(0)[i]};
    for (const double x : candidates) {
      auto assigned = base_ok ? std::vector<std::pair<std::size_t, double>>{} : first;
      if (base_ok) assigned.emplace_back(i, x);
      else assigned[i].second = x;
      if (const auto why = refusal(assigned))
        throw std::invalid_argument(std::string(axes[i]->values.empty() ? "--random " : "--grid ") +
                                    params::user_text(axes[i]->spec) + ": " + *why + "; every run with it would fail");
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
  job.n_runs = n_runs;
  job.values_text = [values_of](std::size_t idx) {
    std::string t;
    for (const double x : values_of(idx)) {
      if (!t.empty()) t += ',';
      t += params::format_number(x);
    }
    return t;
  };
  job.class_column = names.size() + 1;
  job.quiet = a.quiet;
  job.report = !a.no_report && !a.out.empty();
  job.figure = a.figure;
  job.run_line = [values_of, params_at, spelling, figure_names](long idx) {
    const auto v = values_of(static_cast<std::size_t>(idx));
    std::string cls = "failed", reason;
    std::vector<std::pair<std::string, std::string>> figures;
    try {
      params::Spelling sp = spelling;
      const typename S::params p = params_at(v, sp);
      scenarios::validate<S>(p, &sp);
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

SweepRows::SweepRows(const SweepJob& job) : job_(job), lock_(job.dir, job.dir.string()) {
  const std::filesystem::path& dir = job.dir;
  const std::string out = params::user_text(dir.string());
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
  // Rows already done (a restarted sweep), by index: each checked, the others run again.
  const auto partial = dir / "runs.partial.csv";
  RowCheck check;
  check.fields = csv_fields(job.header).value_or(std::vector<std::string>{}).size();
  check.runs = job.n_runs;
  check.class_field = job.class_column;
  check.values = job.values_text;
  std::vector<std::string> kept;  // the partial file's valid rows, rewritten below
  for (const auto& file : {dir / "runs.csv", partial}) {
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) continue;
    if (line != job.header)
      throw std::invalid_argument("--out " + out + ": " + file.filename().string() +
                                  " has other columns (another monopod version?); use another folder");
    const bool is_partial = file == partial;
    while (std::getline(in, line)) {
      std::string row = line;
      if (const auto idx = check.index_of(row, is_partial)) {
        rows_[static_cast<long>(*idx)] = row;
        if (is_partial) kept.push_back(line);
      }
    }
  }
  resumed_ = static_cast<long>(rows_.size());
  // The partial file again, with only its valid rows: a torn last line is not appended to.
  sim::write_whole_file(partial, [&](std::ostream& f) {
    f << job.header << '\n';
    for (const auto& l : kept) f << l << '\n';
  });
  partial_.open(partial, std::ios::app);
  if (!partial_) throw std::invalid_argument("--out " + out + ": cannot write " + params::user_text(partial.string()));
  for (long i = 0; i < static_cast<long>(job.n_runs); ++i)
    if (!rows_.count(i)) todo_.push_back(i);
}

void SweepRows::add(long index, std::string line) {
  std::lock_guard<std::mutex> lock(mu_);
  partial_ << line << row_checksum(line) << '\n' << std::flush;
  if (!partial_) write_failed_ = true;
  rows_[index] = std::move(line);
}

void SweepRows::check_writes() const {
  if (write_failed_)
    throw std::runtime_error("sweep " + job_.scenario + ": write failed (disk full?): " +
                             params::user_text((job_.dir / "runs.partial.csv").string()) +
                             "; the rows written so far are kept, the same sweep resumes from them");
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
    if (a->out.empty())
      throw std::invalid_argument("sweep " + params::user_text(a->scenario) + ": --out DIR is required");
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
