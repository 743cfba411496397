#!/usr/bin/env python3
"""DIR/map.png and DIR/report.html for a `monopod sweep` folder (DIR/sweep.json, DIR/runs.csv).

Usage: sweep_report.py DIR [--figure NAME]   (run by `monopod sweep` after the rows;
apps/monopod/sweep_report.hpp). NAME is a column of runs.csv (the CLI has resolved it).

The swept parameters are runs.csv's columns between `run` and `class`: the --grid axes in
order, then the --random ones (sweep.json). What map.png shows:
  two grid axes, nothing else swept: a heat map, one cell per run, of its class (survived,
      fell, failed), the first --grid along x; with --figure a second panel maps that figure
      (blank where the run has none: null);
  one swept parameter: a line plot of the figure (with --figure; else of the class)
      against it, each point coloured by its class;
  anything else (random draws, more than two axes): the runs as points over the first two
      swept parameters, coloured by class (and by the figure in a second panel).
report.html (self-contained: the PNG inline) gives the sweep's arguments, the count of each
class and the map. scripts/sweep_map.py draws other cuts of the same runs.csv.
"""
import argparse
import base64
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

CLASSES = ["failed", "fell", "survived"]
COLOURS = {"failed": "#7f7f7f", "fell": "#d9534f", "survived": "#5cb85c"}


def value(text):
    """A runs.csv field as a number: true/false as 1/0, empty (null) or text as None."""
    if text in ("true", "false"):
        return 1.0 if text == "true" else 0.0
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def edges(values):
    """Cell edges around sorted grid values (midpoints; half a step beyond the ends)."""
    if len(values) == 1:
        return [values[0] - 0.5, values[0] + 0.5]
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [values[0] - (mids[0] - values[0])] + mids + [values[-1] + (values[-1] - mids[-1])]


def legend(ax, counts):
    ax.legend(handles=[Patch(color=COLOURS[c], label="%s %d" % (c, counts[c])) for c in reversed(CLASSES)],
              loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)


