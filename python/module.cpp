// monopod._monopod: the C++ half of the Python module (python/monopod/__init__.py is the
// API users call). Every fact comes from where the CLI takes it: the scenario registry
// (scenarios/registry.hpp), the reflected parameters (<monopod/params.hpp>), --set parsing
// and its messages (apps/monopod/assignments.hpp), one run's summary.json
// (apps/monopod/run_summary.hpp), and the sweep's job and rows (apps/monopod/sweep.hpp).
//
// Bad input throws std::invalid_argument, which pybind11 raises as ValueError with the
// message the CLI prints (without its "monopod: " prefix). The GIL is released while a
// scenario runs, while its logs are parsed and while a sweep's threads run.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdlib.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <monopod/config/json.hpp>
#include <monopod/logger.hpp>
#include <scenarios/registry.hpp>

#include "assignments.hpp"
#include "run_folder.hpp"
#include "run_summary.hpp"
#include "sweep_spec.hpp"
#include "sweep.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace monopod;

namespace {

std::string scenario_names() {
  std::string names;
  scenarios::all::for_each([&](auto s) { names += (names.empty() ? "" : ", ") + std::string(decltype(s)::type::name); });
  return names;
}

// Calls f(std::type_identity<S>) for the scenario named `name`, or throws as `monopod run` does.
template <class F>
void with_scenario(const std::string& name, F&& f) {
  bool found = false;
  scenarios::all::for_each([&](auto s) {
    if (found || name != decltype(s)::type::name) return;
    found = true;
    f(s);
  });
  if (!found)
    throw std::invalid_argument("unknown scenario " + params::user_text(name) + ", accepted: " + scenario_names());
}

// Defaults, then each NAME=VALUE (as --set), then validation, as `monopod run` resolves them.
template <class S>
typename S::params resolved(const std::vector<std::string>& sets) {
  typename S::params p{};
  params::Spelling spelling;
  cli::apply_assignments(p, sets, spelling);
  scenarios::validate<S>(p, &spelling);  // bounds, relations and the run's length, as the CLI
  return p;
}

// CSV fields of one line (RFC 4180 quoting, as sweep.cpp's csv_field writes it).
std::vector<std::string> split_csv(const std::string& line) {
  return cli::csv_fields(line).value_or(std::vector<std::string>{line});
}

// A table read from CSV: each column numbers when every field parses as one (an empty
// field: NaN, a figure that did not happen), else text.
struct Column {
  std::string name;
  bool numeric = true;
  std::vector<double> numbers;
  std::vector<std::string> text;
};
struct Table {
  std::string name;  // the file's stem ("log", "events")
  std::vector<Column> columns;
};

bool parse_double(const std::string& s, double& x) {
  if (s.empty()) {
    x = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  char* end = nullptr;
  errno = 0;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

Table table_of(std::string name, const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  Table t{std::move(name), {}};
  for (std::size_t c = 0; c < header.size(); ++c) {
    Column col{header[c], true, {}, {}};
    col.text.reserve(rows.size());
    for (const auto& r : rows) col.text.push_back(c < r.size() ? r[c] : std::string());
    col.numbers.resize(rows.size());
    for (std::size_t i = 0; i < rows.size() && col.numeric; ++i) col.numeric = parse_double(col.text[i], col.numbers[i]);
    if (col.numeric) col.text.clear();
    else col.numbers.clear();
    t.columns.push_back(std::move(col));
  }
  return t;
}

Table read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  if (std::getline(in, line)) header = split_csv(line);
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(split_csv(line));
  return table_of(path.stem().string(), header, rows);
}

// Every CSV file of `dir`, by name.
std::vector<Table> read_logs(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".csv") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Table> out;
  for (const auto& f : files) out.push_back(read_csv(f));
  return out;
}

// [(name, [(column, numpy float64 array | list of str)])] for the Python side.
py::list to_python(const std::vector<Table>& tables) {
  py::list out;
  for (const auto& t : tables) {
    py::list cols;
    for (const auto& c : t.columns) {
      if (c.numeric) {
        py::array_t<double> a(static_cast<py::ssize_t>(c.numbers.size()));
        std::copy(c.numbers.begin(), c.numbers.end(), a.mutable_data());
        cols.append(py::make_tuple(c.name, a));
      } else {
        cols.append(py::make_tuple(c.name, py::cast(c.text)));
      }
    }
    out.append(py::make_tuple(t.name, cols));
  }
  return out;
}

// A private folder for the logs of a run given no `out`, removed with everything in it.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "monopod-run-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
      throw std::runtime_error("cannot make a temporary folder for the logs in " + fs::temp_directory_path().string());
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

[[noreturn]] void raise_os_error(const std::string& message) {
  PyErr_SetString(PyExc_OSError, message.c_str());
  throw py::error_already_set();
}

// One run: (summary.json as JSON text, the failure's one line or "", the logs or None).
// out empty and logs false: computes only, no file written. out empty and logs true: the
// logs go to a private temporary folder, read and removed. out given: the folder holds
// the logs, config.toml, summary.json and manifest.json, as `monopod run --no-report`
// leaves it: the folder is locked and what earlier runs wrote there is removed first
// (apps/monopod/run_folder.hpp).
py::tuple run(const std::string& name, const std::vector<std::string>& sets, const std::string& out, bool logs) {
  std::string summary, failure, write_error;
  std::vector<Table> tables;
  with_scenario(name, [&](auto s) {
    using S = typename decltype(s)::type;
    const auto p = resolved<S>(sets);
    std::optional<cli::OwnedFolder> folder;
    if (!out.empty()) folder.emplace(fs::path(out), out, std::string(S::name));
    py::gil_scoped_release release;
    if (folder) folder->claim();
    std::optional<TempDir> tmp;
    if (out.empty() && logs) tmp.emplace();
    const fs::path dir = !out.empty() ? fs::path(out) : tmp ? tmp->path() : fs::path();
    auto r = cli::run_summary<S>(p, dir);
    failure = r.failure;
    if (!out.empty()) {
      try {
        sim::write_whole_file(dir / "config.toml", [&](std::ostream& f) { f << cli::config_text<S>(p); });
        sim::write_whole_file(dir / "summary.json", [&](std::ostream& f) { f << r.json.dump(2) << '\n'; });
        folder->write_manifest();
      } catch (const std::exception& e) {
        write_error = e.what();
      }
    }
    summary = r.json.dump();
    if (logs && write_error.empty()) tables = read_logs(dir);
  });
  if (!write_error.empty()) raise_os_error(write_error);
  return py::make_tuple(summary, failure, logs ? py::object(to_python(tables)) : py::object(py::none()));
}

// A sweep: (header, rows), the rows as runs.csv's lines (without the header), in run
// order. out empty: computed in memory on `threads` threads, no file written; out given:
// run as `monopod sweep` runs it (DIR/sweep.json, runs.csv, resumable; map.png and
// report.html when `report`), the rows read back from DIR/runs.csv.
py::tuple sweep(const std::string& name, const std::vector<std::string>& grid, const std::vector<std::string>& random,
                const std::vector<std::string>& sets, long samples, unsigned long long seed, unsigned threads,
                const std::string& out, const std::string& figure, bool report, bool quiet) {
  cli::SweepArgs a;
  a.scenario = name;
  a.out = out;
  a.grid = grid;
  a.random = random;
  a.sets = sets;
  a.samples = samples;
  a.seed = seed;
  a.threads = threads;
  a.quiet = quiet;
  a.figure = figure;
  a.no_report = !report;
  const cli::SweepJob job = cli::make_sweep_job(a);
  const unsigned n_threads = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::string> lines;
  {
    py::gil_scoped_release release;
    if (out.empty()) {
      lines.resize(job.n_runs);
      std::atomic<long> next{0};
      std::vector<std::thread> pool;
      for (unsigned t = 0; t < std::min<std::size_t>(n_threads, std::max<std::size_t>(job.n_runs, 1)); ++t)
        pool.emplace_back([&] {
          for (long i; (i = next.fetch_add(1)) < static_cast<long>(job.n_runs);)
            lines[static_cast<std::size_t>(i)] = job.run_line(i);
        });
      for (auto& th : pool) th.join();
    } else {
      cli::run_sweep_threads(job, n_threads);
      std::ifstream in(fs::path(out) / "runs.csv");
      std::string line;
      std::getline(in, line);  // the header
      while (std::getline(in, line)) lines.push_back(line);
    }
  }
  return py::make_tuple(job.header, lines);
}

}  // namespace

