// See run_folder.hpp.
#include "run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/logger.hpp>
#include <monopod/params.hpp>

namespace monopod::cli {
namespace fs = std::filesystem;

namespace {
constexpr const char* lock_name = ".monopod.lock";
constexpr const char* manifest_name = "manifest.json";
constexpr const char* previous_name = "previous-run";

[[noreturn]] void not_writable(const std::string& as_given, const std::string& why) {
  throw std::invalid_argument("--out " + params::user_text(as_given) + ": the output folder cannot be written (" +
                              why + ")");
}

bool is_partial(const fs::path& p) { return p.extension() == ".partial"; }

// Every regular file under dir (relative paths), except the lock, the manifest and the
// folder earlier runs were moved into.
std::map<std::string, fs::file_time_type> files_in(const fs::path& dir) {
  std::map<std::string, fs::file_time_type> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    const fs::path rel = it->path().lexically_relative(dir);
    const std::string first = rel.begin()->string();
    if (it->is_directory(ec) && (first == previous_name || first.rfind(std::string(previous_name) + "-", 0) == 0)) {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    if (rel == lock_name || rel == manifest_name) continue;
    out[rel.string()] = it->last_write_time(ec);
  }
  return out;
}

// A manifest's entry is a relative path inside the folder, nothing else.
bool safe_entry(const std::string& name) {
  const fs::path p = fs::path(name).lexically_normal();
  return !name.empty() && p.is_relative() && !p.empty() && p.begin()->string() != ".." && p != lock_name;
}

// The file's JSON, or null when it is not JSON.
nlohmann::json read_json_file(const fs::path& p) {
  try {
    std::ifstream in(p);
    nlohmann::json j;
    in >> j;
    return j;
  } catch (const std::exception&) {
    return nullptr;
  }
}

// A manifest.json or summary.json of a monopod run: an object naming its scenario.
bool written_by_monopod(const nlohmann::json& j) {
  return j.is_object() && j.contains("scenario") && j["scenario"].is_string() &&
         (j.contains("complete") || j.contains("status"));
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}
}  // namespace

FolderLock::FolderLock(const fs::path& dir, const std::string& as_given) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) not_writable(as_given, ec.message());
  if (!fs::is_directory(dir, ec)) not_writable(as_given, "it is not a folder");
  const fs::path lock = dir / lock_name;
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) not_writable(as_given, std::error_code(errno, std::generic_category()).message());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::invalid_argument("--out " + params::user_text(as_given) +
                                " is in use by another monopod run or sweep (it holds " + lock_name +
                                "); wait for it to end or use another folder");
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

OwnedFolder::OwnedFolder(const fs::path& dir, const std::string& as_given, const std::string& scenario)
    : dir_(dir), scenario_(scenario), lock_(dir, as_given) {
  // Files can be written here: checked before the run, not after an hour of it.
  try {
    const fs::path probe = dir / (".monopod-write-probe-" + std::to_string(::getpid()));
    sim::write_whole_file(probe, [](std::ostream& f) { f << "probe\n"; });
    fs::remove(probe);
  } catch (const std::exception& e) {
    not_writable(as_given, e.what());
  }
  std::error_code ec;
  const fs::path manifest = dir / manifest_name;
  if (fs::exists(manifest, ec)) {
    const nlohmann::json m = read_json_file(manifest);
    if (!written_by_monopod(m) || !m.contains("complete") || !m["complete"].is_boolean())
      throw std::invalid_argument("--out " + params::user_text(as_given) +
                                  " holds a manifest.json that no monopod run wrote; use another folder");
  }
}

void OwnedFolder::claim() {
  const fs::path& dir = dir_;
  std::error_code ec;
  const fs::path manifest = dir / manifest_name;
  if (fs::is_regular_file(manifest, ec)) {
    const nlohmann::json m = read_json_file(manifest);  // a run's (the constructor checked)
    const bool complete = written_by_monopod(m) && m.contains("complete") && m["complete"].is_boolean() &&
                          m["complete"].get<bool>() &&
                          m.contains("files") && m["files"].is_array();
    if (complete) {
      for (const auto& f : m["files"])
        if (f.is_string() && safe_entry(f.get<std::string>())) remove_quietly(dir / f.get<std::string>());
    } else {  // a run stopped before its end: what it changed is what changed since it started
      const auto started = fs::last_write_time(manifest, ec);
      if (!ec)
        for (const auto& [name, t] : files_in(dir))
          if (t >= started) remove_quietly(dir / name);
    }
    remove_quietly(manifest);
  } else if (fs::is_regular_file(dir / "summary.json", ec) && written_by_monopod(read_json_file(dir / "summary.json"))) {
    // A run from before manifests: its files are not known one by one, so they are kept aside.
    fs::path aside = dir / previous_name;
    for (int i = 2; fs::exists(aside, ec); ++i) aside = dir / (std::string(previous_name) + "-" + std::to_string(i));
    std::vector<fs::path> earlier;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (entry.is_regular_file(ec) && name != lock_name) earlier.push_back(entry.path());
    }
    fs::create_directories(aside, ec);
    for (const auto& p : earlier) fs::rename(p, aside / p.filename(), ec);
  }
  for (const auto& [name, t] : files_in(dir))
    if (is_partial(name)) remove_quietly(dir / name);
  before_ = files_in(dir);
  sim::write_whole_file(manifest, [&](std::ostream& f) {
    f << nlohmann::ordered_json{{"scenario", scenario_}, {"complete", false}}.dump(2) << '\n';
  });
}

void OwnedFolder::write_manifest() const {
  auto files = nlohmann::ordered_json::array();
  for (const auto& [name, t] : files_in(dir_)) {
    const auto old = before_.find(name);
    if (old == before_.end() || old->second != t) files.push_back(name);
  }
  sim::write_whole_file(dir_ / manifest_name, [&](std::ostream& f) {
    f << nlohmann::ordered_json{{"scenario", scenario_}, {"complete", true}, {"files", files}}.dump(2) << '\n';
  });
}

}  // namespace monopod::cli