def draw(rows, swept, n_grid, figure, png):
    """map.png; returns a sentence saying what it shows."""
    counts = {c: sum(1 for r in rows if r["class"] == c) for c in CLASSES}
    code = {c: i for i, c in enumerate(CLASSES)}
    cmap = ListedColormap([COLOURS[c] for c in CLASSES])
    if len(swept) == 1:
        x = swept[0]
        fig, ax = plt.subplots(figsize=(6.4, 4.0))
        pts = sorted((value(r[x]), r) for r in rows if value(r[x]) is not None)
        if figure:
            line = [(px, value(r[figure])) for px, r in pts]
            ax.plot([p for p, v in line if v is not None], [v for p, v in line if v is not None], color="#444",
                    lw=1, zorder=1)
            for c in CLASSES:
                sel = [(px, value(r[figure])) for px, r in pts if r["class"] == c and value(r[figure]) is not None]
                ax.scatter([p for p, _ in sel], [v for _, v in sel], color=COLOURS[c], s=22, zorder=2)
            ax.set_ylabel(figure)
            nulls = sum(1 for _, r in pts if value(r[figure]) is None)
            ax.set_title("%s against %s (%d runs%s)" % (figure, x, len(rows), ", %d null" % nulls if nulls else ""),
                         fontsize=9)
            what = "a line plot of %s against %s" % (figure, x)
        else:
            ax.scatter([p for p, _ in pts], [code[r["class"]] for _, r in pts], c=[code[r["class"]] for _, r in pts],
                       cmap=cmap, vmin=-0.5, vmax=2.5, s=22)
            ax.set_yticks(range(len(CLASSES)), CLASSES)
            ax.set_ylim(-0.5, 2.5)
            ax.set_title("class of %d runs against %s" % (len(rows), x), fontsize=9)
            what = "the class of each run against %s" % x
        ax.set_xlabel(x)
        legend(ax, counts)
    else:
        x, y = swept[0], swept[1]
        pts = [(value(r[x]), value(r[y]), r) for r in rows]
        xs, ys = sorted({p[0] for p in pts}), sorted({p[1] for p in pts})
        cells = {(p[0], p[1]): p[2] for p in pts}
        grid = n_grid == 2 and len(swept) == 2 and len(cells) == len(pts) == len(xs) * len(ys)
        panels = 2 if figure else 1
        fig, axes = plt.subplots(1, panels, figsize=(5.4 * panels, 4.2), squeeze=False)
        ax = axes[0][0]
        if grid:
            z = [[code[cells[(a, b)]["class"]] for a in xs] for b in ys]
            ax.pcolormesh(edges(xs), edges(ys), z, cmap=cmap, vmin=-0.5, vmax=2.5, edgecolors="white", linewidth=0.3)
            what = "a heat map of the class over %s and %s" % (x, y)
        else:
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], c=[code[p[2]["class"]] for p in pts], cmap=cmap,
                       vmin=-0.5, vmax=2.5, s=14)
            what = "the class of each run as a point over %s and %s" % (x, y)
        legend(ax, counts)
        ax.set_title("class of %d runs" % len(rows), fontsize=9)
        ax.set_xlabel(x)
        ax.set_ylabel(y)
        if figure:
            ax = axes[0][1]
            vals = [value(p[2][figure]) for p in pts]
            if grid:
                z = [[value(cells[(a, b)][figure]) if value(cells[(a, b)][figure]) is not None else math.nan
                      for a in xs] for b in ys]
                m = ax.pcolormesh(edges(xs), edges(ys), z, cmap="viridis", edgecolors="white", linewidth=0.3)
            else:
                keep = [(p, v) for p, v in zip(pts, vals) if v is not None]
                m = ax.scatter([p[0] for p, _ in keep], [p[1] for p, _ in keep], c=[v for _, v in keep],
                               cmap="viridis", s=14)
            if any(v is not None for v in vals):
                fig.colorbar(m, ax=ax)
            ax.set_title("%s (blank: null, %d of %d runs)" % (figure, sum(v is None for v in vals), len(rows)),
                         fontsize=9)
            ax.set_xlabel(x)
            ax.set_ylabel(y)
            what += ", and of %s beside it" % figure
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return what, counts


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--figure")
    a = ap.parse_args()
    with open(os.path.join(a.dir, "sweep.json")) as f:
        spec = json.load(f)
    with open(os.path.join(a.dir, "runs.csv"), newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    if not rows:
        sys.exit("sweep_report: %s has no runs" % os.path.join(a.dir, "runs.csv"))
    swept = header[1:header.index("class")]
    if a.figure and a.figure not in header:
        sys.exit("sweep_report: --figure %r is not a column of runs.csv" % a.figure)
    png = os.path.join(a.dir, "map.png")
    what, counts = draw(rows, swept, len(spec.get("grid", [])), a.figure, png)

    args = " ".join(["monopod sweep", spec.get("scenario", "")] + ["--grid " + g for g in spec.get("grid", [])] +
                    ["--random " + r for r in spec.get("random", [])] +
                    (["--samples %s --seed %s" % (spec.get("samples"), spec.get("seed"))] if spec.get("random") else []) +
                    ["--set " + s for s in spec.get("set", [])])
    with open(png, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    failed = [r for r in rows if r["class"] == "failed"]
    reasons = {}
    for r in failed:
        reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
    parts = ["<h1>sweep: %s</h1>" % html.escape(spec.get("scenario", "")),
             "<pre class=\"config\">%s</pre>" % html.escape(args),
             "<p>%d runs: %s</p>" % (len(rows), ", ".join("%s %d" % (c, counts[c]) for c in reversed(CLASSES))),
             "<h2>Map</h2><figure><img alt=\"map.png\" src=\"data:image/png;base64,%s\"><figcaption>map.png: %s"
             "</figcaption></figure>" % (data, html.escape(what))]
    if reasons:
        parts.append("<h2>Why runs failed</h2><table><tr><th>runs</th><th>reason</th></tr>%s</table>" % "".join(
            "<tr><td>%d</td><td>%s</td></tr>" % (n, html.escape(k)) for k, n in sorted(reasons.items(),
                                                                                    key=lambda kv: -kv[1])))
    parts.append("<p>Every run: runs.csv (one row per run, the swept values, class, reason and every scalar "
                 "figure of the summary).</p>")
    page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>monopod sweep: %s</title>
<style>
body { font-family: sans-serif; max-width: 1000px; margin: 1em auto; color: #222; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 3px 6px; text-align: left; vertical-align: top; }
pre.config { background: #f6f6f6; padding: 0.5em; font-size: 0.85em; overflow-x: auto; white-space: pre-wrap; }
figure img { max-width: 100%%; }
</style></head><body>
%s
</body></html>
""" % (html.escape(spec.get("scenario", "")), "\n".join(parts))
    path = os.path.join(a.dir, "report.html")
    with open(path + ".partial", "w") as f:
        f.write(page)
    os.replace(path + ".partial", path)
    print("map and report written to %s, %s" % (png, path))


if __name__ == "__main__":
    main()
