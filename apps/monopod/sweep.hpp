// What `monopod sweep` shares between its two ways of running the same runs: threads in one
// process (sweep.cpp) and MPI ranks across machines (sweep_mpi.cpp, built with MONOPOD_MPI).
// A SweepJob is the sweep reduced to what an executor needs: how many runs, the CSV header,
// and a thread-safe function that computes run `i` and returns its row. Every rank of an MPI
// sweep builds the same job from the same arguments (the random draws are made up front from
// the seed), so only run indices and finished rows travel between ranks.
#pragma once

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_folder.hpp"

namespace monopod::cli {

// The arguments of `monopod sweep` (and of the Python module's monopod.sweep()).
struct SweepArgs {
  std::string scenario, out;
  std::vector<std::string> grid, random, sets;
  long samples = 1;
  unsigned long long seed = 1;
  unsigned threads = 0;
  bool quiet = false;
  bool mpi = false;
  std::string figure;      // --figure: a summary figure mapped beside the class (sweep_report.hpp)
  bool no_report = false;  // --no-report
};

struct SweepJob {
  std::string scenario;
  std::filesystem::path dir;            // --out
  nlohmann::ordered_json spec;          // the sweep's identity (DIR/sweep.json)
  std::string header;                   // runs.csv's first line
  std::size_t n_runs = 0;
  std::size_t class_column = 0;         // index of the `class` column in a row
  std::function<std::string(std::size_t)> values_text;  // run i's swept values as its row writes them
  std::function<std::string(long)> run_line;  // computes run i, returns its row (thread-safe, never throws
                                              // for a failed run: that is a `failed` row)
  bool quiet = false;
  bool report = false;     // map.png and report.html in dir after the rows (sweep_report.hpp)
  std::string figure;      // --figure NAME
};

// The job of a sweep: parses and checks the axes, the samples, the --set values and
// --figure (std::invalid_argument, one line), draws the random values. An empty `out` is
// allowed here (the Python module computes rows without files); the CLI requires it.
SweepJob make_sweep_job(const SweepArgs& a);

// Every run of the job on `threads` threads, the rows written to job.dir (SweepRows).
void run_sweep_threads(const SweepJob& job, unsigned threads);

// The rows of a sweep on the process that writes them (the only process, or rank 0): locks
// DIR (run_folder.hpp: a second sweep or run there is refused), checks or creates
// DIR/sweep.json, takes the rows already done from DIR/runs.csv and DIR/runs.partial.csv (a
// restarted sweep) that pass RowCheck (sweep_spec.hpp; the others are computed again),
// appends each new row to runs.partial.csv as it comes, with its checksum, and at the end
// writes runs.csv sorted by run index and prints the summary line. A row that cannot be
// written (a full disk) stops the sweep: check_writes() throws std::runtime_error (exit 1).
class SweepRows {
 public:
  explicit SweepRows(const SweepJob& job);
  [[nodiscard]] const std::vector<long>& todo() const { return todo_; }  // run indices still to do
  [[nodiscard]] long resumed() const { return resumed_; }
  void add(long index, std::string line);  // thread-safe; never throws
  [[nodiscard]] bool write_failed() const { return write_failed_.load(); }
  void check_writes() const;  // throws std::runtime_error naming the file when a row was not written
  // `workers`: "2 threads", "2 ranks"; `wall` in s.
  void finish(double wall, const std::string& workers);

 private:
  const SweepJob& job_;
  FolderLock lock_;
  std::map<long, std::string> rows_;
  std::vector<long> todo_;
  long resumed_ = 0;
  std::ofstream partial_;
  std::mutex mu_;
  std::atomic<bool> write_failed_{false};
};

// Progress on stderr: runs done, runs per second, ETA.
void print_sweep_progress(const SweepJob& job, long done, long resumed, long todo, double wall);

// The sweep across MPI ranks (sweep_mpi.cpp), or a clear error when this monopod was built
// without MPI (sweep_mpi_off.cpp).
void run_sweep_mpi(const SweepJob& job);

}  // namespace monopod::cli
