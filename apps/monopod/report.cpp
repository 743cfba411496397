// See report.hpp.
#include "report.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include <monopod/params.hpp>

#ifndef MONOPOD_SOURCE_PLOTS_DIR
#define MONOPOD_SOURCE_PLOTS_DIR ""
#endif

namespace monopod::cli {
namespace fs = std::filesystem;

namespace {
std::optional<fs::path> plots_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("MONOPOD_PLOTS_DIR"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / "share" / "monopod" / "plots");
  if (*MONOPOD_SOURCE_PLOTS_DIR) candidates.emplace_back(MONOPOD_SOURCE_PLOTS_DIR);
  for (const auto& c : candidates)
    if (fs::is_regular_file(c / "report.py", ec)) return c;
  return std::nullopt;
}

std::optional<fs::path> python3() {
  std::error_code ec;
  if (fs::is_regular_file("/usr/bin/python3", ec)) return fs::path("/usr/bin/python3");
  const char* path = std::getenv("PATH");
  std::string_view rest = path ? path : "";
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const fs::path p = fs::path(std::string(rest.substr(0, colon))) / "python3";
    if (fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0) return p;
    rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
  }
  return std::nullopt;
}

// How long a figure script may run: MONOPOD_PLOT_TIMEOUT seconds (default 600), so that a
// script that hangs cannot hang the CLI.
double plot_timeout_s() {
  const char* v = std::getenv("MONOPOD_PLOT_TIMEOUT");
  if (!v || !*v) return 600.0;
  char* end = nullptr;
  const double s = std::strtod(v, &end);
  return end && *end == 0 && s > 0 && s <= 1e6 ? s : 600.0;
}

// Runs `python script args...` in its own process group, its output captured; returns its
// exit status (-1: not started or killed by a signal, -2: killed, with its group, after
// `timeout_s`) and its output.
int run_script(const fs::path& python, const fs::path& script, const std::vector<std::string>& args,
               std::string& output, double timeout_s) {
  // argv built before fork(): the child only calls async-signal-safe functions.
  const std::string py = python.string(), sc = script.string();
  std::vector<char*> argv{const_cast<char*>(py.c_str()), const_cast<char*>(sc.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execv(py.c_str(), argv.data());
    ::_exit(127);
  }
  ::setpgid(pid, pid);  // both sides, whichever runs first
  ::close(fds[1]);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  std::array<char, 4096> buf;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int ready = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf.data(), buf.size());
    if (n > 0) output.append(buf.data(), static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR) break;
  }
  ::close(fds[0]);
  if (timed_out) ::kill(-pid, SIGKILL);  // the script and whatever it started
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) return -2;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string last_line(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  const auto nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

// Empty when `python script args...` exited 0, else why not (its last output line, or that
// it ran past MONOPOD_PLOT_TIMEOUT and was stopped).
std::string script_failure(const fs::path& python, const fs::path& script, const std::vector<std::string>& args) {
  std::string output;
  const double timeout = plot_timeout_s();
  const int status = run_script(python, script, args, output, timeout);
  if (status == 0) return {};
  if (status == -2)
    return script.filename().string() + " did not finish in " + params::format_number(timeout) +
           " s and was stopped (MONOPOD_PLOT_TIMEOUT sets the limit)";
  std::string why = last_line(output);
  if (why.find("No module named 'matplotlib'") != std::string::npos)
    why = "python3 has no matplotlib (apt-get install python3-matplotlib)";
  return script.filename().string() + " exited " + std::to_string(status) + (why.empty() ? "" : ": " + why);
}
}  // namespace

bool report_disabled_by_environment() {
  const char* v = std::getenv("MONOPOD_REPORT");
  if (!v) return false;
  const std::string_view s = v;
  return s == "off" || s == "0" || s == "no";
}

std::string make_report(const std::string& scenario, const fs::path& dir) {
  std::error_code ec;
  const auto plots = plots_dir();
  if (plots && fs::is_regular_file(*plots / (scenario + ".py"), ec))
    if (auto why = run_report_script(scenario + ".py", {dir.string()}); !why.empty()) return why;
  return run_report_script("report.py", {dir.string()});
}

std::string run_report_script(const std::string& script_name, const std::vector<std::string>& args) {
  const auto plots = plots_dir();
  if (!plots)
    return "the figure scripts (report.py) were not found: set MONOPOD_PLOTS_DIR to the plots folder "
           "(share/monopod/plots in the build tree)";
  const auto python = python3();
  if (!python) return "python3 was not found (apt-get install python3-matplotlib)";
  return script_failure(*python, *plots / script_name, args);
}

}  // namespace monopod::cli
