// libFuzzer: what `monopod sweep` reads from a user or from an earlier sweep
// (apps/monopod/sweep_spec.hpp). The first byte picks the reader:
//   even: --grid / --random words (one per line; the second byte's low bit: grid or random),
//         then the run count and the first runs' swept values: each accepted spec gives
//         finite values, a grid value within [LO, HI], a count at most max_sweep_runs;
//   odd:  lines of runs.csv / runs.partial.csv against a fixed header: an accepted row has
//         the header's field count, an index in range and its run's values; a row with
//         its checksum appended is accepted exactly when the row alone is (partial file).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "apps/monopod/sweep_spec.hpp"
#include "fuzz_common.hpp"

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto nl = text.find('\n', start);
    out.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  return out;
}
[[noreturn]] void broken(const char* what) {
  std::fprintf(stderr, "contract broken: %s\n", what);
  std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace monopod::cli;
  if (size < 2) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
  if (data[0] % 2 == 0) {
    const bool grid = data[1] % 2 == 0;
    monopod::fuzz::expect_clean_refusal([&] {
      const auto axes = parse_axes(lines_of(text), grid);
      const std::vector<Axis> none;
      const long samples = 1 + data[1] / 2;
      const std::size_t n = grid ? count_runs(axes, false, 1) : count_runs(none, !axes.empty(), samples);
      if (static_cast<double>(n) > max_sweep_runs) broken("more runs than the limit");
      for (std::size_t i = 0; i < n && i < 64; ++i) {
        const auto v = grid ? run_values(axes, none, 1, 7, i) : run_values(none, axes, static_cast<std::size_t>(samples), 7, i);
        if (v.size() != axes.size()) broken("one value per axis");
        for (std::size_t k = 0; k < v.size(); ++k) {
          if (!std::isfinite(v[k])) broken("a value that is not finite");
          const double lo = std::fmin(axes[k].lo, axes[k].hi), hi = std::fmax(axes[k].lo, axes[k].hi);
          const double tol = 1e-9 * (std::fabs(lo) + std::fabs(hi));
          if (grid && !(v[k] >= lo - tol && v[k] <= hi + tol))
            broken("a grid value outside [LO, HI]");
        }
      }
    });
    return 0;
  }
  RowCheck check;
  check.fields = 6;  // run,kp,class,reason,a,b
  check.runs = 50;
  check.class_field = 2;
  check.values = [](std::size_t i) { return std::to_string(i % 7); };
  for (const auto& line : lines_of(text)) {
    std::string plain = line;
    const auto idx = check.index_of(plain, false);
    if (idx) {
      const auto f = csv_fields(plain);
      if (!f || f->size() != check.fields || *idx >= check.runs) broken("an accepted row that is not one");
      if ((*f)[1] != check.values(*idx)) broken("an accepted row with another run's values");
    }
    std::string signed_row = line + row_checksum(line);
    if (check.index_of(signed_row, true) != idx) broken("a checksummed row judged unlike the row");
    std::string unsigned_row = line;
    if (check.index_of(unsigned_row, true) && unsigned_row.size() + 10 != line.size())
      broken("a row accepted as checksummed without its checksum");
  }
  return 0;
}
