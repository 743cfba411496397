// sim::write_whole_file: a file under its real name is always complete; a write that fails
// (a full disk) throws naming the file and leaves neither a partial nor a truncated file.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <monopod/logger.hpp>

namespace fs = std::filesystem;

namespace {
std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST_CASE("write_whole_file writes, then renames") {
  const fs::path dir = fs::temp_directory_path() / "monopod_write_whole_file";
  fs::create_directories(dir);
  const fs::path p = dir / "a.csv";
  monopod::sim::write_whole_file(p, [](std::ostream& o) { o << "t,x\n0,1\n"; });
  CHECK(read(p) == "t,x\n0,1\n");
  CHECK(!fs::exists(dir / "a.csv.partial"));
  fs::remove_all(dir);
}

TEST_CASE("a failed write throws naming the file and leaves the old file untouched, no partial") {
  const fs::path dir = fs::temp_directory_path() / "monopod_write_whole_file_fail";
  fs::create_directories(dir);
  const fs::path p = dir / "summary.json";
  monopod::sim::write_whole_file(p, [](std::ostream& o) { o << "old, complete\n"; });
  std::string what;
  try {
    monopod::sim::write_whole_file(p, [](std::ostream& o) {
      o << "half of it";
      o.setstate(std::ios::badbit);  // what a full disk does to the stream
    });
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  CHECK(what.find("write failed") != std::string::npos);
  CHECK(what.find(p.string()) != std::string::npos);
  CHECK(read(p) == "old, complete\n");
  CHECK(!fs::exists(dir / "summary.json.partial"));
  fs::remove_all(dir);
}
