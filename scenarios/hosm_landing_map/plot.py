#!/usr/bin/env python3
"""Survival map of the hosm-landing-map scenario: one panel per spring-force variant (and
per landing controller when the CSV has more columns), touchdown CoM offset against touchdown
speed, a cell green when the robot is up at the horizon. Usage: hosm-landing-map.py OUT_DIR
(reads landing_map.csv, summary.json; writes landing_map.png)."""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402


def main(out):
    with open(os.path.join(out, "landing_map.csv")) as f:
        # Columns by name, the unit dropped: the header "cx [m]" is the key "cx".
        rows = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    cxs = sorted({float(r["cx"]) for r in rows})
    vs = sorted({float(r["speed"]) for r in rows})
    variants = [k[:-3] for k in rows[0] if k.endswith("_up")]
    # one row per landing law: the paper's (hosm, unbroken, measured), then the law_ columns
    laws = [[v for v in variants if not v.startswith("law_")], [v for v in variants if v.startswith("law_")]]
    laws = [r for r in laws if r]
    ncol = max(len(r) for r in laws)
    fig, axes = plt.subplots(len(laws), ncol, figsize=(4.2 * ncol, 3.6 * len(laws)), sharex=True, sharey=True,
                             squeeze=False)
    cmap = ListedColormap(["#d9534f", "#5cb85c"])
    dx = (cxs[1] - cxs[0]) * 1000 if len(cxs) > 1 else 1.0
    dv = vs[1] - vs[0] if len(vs) > 1 else 1.0
    law_name = s["parameters"].get("landing_law", "landing_law")
    for row, names in enumerate(laws):
        for ax, name in zip(axes[row], names):
            grid = [[0] * len(cxs) for _ in vs]
            for r in rows:
                i = cxs.index(float(r["cx"]))
                j = vs.index(float(r["speed"]))
                grid[j][i] = int(r[name + "_up"])
            ax.imshow(grid, origin="lower", aspect="auto", cmap=cmap, vmin=0, vmax=1,
                      extent=[cxs[0] * 1000 - dx / 2, cxs[-1] * 1000 + dx / 2, vs[0] - dv / 2, vs[-1] + dv / 2])
            v = s.get(name, {})
            who = ("%s, %s" % (name[4:], law_name)) if name.startswith("law_") else ("%s, paper's law" % name)
            ax.set_title("%s\n%s of %s up, %.3g mm m/s (%.1f %%)" % (who, v.get("survived"), v.get("cells"),
                                                                  v.get("area_mm_m_per_s", 0.0),
                                                                  100.0 * v.get("fraction", 0.0)), fontsize=9)
            if row == len(laws) - 1:
                ax.set_xlabel("touchdown CoM offset [mm]")
        axes[row][0].set_ylabel("touchdown speed [m/s]")
    fig.suptitle("Landing survival (green: up at t = %g s)" % s["parameters"]["horizon"], fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "landing_map.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: hosm-landing-map.py OUT_DIR")
    main(sys.argv[1])
