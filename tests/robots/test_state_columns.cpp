// A plant's state columns (robots/model.hpp `coordinates`, ContactPlant / FrankPlant
// `state_columns()`): one name and unit per state component, in the state's order, and the
// event log's CSV header built from them.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <monopod/logger.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/frank/plant.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

using namespace monopod;

namespace {
std::vector<std::string> joined(const std::vector<column>& cols) {
  std::vector<std::string> out;
  for (const auto& c : cols) out.push_back(c.name + " [" + c.unit + "]");
  return out;
}
}  // namespace

TEST_CASE("the springy and rigid floating plants name every state component") {
  using Springy = robots::ContactPlant<robots::SpringyDip<double>>;
  using Rigid = robots::ContactPlant<robots::RigidDip<double>>;
  CHECK(joined(Springy::state_columns()) ==
        std::vector<std::string>{"x [m]", "y [m]", "q1 [rad]", "q2 [m]", "q3 [rad]", "dx [m/s]", "dy [m/s]",
                                 "dq1 [rad/s]", "dq2 [m/s]", "dq3 [rad/s]", "w0 [m]"});
  CHECK(Springy::state_columns().size() == static_cast<std::size_t>(Springy::state_size));
  CHECK(Rigid::state_columns().size() == static_cast<std::size_t>(Rigid::state_size));
  CHECK(joined(Rigid::state_columns())[3] == "q3 [rad]");
}

TEST_CASE("FRANK's plant: q, v, the mode clock and the touchdown leg rate") {
  using P = robots::FrankPlant<double>;
  const auto c = joined(P::state_columns());
  REQUIRE(c.size() == static_cast<std::size_t>(P::state_size));
  CHECK(c[P::ix] == "x [m]");
  CHECK(c[6 + robots::Frank<double>::iL] == "dL [m/s]");
  CHECK(c[P::iclock] == "tau [s]");
  CHECK(c[P::iLtd] == "Ltd [m/s]");
}

TEST_CASE("events.csv: NAME_before [UNIT] and NAME_after [UNIT]; a wrong count is refused") {
  using V = Eigen::Matrix<double, 2, 1>;
  sim::EventLog<V> log{4};
  struct E {
    double t;
    int guard;
    const char* name;
    int mode_before, mode_after;
    V x_before, x_after;
  } e{0.25, 0, "touchdown", 0, 1, V(1.0, 2.0), V(1.0, -0.5)};
  log.record(e);
  const auto path = std::filesystem::temp_directory_path() / "monopod_state_columns_events.csv";
  log.write_csv(path.string(), {{"y", "m"}, {"dy", "m/s"}});
  std::ifstream in(path);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  CHECK(header == "t [s],guard [-],name [-],mode_before [-],mode_after [-],y_before [m],dy_before [m/s],y_after [m],"
                  "dy_after [m/s]");
  CHECK(row == "0.25,0,touchdown,0,1,1,2,1,-0.5");
  std::filesystem::remove(path);
  try {
    log.write_csv(path.string(), {{"y", "m"}});
    FAIL("a state of 2 written with 1 column name");
  } catch (const std::invalid_argument& err) {
    CHECK(std::string(err.what()) ==
          "EventLog::write_csv: 1 state columns named, should be 2 (the plant's state size)");
  }
  CHECK_FALSE(std::filesystem::exists(path));
}
