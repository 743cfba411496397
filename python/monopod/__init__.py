"""monopod from Python: the scenarios, their parameters, runs and sweeps.

    import monopod
    monopod.scenarios()                       # {name: description}
    monopod.config("springy-leg")             # the parameters, nested (as --print-config)
    monopod.parameters("springy-leg")         # {path: Parameter(value, unit, description, bound)}
    r = monopod.run("springy-leg", K=2500)    # or robot__K=2500, or {"robot.K": 2500}
    r.status, r.reason, r.summary, r.paper_table, r.logs["log"]["q2 [m]"], r.events
    s = monopod.sweep("springy-leg", grid={"K": (1800, 2200, 3)})
    s["class"], s["robot.K"], s["peak_compression_m"]

Everything comes from the C++ library the `monopod` CLI is built from (the extension
monopod._monopod): the same scenario registry, reflected parameters, --set parsing and its
messages, summary.json and sweep rows. A parameter the CLI would refuse raises ValueError
with the CLI's one-line message; a run that fails returns status "failed" and its reason.
The GIL is released while C++ runs, so runs on several Python threads run in parallel.
"""
import json
import os
from collections import namedtuple

import numpy as np

from . import _monopod

__all__ = ["scenarios", "config", "config_toml", "parameters", "run", "sweep", "Result", "SweepResult", "Parameter"]

Parameter = namedtuple("Parameter", "value unit description bound")


def scenarios():
    """{name: one-line description} of every scenario, in `monopod list`'s order."""
    return dict(_monopod.scenarios())


