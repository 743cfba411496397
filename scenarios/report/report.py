#!/usr/bin/env python3
"""DIR/report.html for any scenario's output folder, self-contained (no network: the PNGs
inline as base64, the log as inline JSON, plain JS and SVG).

Usage: report.py OUT_DIR   (after `monopod run NAME --out OUT_DIR` and the scenario's own
figure script; scripts/quickstart.sh runs all three).

What it shows is driven by the folder's files, so a new scenario needs nothing here:
  summary.json   scenario, status, failure, "paper_table" rows (figure, paper, ours, note);
  config.toml    the parameters that ran, as --print-config prints them (the CLI writes it);
  *.png          every figure, in name order;
  the logs       every CSV (log.csv first, then by name) whose columns are a robot's
                 coordinates, animated from the log: the DIP family (q1 [rad], q2 [m] or a
                 locked joint 2, q3 [rad], foot_x, foot_y, fx, fy), FRANK (x, y, theta, phi,
                 L, La, fx, fy), or the damped oscillator (x [m]): one trajectory per file
                 (hosm, measured, unbroken) or per value of its `run` column, chosen in
                 the page. Columns are found by name, the unit dropped ("q2 [m]" is q2).
  events.csv     a marker on the time axis at each event (touchdown, lift-off, spring
                 failure, pole switch, ...), of the animated trajectory (its `run` or
                 `variant`).
A folder with no such log (hosm-landing-map) gets the figures, the table and the parameters.
The logs are decimated to one frame per `FRAME_DT` of simulated time (coarser if the page
would hold more than MAX_FRAMES) so the page stays small (< 2 MB, tests/browser).
"""
import base64
import csv
import glob
import html
import json
import math
import os
import sys

FRAME_DT = 0.01  # s of simulated time between animation frames
MAX_FRAMES = 8000  # in all the page's trajectories


def strip_unit(header):
    return header.split(" [")[0]


def read_csv(path):
    """(names without units, units by name, rows of strings)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            return [], {}, []
        rows = list(reader)
    names = [strip_unit(h) for h in header]
    units = {strip_unit(h): (h[h.index(" [") + 2:-1] if " [" in h else "") for h in header}
    return names, units, rows


# What each robot's animation reads: required columns, optional ones.
ROBOTS = {
    "dip": (["t", "q1", "q3", "foot_x", "foot_y"], ["q2", "fx", "fy"]),
    "frank": (["t", "x", "y", "theta", "phi", "L", "La"], ["fx", "fy", "run", "mode"]),
    "oscillator": (["t", "x"], ["tau"]),
}


def robot_of(names):
    for kind in ("dip", "frank", "oscillator"):
        if all(c in names for c in ROBOTS[kind][0]):
            return kind
    return None


def number(text):
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def decimate(rows, it, dt):
    """Rows of one trajectory, one per dt of simulated time (the first and the last kept)."""
    if not rows:
        return rows
    kept, next_t = [], -math.inf
    for r in rows:
        t = number(r[it])
        if t is not None and t >= next_t - 1e-12:
            kept.append(r)
            next_t = t + dt
    if kept[-1] is not rows[-1]:
        kept.append(rows[-1])
    return kept


def round_sig(v, digits=6):
    if v is None or v == 0:
        return v
    return float("%.*g" % (digits, v))


def read_events(out_dir, key_column, key):
    """(t, name) of events.csv, those of trajectory `key` when the file has `key_column`."""
    path = os.path.join(out_dir, "events.csv")
    if not os.path.exists(path):
        return []
    names, _, rows = read_csv(path)
    if "t" not in names or "name" not in names:
        return []
    it, iname = names.index("t"), names.index("name")
    ikey = None
    for c in (key_column, "run", "variant"):
        if c and c in names:
            ikey = names.index(c)
            break
    events = []
    for r in rows:
        if ikey is not None and key is not None and r[ikey] != key:
            continue
        t = number(r[it])
        if t is not None:
            events.append({"t": round_sig(t, 8), "name": r[iname]})
    return events


def trajectories(out_dir, params):
    """The animated logs: every CSV of the first robot found (log.csv first, then by name),
    one trajectory per file, or per value of its `run` column:
    {kind, sources, units, geometry, trajectories: [{name, columns, events}]}, or None."""
    csvs = sorted(glob.glob(os.path.join(out_dir, "*.csv")))
    csvs.sort(key=lambda p: (os.path.basename(p) != "log.csv", os.path.basename(p)))
    kind, sources, units, groups = None, [], {}, []
    for path in csvs:
        if os.path.basename(path) == "events.csv":
            continue
        names, file_units, rows = read_csv(path)
        k = robot_of(names)
        if k is None or not rows or (kind is not None and k != kind):
            continue
        kind = k
        sources.append(os.path.basename(path))
        units.update(file_units)
        stem = os.path.splitext(os.path.basename(path))[0]
        if "run" in names:
            irun = names.index("run")
            by_run = {}
            for r in rows:
                by_run.setdefault(r[irun], []).append(r)
            groups += [(key.replace("_", " "), "run", key, names, g) for key, g in by_run.items()]
        else:
            groups.append((stem, "variant", stem, names, rows))
    if kind is None:
        return None
    # One frame per FRAME_DT, coarser when the page would hold more than MAX_FRAMES in all.
    span = 0.0
    for _, _, _, names, rows in groups:
        it = names.index("t")
        span += max(0.0, (number(rows[-1][it]) or 0.0) - (number(rows[0][it]) or 0.0))
    dt = max(FRAME_DT, span / MAX_FRAMES)
    trajs = []
    for label, key_column, key, names, rows in groups:
        wanted = [c for c in ROBOTS[kind][0] + ROBOTS[kind][1] if c in names and c != "run"]
        kept = decimate(rows, names.index("t"), dt)
        cols = {c: [round_sig(number(r[names.index(c)])) for r in kept] for c in wanted}
        trajs.append({"name": label, "columns": cols, "events": read_events(out_dir, key_column, key)})
    robot = params.get("robot", {}) if isinstance(params.get("robot"), dict) else {}
    geometry = {k: v for k, v in robot.items() if isinstance(v, (int, float))}
    wanted_all = set(c for t in trajs for c in t["columns"])
    return {"kind": kind, "source": ", ".join(sources), "units": {c: units[c] for c in sorted(wanted_all)},
            "geometry": geometry, "trajectories": trajs}


def figure_text(row, failed):
    ours = row.get("ours")
    if ours is None:
        return "not reached (the run failed)" if failed else "none"
    return ("%.4g %s" % (ours, row.get("unit", ""))).strip()


def toml_of(params, prefix=""):
    """The parameters as TOML, for a folder without config.toml (written by older CLIs)."""
    lines, tables = [], []
    for k, v in params.items():
        if isinstance(v, dict):
            tables.append((k, v))
        else:
            lines.append("%s = %s" % (k, json.dumps(v)))
    for k, v in tables:
        lines.append("")
        lines.append("[%s%s]" % (prefix, k))
        lines.append(toml_of(v, prefix + k + "."))
    return "\n".join(lines)


def page(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    name = summary.get("scenario", os.path.basename(os.path.abspath(out_dir)))
    params = summary.get("parameters", {})
    failed = summary.get("status") != "ok"
    config_path = os.path.join(out_dir, "config.toml")
    if os.path.exists(config_path):
        with open(config_path) as f:
            config = f.read()
    else:
        config = toml_of(params)

    parts = []
    status = "ok" if not failed else "failed"
    parts.append("<h1>%s</h1>" % html.escape(name))
    parts.append('<p class="status %s">status: %s</p>' % (status, status))
    failure = summary.get("failure")
    if failure:
        parts.append("<p class=\"failure\">%s</p>" % html.escape(
            "%s (t = %s s, phase %s)" % (failure.get("reason"), failure.get("t_s"), failure.get("phase"))))

    anim = trajectories(out_dir, params)
    if anim:
        parts.append("""<h2>Animation <small>(from %s)</small></h2>
