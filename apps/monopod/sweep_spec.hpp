// The parts of `monopod sweep` that read what a user or an earlier sweep wrote, kept apart
// from the runs so that they can be fuzzed on their own (tests/fuzz/fuzz_sweep_spec.cpp):
//
//   parse_axes       --grid NAME=LO:HI:N and --random NAME=LO:HI words -> axes
//   count_runs       grid points x samples, in double (no product wraps), refused above
//                    max_sweep_runs before anything is allocated
//   RowCheck         whether a row of runs.csv or runs.partial.csv is one this sweep would
//                    write for that run: the field count of the header, a run index in
//                    range, the run's own swept values, a known class; and for
//                    runs.partial.csv, the row's checksum (a row torn by a kill, or a line
//                    that is not a row, fails it and the run is computed again)
//
// Every refusal is one std::invalid_argument line naming the word as the user wrote it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monopod::cli {

// At most this many runs in one sweep: runs.csv is sorted in memory at the end (about 200
// bytes a row) and the indices still to do are listed up front.
inline constexpr double max_sweep_runs = 1e7;
// At most this many points on one --grid axis.
inline constexpr double max_grid_points = 1e6;
// At most this many worker threads.
inline constexpr unsigned max_sweep_threads = 1024;

struct Axis {
  std::string spec;            // the word as given (NAME=LO:HI:N), for messages
  std::string name;            // NAME as given
  std::vector<double> values;  // grid: N values from LO to HI inclusive
  double lo = 0, hi = 0;       // random: uniform draws in [LO, HI)
};

// Parses --grid (grid = true) or --random words.
std::vector<Axis> parse_axes(const std::vector<std::string>& specs, bool grid);

// The number of runs: every grid point (1 without a grid) times `samples` (1 without a
// --random axis); throws when it is above max_sweep_runs.
std::size_t count_runs(const std::vector<Axis>& grid, bool random, long samples);

// The run's swept values, in column order: the grid point of run `index` (the first axis
// varying slowest), then one uniform draw per random axis from a generator seeded by
// (seed, index), so that a draw depends on neither the thread nor the rank count nor on
// any other run.
std::vector<double> run_values(const std::vector<Axis>& grid, const std::vector<Axis>& random, std::size_t samples,
                               std::uint64_t seed, std::size_t index);

// The checksum a runs.partial.csv row carries after its last field (",#" and 8 hex digits).
std::string row_checksum(std::string_view row);

struct RowCheck {
  std::size_t fields = 0;      // fields in the header
  std::size_t runs = 0;        // valid indices: [0, runs)
  std::size_t class_field = 0; // index of the class field
  std::function<std::string(std::size_t)> values;  // "v1,v2": the run's swept values as written
  // The row's run index when `line` is a valid row (with_checksum: ended by its checksum,
  // which is taken off `line`), else nothing.
  std::optional<std::size_t> index_of(std::string& line, bool with_checksum) const;
};

// Fields of one CSV line (quoted fields may hold commas and doubled quotes); nothing for a
// line whose quotes do not close.
std::optional<std::vector<std::string>> csv_fields(std::string_view line);

}  // namespace monopod::cli
