// The binding benchmark's nanobind module: the same functions as bench_pybind11.cpp.
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>
#include <vector>

namespace nb = nanobind;

NB_MODULE(bench_nanobind, m) {
  m.def("noop", [] {});
  m.def("add", [](long a, long b) { return a + b; });
  m.def("run_like", [](const std::string& name, const std::vector<std::string>& sets, const std::string& out,
                       bool logs) {
    std::string summary = "{\"scenario\": \"" + name + "\", \"sets\": " + std::to_string(sets.size()) + "}";
    return nb::make_tuple(summary, out, logs ? nb::object(nb::none()) : nb::object(nb::none()));
  });
}
