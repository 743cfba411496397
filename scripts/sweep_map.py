#!/usr/bin/env python3
"""Heat maps of a `monopod sweep` over two of its parameters, from DIR/runs.csv.

Usage:
  sweep_map.py DIR --x NAME --y NAME [--figure NAME] [--variant PREFIX]
               [--where NAME=VALUE ...] [--x-scale K --x-label TEXT] [--y-scale K --y-label TEXT]
               [--title TEXT] [--png FILE] [--json FILE]

Left panel: each run's class (survived / fell / failed). Right panel (with --figure): that
summary figure, blank where the run has none (null). NAME is a column of runs.csv (the swept
parameters are named by their full path, e.g. touchdown_speed, robot.K; a unique last part is
enough). --variant PREFIX classifies by PREFIX.fell and PREFIX.faults instead of the run's
class column (a scenario that runs several variants per run, e.g. variants.unbroken of
hosm-spring-failure): failed when the run produced no figures or the variant raised a fault,
fell when PREFIX.fell is true, survived otherwise; --figure then also looks for PREFIX.NAME.
On a grid every run is one cell and the survival region's area is the surviving cells times
the cell area (dx dy, in the scaled units); random samples are drawn as points. Runs that
share a cell (a third swept parameter) must be cut to one slice with --where.
Writes the PNG (default DIR/map-[VARIANT-]X-Y.png), prints one line per class count and the
area, and with --json writes them as JSON.
"""
import argparse
import csv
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
COLOURS = ["#7f7f7f", "#d9534f", "#5cb85c"]


def fail(message):
    sys.exit("sweep_map: " + message)


def column(header, name, what):
    """The column named `name`, or the one whose dotted last part(s) end with it."""
    if name in header:
        return name
    hits = [h for h in header if h.endswith("." + name)]
    if len(hits) == 1:
        return hits[0]
    if not hits:
        fail("%s %r is not a column of runs.csv; columns: %s" % (what, name, ", ".join(header)))
    fail("%s %r is ambiguous: %s" % (what, name, ", ".join(hits)))


def number(text, what):
    try:
        v = float(text)
    except ValueError:
        fail("%s: %r is not a number" % (what, text))
    return v


def classify(row, variant):
    if variant is None:
        return row["class"]
    fell, faults = row[variant + ".fell"], row[variant + ".faults"]
    if fell == "" or faults == "":
        return "failed"  # no figures: the run's parameters were refused or it threw
    if faults != "0":
        return "failed"
    return "fell" if fell == "true" else "survived"