PYBIND11_MODULE(_monopod, m) {
  m.doc() = "monopod's scenarios, parameters, runs and sweeps (the C++ half of the monopod package)";
  m.def("scenarios", [] {
    std::vector<std::pair<std::string, std::string>> out;
    scenarios::all::for_each([&](auto s) {
      using S = typename decltype(s)::type;
      out.emplace_back(S::name, S::description);
    });
    return out;
  }, "(name, description) of every scenario, as `monopod list` shows them");
  m.def("config_json", [](const std::string& name, const std::vector<std::string>& sets) {
    std::string j;
    with_scenario(name, [&](auto s) { j = params::to_json(resolved<typename decltype(s)::type>(sets)).dump(); });
    return j;
  }, "The parameters (defaults, then NAME=VALUE assignments, validated) as JSON text");
  m.def("config_toml", [](const std::string& name, const std::vector<std::string>& sets) {
    std::string t;
    with_scenario(name, [&](auto s) {
      using S = typename decltype(s)::type;
      t = cli::config_text<S>(resolved<S>(sets));
    });
    return t;
  }, "The parameters as `monopod run NAME --print-config` prints them");
  m.def("parameters", [](const std::string& name) {
    std::vector<std::tuple<std::string, std::string, std::string, std::string, std::string>> out;
    with_scenario(name, [&](auto s) {
      for (const auto& l : params::leaves(typename decltype(s)::type::params{}))
        out.emplace_back(l.path, l.value, std::string(l.unit), std::string(l.description), l.bound);
    });
    return out;
  }, "(path, default, unit, description, bound) of every parameter, as `monopod list` shows them");
  m.def("run", &run, py::arg("name"), py::arg("sets"), py::arg("out"), py::arg("logs"));
  m.def("sweep", &sweep, py::arg("name"), py::arg("grid"), py::arg("random"), py::arg("sets"), py::arg("samples"),
        py::arg("seed"), py::arg("threads"), py::arg("out"), py::arg("figure"), py::arg("report"), py::arg("quiet"));
  m.def("split_csv", &split_csv, "The fields of one CSV line (runs.csv's quoting)");
}
