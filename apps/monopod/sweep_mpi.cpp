// `mpirun -np N monopod sweep ... --mpi`: the sweep of sweep.cpp across MPI ranks, on one
// machine or many (built with -DMONOPOD_MPI=ON).
//
// Every rank builds the same SweepJob from the same arguments. Rank 0 alone touches DIR: it
// checks sweep.json, takes the rows already done (a restarted sweep) and broadcasts whether
// it could; then it is the coordinator. Dynamic load balancing, because runs differ in cost
// (a fall ends a run early): a worker rank sends a request (its finished row, empty the
// first time), rank 0 answers with the next run index or with -1 when none is left.
// Rank 0 also computes runs itself, on one thread beside its coordinating main thread
// (MPI_THREAD_FUNNELED: only the main thread calls MPI), taking indices from the same
// counter, so `-np 1` computes everything and `-np N` computes on N ranks. Rank 0 appends
// every row to runs.partial.csv as it comes and writes runs.csv exactly as the threaded
// sweep does (SweepRows): the file is byte-identical to the single-process one.
#include <mpi.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sweep.hpp"

namespace monopod::cli {

namespace {

constexpr int tag_row = 1;   // worker -> 0: a finished row (empty: first request)
constexpr int tag_work = 2;  // 0 -> worker: a run index (long long), -1: stop

struct MpiSession {
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) {
      MPI_Finalize();
      throw std::runtime_error("sweep --mpi: the MPI library does not provide MPI_THREAD_FUNNELED");
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank = 0, size = 1;
};

// Rank 0's setup result for every rank: empty, or the one-line error all ranks then throw.
std::string broadcast_error(std::string error) {
  long long n = static_cast<long long>(error.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  error.resize(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(error.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
  return error;
}

void worker(const SweepJob& job) {
  std::string row;  // empty: the first request
  for (;;) {
    MPI_Send(row.data(), static_cast<int>(row.size()), MPI_CHAR, 0, tag_row, MPI_COMM_WORLD);
    long long index = -1;
    MPI_Recv(&index, 1, MPI_LONG_LONG, 0, tag_work, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    if (index >= static_cast<long long>(job.n_runs)) {
      std::fprintf(stderr, "monopod: sweep --mpi: rank 0 sent run %lld of %zu (the ranks disagree on the sweep)\n",
                   index, job.n_runs);
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
    try {
      row = job.run_line(static_cast<long>(index));
    } catch (const std::exception& e) {  // run_line turns a run's failure into a row; this is worse
      std::fprintf(stderr, "monopod: sweep --mpi: run %lld: %s\n", index, e.what());
      MPI_Abort(MPI_COMM_WORLD, 3);
    }
  }
}

void coordinator(const SweepJob& job, SweepRows& rows, int size) {
  const auto& todo = rows.todo();
  const long n_todo = static_cast<long>(todo.size());
  std::atomic<long> next{0}, done{0};
  const auto take = [&]() -> long {
    const long k = next.fetch_add(1);
    return k < n_todo ? todo[static_cast<std::size_t>(k)] : -1;
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::thread local([&] {
    for (long idx; (idx = take()) >= 0;) {
      rows.add(idx, job.run_line(idx));
      ++done;
    }
  });
  int active = size - 1;  // worker ranks not yet told to stop
  std::string buffer;
  double last = 0;
  while (active > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_row, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      buffer.resize(static_cast<std::size_t>(count));
      MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, tag_row, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (count > 0) {
        rows.add(std::strtol(buffer.c_str(), nullptr, 10), buffer);
        ++done;
      }
      long long index = take();
      if (index < 0) --active;
      MPI_Send(&index, 1, MPI_LONG_LONG, status.MPI_SOURCE, tag_work, MPI_COMM_WORLD);
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (w - last >= 1.0) {
      last = w;
      print_sweep_progress(job, done.load(), rows.resumed(), n_todo, w);
    }
  }
  local.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rows.finish(wall, std::to_string(size) + (size == 1 ? " rank" : " ranks"));
}

}  // namespace

void run_sweep_mpi(const SweepJob& job) {
  MpiSession mpi;
  if (mpi.rank != 0) {
    // Rank 0 prints the error; the others only exit with the same status.
    if (!broadcast_error({}).empty()) throw CLI::RuntimeError(2);
    worker(job);
    return;
  }
  std::optional<SweepRows> rows;
  std::string error;
  try {
    rows.emplace(job);
  } catch (const std::exception& e) {
    error = e.what();
  }
  broadcast_error(error);
  if (!error.empty()) throw std::invalid_argument(error);
  coordinator(job, *rows, mpi.size);
}

}  // namespace monopod::cli