def edges(values):
    """Cell edges around sorted grid values (midpoints; half a step beyond the ends)."""
    if len(values) == 1:
        return [values[0] - 0.5, values[0] + 0.5]
    mids = [(a + b) / 2 for a, b in zip(values, values[1:])]
    return [values[0] - (mids[0] - values[0])] + mids + [values[-1] + (values[-1] - mids[-1])]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--x", required=True)
    ap.add_argument("--y", required=True)
    ap.add_argument("--figure")
    ap.add_argument("--variant")
    ap.add_argument("--where", action="append", default=[])
    ap.add_argument("--x-scale", type=float, default=1.0)
    ap.add_argument("--y-scale", type=float, default=1.0)
    ap.add_argument("--x-label")
    ap.add_argument("--y-label")
    ap.add_argument("--title")
    ap.add_argument("--png")
    ap.add_argument("--json")
    a = ap.parse_args()

    path = os.path.join(a.dir, "runs.csv")
    if not os.path.exists(path):
        fail("%s not found (run `monopod sweep ... --out %s` first)" % (path, a.dir))
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = reader.fieldnames or []
        rows = list(reader)
    if not rows:
        fail("%s has no runs" % path)
    xc, yc = column(header, a.x, "--x"), column(header, a.y, "--y")
    if xc == yc:
        fail("--x and --y are both %r" % xc)
    if a.variant is not None:
        for leaf in ("fell", "faults"):
            if a.variant + "." + leaf not in header:
                fail("--variant %r: runs.csv has no column %s.%s" % (a.variant, a.variant, leaf))
    fc = None
    if a.figure:
        if a.variant is not None and a.variant + "." + a.figure in header:
            fc = a.variant + "." + a.figure
        else:
            fc = column(header, a.figure, "--figure")
    for w in a.where:
        if "=" not in w:
            fail("malformed --where %r, should be NAME=VALUE" % w)
        name, value = w.split("=", 1)
        wc = column(header, name, "--where")
        v = number(value, "--where " + name)
        rows = [r for r in rows if r[wc] != "" and math.isclose(float(r[wc]), v, rel_tol=1e-9, abs_tol=1e-12)]
        if not rows:
            fail("--where %s: no run has %s = %s" % (w, wc, value))

    pts = []
    for r in rows:
        if r[xc] == "" or r[yc] == "":
            fail("run %s has no value for %s or %s" % (r["run"], xc, yc))
        fv = r[fc] if fc else ""
        pts.append((float(r[xc]) * a.x_scale, float(r[yc]) * a.y_scale, classify(r, a.variant),
                    float(fv) if fv not in ("", "true", "false") else (1.0 if fv == "true" else 0.0 if fv == "false" else None)))
    xs, ys = sorted({p[0] for p in pts}), sorted({p[1] for p in pts})
    cells = {}
    for p in pts:
        cells.setdefault((p[0], p[1]), []).append(p)
    shared = [k for k, v in cells.items() if len(v) > 1]
    if shared:
        others = [h for h in header[1:header.index("class")] if h not in (xc, yc)]
        fail("%d cells hold more than one run (other swept parameters: %s); cut one slice with --where NAME=VALUE"
             % (len(shared), ", ".join(others) or "none"))
    grid = len(pts) == len(xs) * len(ys)

    counts = {c: sum(1 for p in pts if p[2] == c) for c in CLASSES}
    xl = a.x_label or (xc if a.x_scale == 1 else "%s x %g" % (xc, a.x_scale))
    yl = a.y_label or (yc if a.y_scale == 1 else "%s x %g" % (yc, a.y_scale))
    result = {"runs": len(pts), "x": xc, "y": yc, "variant": a.variant, "grid": grid, **counts}
    if grid and len(xs) > 1 and len(ys) > 1:
        dx, dy = (xs[-1] - xs[0]) / (len(xs) - 1), (ys[-1] - ys[0]) / (len(ys) - 1)
        result["cell_area"] = dx * dy
        result["survived_area"] = counts["survived"] * dx * dy
        result["area_unit"] = "(%s) x (%s)" % (xl, yl)
    else:
        result["cell_area"] = result["survived_area"] = None

    panels = 2 if fc else 1
    fig, axes = plt.subplots(1, panels, figsize=(5.2 * panels, 4.0), squeeze=False)
    ax = axes[0][0]
    cmap = ListedColormap(COLOURS)
    code = {c: i for i, c in enumerate(CLASSES)}
    if grid:
        z = [[code[cells[(x, y)][0][2]] for x in xs] for y in ys]
        ax.pcolormesh(edges(xs), edges(ys), z, cmap=cmap, vmin=-0.5, vmax=2.5, edgecolors="white", linewidth=0.3)
    else:
        ax.scatter([p[0] for p in pts], [p[1] for p in pts], c=[code[p[2]] for p in pts], cmap=cmap, vmin=-0.5,
                   vmax=2.5, s=14)
    ax.legend(handles=[Patch(color=COLOURS[code[c]], label="%s %d" % (c, counts[c])) for c in reversed(CLASSES)],
              loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8, frameon=False)
    area = ("survived area %.4g" % result["survived_area"]) if result["survived_area"] is not None else ""
    ax.set_title(("%s: " % a.variant.split(".")[-1] if a.variant else "") + "class of %d runs%s"
                 % (len(pts), (", " + area) if area else ""), fontsize=9)
    ax.set_xlabel(xl)
    ax.set_ylabel(yl)
    if fc:
        ax = axes[0][1]
        vals = [p[3] for p in pts if p[3] is not None]
        if grid:
            z = [[cells[(x, y)][0][3] if cells[(x, y)][0][3] is not None else math.nan for x in xs] for y in ys]
            m = ax.pcolormesh(edges(xs), edges(ys), z, cmap="viridis", edgecolors="white", linewidth=0.3)
        else:
            m = ax.scatter([p[0] for p in pts if p[3] is not None], [p[1] for p in pts if p[3] is not None], c=vals,
                           cmap="viridis", s=14)
        if vals:
            fig.colorbar(m, ax=ax)
        ax.set_title("%s (blank: null, %d of %d runs)" % (fc, len(pts) - len(vals), len(pts)), fontsize=9)
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        result["figure"] = fc
        result["figure_min"] = min(vals) if vals else None
        result["figure_max"] = max(vals) if vals else None
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    png = a.png or os.path.join(a.dir, "map-%s%s-%s.png" % (a.variant + "-" if a.variant else "", xc, yc))
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print("%s: %d runs: survived %d, fell %d, failed %d%s -> %s" % (
        a.variant or "class", len(pts), counts["survived"], counts["fell"], counts["failed"],
        ", survived area %.6g %s" % (result["survived_area"], result["area_unit"]) if result["survived_area"] is not None
        else "", png))
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=2)
            f.write("\n")


if __name__ == "__main__":
    main()