def _text(value):
    """A Python value as the CLI's --set text."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))  # the shortest text that reads back to the same double
    if isinstance(value, (list, tuple, np.ndarray)):
        return ",".join(_text(v) for v in value)
    return str(value)


def _flatten(d, prefix, out):
    for k, v in d.items():
        name = prefix + str(k)
        if isinstance(v, dict):
            _flatten(v, name + ".", out)
        else:
            out.append((name, v))


def _assignments(params, kwargs):
    """NAME=VALUE texts, as `--set` takes them: a dict (dotted names, or nested dicts), then
    keyword arguments (robot__K for robot.K)."""
    pairs = []
    if params is not None:
        if not isinstance(params, dict):
            raise TypeError("parameters should be a dict of NAME: VALUE, got %s" % type(params).__name__)
        _flatten(params, "", pairs)
    pairs += [(k.replace("__", "."), v) for k, v in kwargs.items()]
    return ["%s=%s" % (name, _text(v)) for name, v in pairs]


def config(name, params=None, **kwargs):
    """The parameters of scenario `name` (defaults, then `params` and keyword arguments,
    validated) as a nested dict, the same reflection as `monopod run NAME --print-config`."""
    return json.loads(_monopod.config_json(name, _assignments(params, kwargs)))


def config_toml(name, params=None, **kwargs):
    """The parameters as `monopod run NAME --print-config` prints them (TOML with units)."""
    return _monopod.config_toml(name, _assignments(params, kwargs))


def parameters(name):
    """{dotted path: Parameter(value, unit, description, bound)}: every parameter of
    scenario `name` with its default, as `monopod list` shows it."""
    return {p: Parameter(v, u, d, b) for p, v, u, d, b in _monopod.parameters(name)}


def _structured(columns):
    """A numpy structured array from [(name, float64 array | list of str)]."""
    arrays = [a if isinstance(a, np.ndarray) else np.array(a, dtype=str) for _, a in columns]
    if not arrays:
        return np.zeros(0)
    return np.rec.fromarrays(arrays, names=[n for n, _ in columns]).view(np.ndarray)


def _records(table):
    """The rows of a structured array as dicts (the events)."""
    names = table.dtype.names or ()
    return [{n: (row[n].item() if hasattr(row[n], "item") else row[n]) for n in names} for row in table]


class Result:
    """One run of a scenario.

    status       "ok" or "failed"
    reason       the failed run's one line (what failed, when, in which phase), as the CLI prints it; None if ok
    summary      summary.json as a dict: scenario, status, failure, parameters, every figure, paper_table
    paper_table  the paper's figures beside ours: [{quantity, paper, ours, unit, note, key}]
    logs         {file stem: numpy structured array}, columns named as in the CSV, units
                 included ("q2 [m]"); None when run with logs=False
    events       the events (events.csv) as a list of dicts; [] when the scenario logs none
    out          the folder the run wrote, or None
    """

    def __init__(self, summary, reason, logs, out):
        self.summary = summary
        self.status = summary["status"]
        self.reason = reason or None
        self.failure = summary.get("failure")
        self.paper_table = summary.get("paper_table", [])
        self.logs = None if logs is None else {stem: _structured(cols) for stem, cols in logs}
        self.events = _records(self.logs["events"]) if self.logs and "events" in self.logs else []
        self.out = out

    def __repr__(self):
        return "<monopod.Result %s: %s%s>" % (self.summary.get("scenario"), self.status,
                                              ", " + self.reason if self.reason else "")


def run(name, params=None, *, out=None, logs=True, **kwargs):
    """Runs scenario `name` once and returns its Result.

    Parameters: the scenario's defaults, then `params` (a dict of dotted names, e.g.
    {"robot.K": 2500}, or nested dicts), then keyword arguments (K=2500, or robot__K=2500
    for robot.K: "__" stands for the dot), then validation. A parameter the CLI would
    refuse raises ValueError with the CLI's message ("K = -1 (N/m), should be > 0").

    Files: with `out`, the folder gets what `monopod run NAME --out OUT --no-report`
    writes (the logs, config.toml, summary.json). Without it nothing is left on disk: the
    logs are written to a private temporary folder, read into .logs and deleted with it;
    logs=False computes only (no file at all, as `monopod sweep` runs) and .logs is None.
    """
    summary, reason, tables = _monopod.run(name, _assignments(params, kwargs),
                                           "" if out is None else os.fspath(out), bool(logs))
    return Result(json.loads(summary), reason, tables, None if out is None else os.fspath(out))


def _axis(name, spec, n_parts):
    name = name.replace("__", ".")
    if isinstance(spec, str):
        return "%s=%s" % (name, spec)
    spec = tuple(spec)
    if len(spec) != n_parts:
        raise ValueError("%s: %r, should be %s" % (name, spec, "(lo, hi, n)" if n_parts == 3 else "(lo, hi)"))
    return "%s=%s" % (name, ":".join(_text(v) for v in spec))


def _column(values):
    """A runs.csv column as numpy: float64 when every field is a number (NaN: empty, a
    figure that did not happen), bool for true/false, else text."""
    if all(v in ("true", "false") for v in values) and values:
        return np.array([v == "true" for v in values])
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


class SweepResult:
    """The rows of a sweep, as `monopod sweep` writes them to runs.csv.

    columns   runs.csv's header: run, the swept parameters (full paths), class, reason, every
              scalar figure of the summary (dotted)
    lines     the rows as runs.csv's lines (without the header), in run order
    s[NAME]   a column as a numpy array (float64, bool or str); s["class"] is survived,
              fell or failed; NAME may be a unique last part ("K" for robot.K)
    out       the sweep's folder, or None
    """

    def __init__(self, header, lines, out):
        self.columns = _monopod.split_csv(header)
        self.lines = list(lines)
        self.out = out
        rows = [_monopod.split_csv(line) for line in self.lines]
        self._data = {c: _column([r[i] for r in rows]) for i, c in enumerate(self.columns)}
        self._data["run"] = self._data["run"].astype(np.int64)  # the run index

    def __len__(self):
        return len(self.lines)

    def keys(self):
        return list(self.columns)

    def __getitem__(self, name):
        if name in self._data:
            return self._data[name]
        hits = [c for c in self.columns if c.endswith("." + name)]
        if len(hits) == 1:
            return self._data[hits[0]]
        raise KeyError("%r is %s; columns: %s" % (name, "ambiguous" if hits else "not a column",
                                                  ", ".join(hits or self.columns)))

    def counts(self):
        """{class: number of runs}."""
        cls = self._data["class"]
        return {c: int(np.sum(cls == c)) for c in ("survived", "fell", "failed")}

    def __repr__(self):
        return "<monopod.SweepResult %d runs: %s>" % (len(self), self.counts())


def sweep(name, grid=None, random=None, *, samples=1, seed=1, threads=0, params=None, out=None, figure=None,
          report=False, quiet=True, **kwargs):
    """Runs scenario `name` over a grid and/or random draws of its parameters, as
    `monopod sweep` does, and returns the rows (SweepResult: the same values as runs.csv).

    grid      {NAME: (lo, hi, n)}: n values from lo to hi inclusive (or "LO:HI:N"); the
              first entry varies slowest
    random    {NAME: (lo, hi)}: `samples` uniform draws per grid point, from `seed`
    params    fixed parameters for every run (dict, as run()), and keyword arguments
    threads   0: every core
    out       None: rows in memory, no file written; a folder: written as `monopod sweep
              --out` writes it (sweep.json, runs.csv; resumable), with map.png and
              report.html when report=True (`figure`: the summary figure mapped)
    """
    g = [_axis(k, v, 3) for k, v in (grid or {}).items()]
    r = [_axis(k, v, 2) for k, v in (random or {}).items()]
    header, lines = _monopod.sweep(name, g, r, _assignments(params, kwargs), int(samples), int(seed), int(threads),
                                   "" if out is None else os.fspath(out), figure or "", bool(report), bool(quiet))
    return SweepResult(header, lines, None if out is None else os.fspath(out))
