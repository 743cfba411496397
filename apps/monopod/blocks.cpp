// `monopod blocks [--markdown]`: every block, plant and robot model of the families'
// catalogs (robots::families, laws::families: one type list per family, in its umbrella
// header; include/monopod/catalog.hpp). Each row is read from its entry and its type: the
// type's name, the header and the one-line description of the entry, and the ports
// (`inputs`, `outputs`: tag, size, per-component names and units, signal.hpp), direct
// feedthrough and model sizes as the type declares them. --markdown prints the README's
// tables (tests/cli/readme_blocks.cmake checks README.md between its markers;
// tests/cli/catalog_headers.cmake that every block, plant and model defined in laws/ and
// robots/ is a row, with the header it is defined in).
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

#include <monopod/block.hpp>
#include <monopod/laws/laws.hpp>
#include <monopod/robots/robots.hpp>

#include "catalog_names.hpp"
#include "commands.hpp"
#include "robot_catalog.hpp"

namespace monopod::cli {

namespace {

// "q[3] (q1 rad, q2 m, q3 rad)"; a signal without declared parts: "tc (s)".
template <class Sig>
std::string port_text() {
  std::string s = std::string(Sig::tag::label);
  if (Sig::size > 1) s += "[" + std::to_string(Sig::size) + "]";
  s += " (";
  if constexpr (declares_parts<Sig>) {
    for (int i = 0; i < Sig::size; ++i) {
      const part p = part_of<Sig>(i);
      s += (i ? ", " : "") + std::string(p.name) + " " + p.unit;
    }
  } else {
    s += std::string(Sig::tag::unit);
  }
  return s + ")";
}

template <class... Sigs>
std::string ports_text(signals<Sigs...>, [[maybe_unused]] std::string_view sep) {
  std::string s;
  ((s += (s.empty() ? "" : std::string(sep)) + port_text<Sigs>()), ...);
  return s.empty() ? "-" : s;
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

// One row of the block table, for the entry E of family `family` ("laws/balance").
struct Row {
  std::string name, family, header, what, feedthrough, inputs, outputs;
};

template <class E, bool Plant>
Row row(std::string_view family, std::string_view sep) {
  using T = typename E::type;
  std::string feedthrough;
  if constexpr (Plant)
    feedthrough = "no (plant)";
  else
    feedthrough = T::direct_feedthrough ? "yes" : "no";
  return Row{type_name<T>(),
             std::string(family),
             std::string(E::header),
             std::string(E::what),
             feedthrough,
             ports_text(typename T::inputs{}, sep),
             ports_text(typename T::outputs{}, sep)};
}

// f(Row) for every plant and block: the robots families first, then the laws.
template <class F>
void for_each_row(std::string_view sep, F&& f) {
  for_each_type(robots::families{}, [&](auto fam) {
    using Fam = typename decltype(fam)::type;
    const std::string family = "robots/" + std::string(Fam::name);
    for_each_type(typename catalog::plants_of<Fam>::type{},
                  [&](auto e) { f(row<typename decltype(e)::type, true>(family, sep)); });
    for_each_type(typename catalog::blocks_of<Fam>::type{},
                  [&](auto e) { f(row<typename decltype(e)::type, false>(family, sep)); });
  });
  for_each_type(laws::families{}, [&](auto fam) {
    using Fam = typename decltype(fam)::type;
    const std::string family = "laws/" + std::string(Fam::name);
    for_each_type(typename catalog::blocks_of<Fam>::type{},
                  [&](auto e) { f(row<typename decltype(e)::type, false>(family, sep)); });
  });
}

// f(cli name, type name, header, what, nq, nv, nu) for every robot model.
template <class F>
void for_each_model(F&& f) {
  std::apply(
      [&](auto... e) {
        (f(decltype(e)::name, type_name<typename decltype(e)::model>(), decltype(e)::header, decltype(e)::description,
           decltype(e)::model::nq, decltype(e)::model::nv, decltype(e)::model::nu),
         ...);
      },
      RobotCatalog{});
}

void print_markdown() {
  std::printf("| block | family | header | what | direct feedthrough | inputs | outputs |\n"
              "|---|---|---|---|---|---|---|\n");
  for_each_row("<br>", [](const Row& r) {
    std::printf("| `%s` | %s | `%s` | %s | %s | %s | %s |\n", r.name.c_str(), r.family.c_str(), r.header.c_str(),
                r.what.c_str(), r.feedthrough.c_str(), cell(r.inputs).c_str(), cell(r.outputs).c_str());
  });
  std::printf("\n| robot | model | header | what | nq | nv | nu |\n|---|---|---|---|---|---|---|\n");
  for_each_model([](const std::string& cli_name, const std::string& type, std::string_view header,
                    std::string_view what, int nq, int nv, int nu) {
    std::printf("| `%s` | `%s` | `%s` | %s | %d | %d | %d |\n", cli_name.c_str(), type.c_str(),
                std::string(header).c_str(), std::string(what).c_str(), nq, nv, nu);
  });
}

void print_text() {
  for_each_row("\n       ", [](const Row& r) {
    std::printf("%s  (%s, %s): %s\n  direct feedthrough: %s\n  in   %s\n  out  %s\n", r.name.c_str(),
                r.family.c_str(), r.header.c_str(), r.what.c_str(), r.feedthrough.c_str(), r.inputs.c_str(),
                r.outputs.c_str());
  });
  std::printf("\nrobot models (monopod inspect ROBOT, balance-point ROBOT):\n");
  for_each_model([](const std::string& cli_name, const std::string& type, std::string_view header,
                    std::string_view what, int nq, int nv, int nu) {
    std::printf("%s  (%s, %s): %s\n  nq %d, nv %d, nu %d\n", cli_name.c_str(), type.c_str(), std::string(header).c_str(),
                std::string(what).c_str(), nq, nv, nu);
  });
}

}  // namespace

void add_blocks(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("blocks", "List every block, plant and robot model with its ports (names, sizes, units)");
  cmd->add_flag("--markdown", *markdown, "Print the tables as Markdown (the README's block list)");
  cmd->callback([markdown] {
    if (*markdown)
      print_markdown();
    else
      print_text();
  });
}

}  // namespace monopod::cli
