#!/usr/bin/env python3
"""The frank-step-length map: a `monopod sweep frank-step-length` over the speed command
(planner.xr_dot) and one reference fraction (reference_fractions), from DIR/runs.csv.

Usage: map.py DIR --png FILE [--json FILE] [--limit PCT]

Three panels: each run's class (survived: the planner's run reached its last hop; fell: it
did not, the sweep's class `failed` with the scenario's reason "the robot fell or stopped"),
the step-length error mean over the measured hops (blank where the run fell; cells at or
below --limit, default 3 %, outlined) and the fraction of the measured hops whose reference
was inside that take-off's feasible range (blank where the run fell). Each cell is annotated
with its value. Prints and (--json) writes the cells at or below the limit.
"""
import argparse
import csv
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--png", required=True)
    ap.add_argument("--json")
    ap.add_argument("--limit", type=float, default=3.0)
    ap.add_argument("--title")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.dir + "/runs.csv")))
    xs = sorted({round(float(r["planner.xr_dot"]), 6) for r in rows})
    ys = sorted({round(float(r["reference_fractions"]), 6) for r in rows})
    cell = {}
    for r in rows:
        key = (round(float(r["planner.xr_dot"]), 6), round(float(r["reference_fractions"]), 6))
        up = r["class"] == "survived"
        num = lambda k: float(r[k]) if r[k] not in ("", "null") else math.nan
        cell[key] = dict(up=up, err=num("step_length_error_mean_pct") if up else math.nan,
                         feas=num("reference_feasible_fraction") if up else math.nan,
                         speed=num("planned.speed_mean_mps"), hops=r["hops"], reason=r["reason"])
    fig, axs = plt.subplots(1, 3, figsize=(15, 4.6))
    ext = [xs[0] - 0.05, xs[-1] + 0.05, ys[0] - 0.1, ys[-1] + 0.1]
    def grid(f):
        return [[f(cell[(x, y)]) for x in xs] for y in ys]
    up = grid(lambda c: 1.0 if c["up"] else 0.0)
    axs[0].imshow(up, origin="lower", extent=ext, aspect="auto", cmap=matplotlib.colors.ListedColormap(["#d9534f", "#5cb85c"]),
                  vmin=0, vmax=1)
    n_up = sum(c["up"] for c in cell.values())
    axs[0].set_title("survived %d (green), fell %d (red) of %d; the number: hops measured" % (n_up, len(cell) - n_up, len(cell)), fontsize=9)
    for (x, y), c in cell.items():
        axs[0].text(x, y, c["hops"] if c["up"] else "fell\n" + c["hops"], ha="center", va="center", fontsize=8)
    err = grid(lambda c: c["err"])
    im = axs[1].imshow(err, origin="lower", extent=ext, aspect="auto", cmap="viridis_r", vmin=0, vmax=6)
    fig.colorbar(im, ax=axs[1], label="step error mean [%] (colour clipped at 6)")
    axs[1].set_title("step-length error mean [%%] (blank: fell; outlined: <= %g %%)" % a.limit, fontsize=9)
    good = []
    for (x, y), c in cell.items():
        if c["up"]:
            axs[1].text(x, y, "%.2f" % c["err"], ha="center", va="center", fontsize=8,
                        color="black" if c["err"] < 3.5 else "white")
            if c["err"] <= a.limit:
                good.append([x, y, c["err"]])
                axs[1].add_patch(Rectangle((x - 0.05, y - 0.1), 0.1, 0.2, fill=False, ec="red", lw=1.5))
    feas = grid(lambda c: c["feas"])
    im2 = axs[2].imshow(feas, origin="lower", extent=ext, aspect="auto", cmap="viridis", vmin=0.5, vmax=1)
    fig.colorbar(im2, ax=axs[2], label="fraction of measured hops")
    axs[2].set_title("references inside the feasible range (blank: fell)", fontsize=9)
    for (x, y), c in cell.items():
        if c["up"]:
            axs[2].text(x, y, "%.2f" % c["feas"], ha="center", va="center", fontsize=8)
    for ax in axs:
        ax.set_xticks(xs)
        ax.set_yticks(ys)
        ax.set_xlabel("speed command x_r' [m/s] (planner.xr_dot)")
        ax.set_ylabel("reference fraction f (reference_fractions)")
    fig.suptitle(a.title or "frank-step-length: %d runs, defaults otherwise" % len(cell))
    fig.tight_layout()
    fig.savefig(a.png, dpi=110)
    print("%d runs: survived %d, fell %d; mean error <= %g %% in %d cells: %s" % (
        len(cell), n_up, len(cell) - n_up, a.limit, len(good), ", ".join("(%g, %g)" % (x, y) for x, y, _ in sorted(good))))
    if a.json:
        json.dump(dict(runs=len(cell), survived=n_up, fell=len(cell) - n_up, limit_pct=a.limit, cells_within=sorted(good),
                       speed_mean=sorted([[x, y, c["speed"]] for (x, y), c in cell.items()])), open(a.json, "w"), indent=1)


if __name__ == "__main__":
    main()
