// The binding benchmark's pybind11 module: the call shapes of monopod._monopod without the
// library behind them (docs/python.md: which binding library, measured).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

namespace py = pybind11;

PYBIND11_MODULE(bench_pybind11, m) {
  m.def("noop", [] {});
  m.def("add", [](long a, long b) { return a + b; });
  // run()'s shape: a name, a list of NAME=VALUE texts, a folder, a flag -> (text, text, None).
  m.def("run_like", [](const std::string& name, const std::vector<std::string>& sets, const std::string& out,
                       bool logs) {
    std::string summary = "{\"scenario\": \"" + name + "\", \"sets\": " + std::to_string(sets.size()) + "}";
    return py::make_tuple(summary, out, logs ? py::object(py::none()) : py::object(py::none()));
  });
}