<div id="anim">
  <div class="controls">
    <button id="play" type="button">play</button>
    <label>speed <select id="speed"><option value="0.1">0.1x</option><option value="0.25">0.25x</option>
      <option value="0.5">0.5x</option><option value="1" selected>1x</option></select></label>
    <label id="runlabel">trajectory <select id="run"></select></label>
    <span id="time">t = </span>
  </div>
  <svg id="scene" viewBox="0 0 800 420" width="800" height="420"></svg>
  <div class="timeline"><input id="slider" type="range" min="0" max="0" value="0" step="1">
    <svg id="events" viewBox="0 0 800 28" width="800" height="28" preserveAspectRatio="none"></svg></div>
  <div id="legend"></div>
</div>""" % html.escape(anim["source"]))

    table = summary.get("paper_table") or []
    if table:
        parts.append("<h2>The paper's figures beside ours</h2>")
        parts.append("<table><tr><th>figure</th><th>paper</th><th>ours</th><th>note</th></tr>")
        for r in table:
            parts.append("<tr%s><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>" % (
                ' class="key"' if r.get("key") else "", html.escape(r.get("quantity", "")),
                html.escape(r.get("paper", "")), html.escape(figure_text(r, failed)), html.escape(r.get("note", ""))))
        parts.append("</table>")

    pngs = sorted(glob.glob(os.path.join(out_dir, "*.png")))
    if pngs:
        parts.append("<h2>Figures</h2>")
    for p in pngs:
        with open(p, "rb") as f:
            data = base64.b64encode(f.read()).decode("ascii")
        parts.append('<figure><img alt="%s" src="data:image/png;base64,%s"><figcaption>%s</figcaption></figure>' % (
            html.escape(os.path.basename(p)), data, html.escape(os.path.basename(p))))

    parts.append("<h2>Parameters</h2><pre class=\"config\">%s</pre>" % html.escape(config))

    data = json.dumps(anim, separators=(",", ":")).replace("</", "<\\/") if anim else "null"
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "report.js")) as f:
        script = f.read()
    return """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>monopod: %s</title>
<style>
body { font-family: sans-serif; max-width: 1000px; margin: 1em auto; color: #222; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 3px 6px; text-align: left; vertical-align: top; }
tr.key td:first-child { font-weight: bold; }
.status.failed, .failure { color: #b00; }
pre.config { background: #f6f6f6; padding: 0.5em; font-size: 0.85em; overflow-x: auto; }
figure img { max-width: 100%%; }
#scene { border: 1px solid #ccc; background: #fff; }
.controls { margin: 0.3em 0; }
.timeline { width: 800px; }
#slider { width: 800px; margin: 0; }
#legend { font-size: 0.85em; }
</style></head><body>
%s
<script type="application/json" id="monopod-data">%s</script>
<script>
%s
</script>
</body></html>
""" % (html.escape(name), "\n".join(parts), data, script)


def main(out_dir):
    text = page(out_dir)
    path = os.path.join(out_dir, "report.html")
    with open(path + ".partial", "w") as f:
        f.write(text)
    os.replace(path + ".partial", path)
    print("report written to %s (%.0f kB)" % (path, len(text.encode()) / 1024))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: report.py OUT_DIR")
    main(sys.argv[1])
