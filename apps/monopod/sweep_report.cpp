// See sweep_report.hpp.
#include "sweep_report.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <monopod/params.hpp>

#include "report.hpp"
#include "sweep_spec.hpp"

namespace monopod::cli {


std::string sweep_figure_column(const SweepJob& job, const std::string& figure) {
  if (figure.empty()) return {};
  const auto cols = csv_fields(job.header).value_or(std::vector<std::string>{});
  // The summary figures follow the `reason` column.
  std::vector<std::string> figures(cols.begin() + static_cast<long>(job.class_column) + 2, cols.end());
  std::vector<std::string> hits;
  for (const auto& f : figures) {
    if (f == figure) return f;
    if (f.size() > figure.size() && f.compare(f.size() - figure.size(), figure.size(), figure) == 0 &&
        f[f.size() - figure.size() - 1] == '.')
      hits.push_back(f);
  }
  if (hits.size() == 1) return hits.front();
  std::string list;
  for (const auto& f : hits.empty() ? figures : hits) list += (list.empty() ? "" : ", ") + f;
  if (hits.empty())
    throw std::invalid_argument("--figure " + params::user_text(figure) + " is not a summary figure of " +
                                job.scenario + ", accepted: " + list);
  throw std::invalid_argument("--figure " + params::user_text(figure) + " is ambiguous, write one of: " + list);
}

void make_sweep_report(const SweepJob& job) {
  if (!job.report || report_disabled_by_environment()) return;
  std::vector<std::string> args{job.dir.string()};
  if (!job.figure.empty()) args.insert(args.end(), {"--figure", job.figure});
  const std::string why = run_report_script("sweep_report.py", args);
  if (why.empty())
    std::printf("  map and report: %s, %s\n", (job.dir / "map.png").string().c_str(),
                (job.dir / "report.html").string().c_str());
  else
    std::fprintf(stderr, "monopod: sweep %s: map.png and report.html not made: %s (--no-report skips them)\n",
                 job.scenario.c_str(), why.c_str());
  std::fflush(stdout);
}

}  // namespace monopod::cli
