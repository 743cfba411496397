// Per-component names and units (signal.hpp `parts`): the logger's CSV header reads them
// from the signal's declaration, a parts_signal connects where its plain signal does, and
// rename keeps the components.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <monopod/logger.hpp>
#include <monopod/rename.hpp>
#include <monopod/robots/dip/signals.hpp>
#include <monopod/robots/frank/signals.hpp>

using namespace monopod;

namespace {
MONOPOD_SIGNAL_TAG(renamed_q, "m|rad", "q after a rename");
}

TEST_CASE("CSV columns carry each component's declared name and unit") {
  using Log = sim::Logger<sig::t, sig::dip_q<3>, sig::dip_dq<2>, sig::foot, sig::L, sig::tau3, sig::frank_q>;
  const std::vector<std::string> expect = {
      "t [s]",    "q1 [rad]",    "q2 [m]",      "q3 [rad]",    "dq1 [rad/s]", "dq3 [rad/s]", "foot_x [m]",
      "foot_y [m]", "foot_dx [m/s]", "foot_dy [m/s]", "L [N m s]", "L' [N m]",   "L'' [N m/s]", "tau3 [N m]",
      "x [m]",    "y [m]",       "theta [rad]", "phi [rad]",   "L [m]",       "La [m]"};
  CHECK(Log::column_names() == expect);
}

TEST_CASE("a signal without declared components: label_i in the tag's unit") {
  CHECK(sim::Logger<sig::q<2>, sig::status>::column_names() ==
        std::vector<std::string>{"q_0 [m|rad]", "q_1 [m|rad]", "status [-]"});
}

TEST_CASE("parts_signal connects by tag and size; rename keeps its parts") {
  static_assert(std::is_same_v<sig::dip_q<3>::tag, sig::q<3>::tag> && sig::dip_q<3>::size == 3);
  static_assert(declares_parts<sig::dip_q<3>> && !declares_parts<sig::q<3>> && declares_parts<sig::foot>);
  using R = detail::rename_one<sig::dip_q<3>, tag::q, renamed_q>::type;
  static_assert(std::is_same_v<R::tag, renamed_q>);
  CHECK(std::string(part_of<R>(1).name) == "q2");
  CHECK(std::string(part_of<R>(1).unit) == "m");
}

TEST_CASE("the header is the first line of write_csv") {
  sim::Logger<sig::t, sig::dip_q<2>> log{2};
  bus<double, sig::t, sig::dip_q<2>> b;
  get<sig::t>(b) = 0.5;
  get<sig::q<2>>(b) << 0.1, -0.2;
  log.record(b);
  const auto path = std::filesystem::temp_directory_path() / "monopod_signal_parts.csv";
  log.write_csv(path.string());
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(header == "t [s],q1 [rad],q3 [rad]");
  CHECK(row == "0.5,0.1,-0.2");
  std::filesystem::remove(path);
}

TEST_CASE("a number that does not apply is an empty CSV field, never nan or inf") {
  std::ostringstream out;
  out.precision(4);
  out << sim::CsvField{1.23456} << ',' << sim::CsvField{NAN} << ',' << sim::CsvField{-INFINITY} << ','
      << sim::CsvField{0.0};
  CHECK(out.str() == "1.235,,,0");
  sim::Logger<sig::t, sig::dip_q<2>> log{2};
  bus<double, sig::t, sig::dip_q<2>> b;
  get<sig::t>(b) = 0.5;
  get<sig::q<2>>(b) << NAN, -0.2;
  log.record(b);
  const auto path = std::filesystem::temp_directory_path() / "monopod_csv_field.csv";
  log.write_csv(path.string());
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(row == "0.5,,-0.2");
  std::filesystem::remove(path);
}
