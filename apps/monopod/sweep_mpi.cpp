// `mpirun -np N monopod sweep ... --mpi`: the sweep of sweep.cpp across MPI ranks, on one
// machine or many (built with -DMONOPOD_MPI=ON).
//
// Every rank builds the same SweepJob from the same arguments. Rank 0 alone touches DIR: it
// checks sweep.json, takes the rows already done (a restarted sweep) and broadcasts whether
// it could; then it is the coordinator. Dynamic load balancing, because runs differ in cost
// (a fall ends a run early): a worker rank sends a request carrying its finished rows (none
// the first time), rank 0 answers with the next run indices, or with none when none is
// left. The number of indices per answer is guided self-scheduling: a quarter of the runs
// left per rank, at least 1 and at most 64, so requests are few while much is left (a
// coordinator answers a limited number per second) and single runs balance the end.
// Rank 0 also computes runs itself, on one thread beside its coordinating main thread
// (MPI_THREAD_FUNNELED: only the main thread calls MPI), taking indices one at a time from
// the same counter, so `-np 1` computes everything and `-np N` computes on N ranks. Rank 0
// appends every row to runs.partial.csv as it comes and writes runs.csv exactly as the
// threaded sweep does (SweepRows): the file is byte-identical to the single-process one.
#include <mpi.h>

#include <CLI/CLI.hpp>

#include <algorithm>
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

constexpr int tag_rows = 1;  // worker -> 0: finished rows, each ending in '\n' (none: the first request)
constexpr int tag_work = 2;  // 0 -> worker: run indices (long long); none: stop
constexpr long max_batch = 64;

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
  std::string rows;  // finished rows, '\n'-terminated (a row holds no newline: csv_field)
  std::vector<long long> batch(max_batch);
  for (;;) {
    MPI_Send(rows.data(), static_cast<int>(rows.size()), MPI_CHAR, 0, tag_rows, MPI_COMM_WORLD);
    rows.clear();
    MPI_Status status;
    MPI_Recv(batch.data(), static_cast<int>(max_batch), MPI_LONG_LONG, 0, tag_work, MPI_COMM_WORLD, &status);
    int count = 0;
    MPI_Get_count(&status, MPI_LONG_LONG, &count);
    if (count == 0) return;
    for (int i = 0; i < count; ++i) {
      const long long index = batch[static_cast<std::size_t>(i)];
      if (index < 0 || index >= static_cast<long long>(job.n_runs)) {
        std::fprintf(stderr, "monopod: sweep --mpi: rank 0 sent run %lld of %zu (the ranks disagree on the sweep)\n",
                     index, job.n_runs);
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
      try {
        rows += job.run_line(static_cast<long>(index));
        rows += '\n';
      } catch (const std::exception& e) {  // run_line turns a run's failure into a row; this is worse
        std::fprintf(stderr, "monopod: sweep --mpi: run %lld: %s\n", index, e.what());
        MPI_Abort(MPI_COMM_WORLD, 3);
      }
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
  long requests = 0;
  std::string buffer;
  std::vector<long long> batch;
  double last = 0;
  while (active > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_rows, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      int count = 0;
      MPI_Get_count(&status, MPI_CHAR, &count);
      buffer.resize(static_cast<std::size_t>(count));
      MPI_Recv(buffer.data(), count, MPI_CHAR, status.MPI_SOURCE, tag_rows, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      for (std::size_t begin = 0, end; begin < buffer.size(); begin = end + 1) {
        end = buffer.find('\n', begin);
        if (end == std::string::npos) end = buffer.size();
        std::string row = buffer.substr(begin, end - begin);
        const long index = std::strtol(row.c_str(), nullptr, 10);
        rows.add(index, std::move(row));
        ++done;
      }
      // Guided self-scheduling: a quarter of what is left per rank, 1 .. max_batch.
      const long left = std::max(0L, n_todo - next.load());
      const long want = std::clamp(left / (4L * size), 1L, max_batch);
      batch.clear();
      for (long k = 0, idx; k < want && (idx = take()) >= 0; ++k) batch.push_back(idx);
      if (batch.empty()) --active;
      ++requests;
      MPI_Send(batch.data(), static_cast<int>(batch.size()), MPI_LONG_LONG, status.MPI_SOURCE, tag_work,
               MPI_COMM_WORLD);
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
  rows.check_writes();  // a full disk: exit 1 (every rank), the rows written so far kept
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  rows.finish(wall, std::to_string(size) + (size == 1 ? " rank" : " ranks") + " (" + std::to_string(requests) +
                        " requests to rank 0)");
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
  try {
    coordinator(job, *rows, mpi.size);
  } catch (const std::exception& e) {  // e.g. runs.csv cannot be written: the workers may be waiting
    std::fprintf(stderr, "monopod: sweep --mpi: %s\n", e.what());
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
}

}  // namespace monopod::cli
