// The map of a `monopod sweep`: after the rows, DIR/map.png and DIR/report.html, made by
// scenarios/report/sweep_report.py (found and run as `monopod run`'s figure scripts are,
// report.hpp). Two grid axes: a heat map of each run's class, and of the --figure NAME
// beside it; one swept parameter: a line plot of the figure (or the class) against it;
// random draws: points. --no-report or MONOPOD_REPORT=off: none.
#pragma once

#include <string>

#include "sweep.hpp"

namespace monopod::cli {

// The runs.csv column that `figure` names (itself, or the one column whose dotted last
// part(s) it is); empty for no figure. Unknown or ambiguous, or not a summary figure ->
// std::invalid_argument naming the word and the accepted figures.
std::string sweep_figure_column(const SweepJob& job, const std::string& figure);

// Makes job.dir's map.png and report.html; prints where, or on stderr why not (a sweep
// whose rows are written has not failed because its map could not be drawn).
void make_sweep_report(const SweepJob& job);

}  // namespace monopod::cli
