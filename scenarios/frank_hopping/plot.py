#!/usr/bin/env python3
"""Figures of the frank-hopping scenario. Usage: frank-hopping.py OUT_DIR (reads log.csv,
events.csv, summary.json; writes leg_length.png, body_angle.png, currents.png, stick_hop.png,
speed.png)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

RUNS = ["in place", "forward", "constant angle"]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = {}
    for k in rows[0]:
        key = k.split(" [")[0]  # the header "L [m]" is the key "L"
        try:
            out[key] = [float(r[k]) for r in rows]
        except ValueError:
            out[key] = [r[k] for r in rows]
    return out


def shade_stance(ax, log, idx):
    """Grey bands where the robot is in stance (mode 1), inside the axis."""
    start = None
    for i in idx:
        st = log["mode"][i] == 1
        if st and start is None:
            start = log["t"][i]
        if not st and start is not None:
            ax.axvspan(start, log["t"][i], color="0.9", zorder=0)
            start = None
    if start is not None:
        ax.axvspan(start, log["t"][idx[-1]], color="0.9", zorder=0)


def window(log, run, t0, t1):
    return [i for i, (r, t) in enumerate(zip(log["run"], log["t"])) if r == run and t0 <= t <= t1]


def main(out):
    log = read_csv(os.path.join(out, "log.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    runs = [s["in_place"], s["forward"], s["constant_angle"]]
    # Three hops of the forward run, from its last measured hops.
    hl = runs[1]["hop_list"]
    t0 = hl[-4]["touchdown_s"] if len(hl) >= 4 else log["t"][0]
    t1 = hl[-1]["touchdown_s"] if hl else log["t"][-1]
    idx = window(log, "forward", t0 - 0.02, t1 + 0.02)
    t = [log["t"][i] for i in idx]

    fig, ax = plt.subplots(figsize=(8, 3.5))
    Ls = [log["L"][i] if log["mode"][i] == 1 else math.nan for i in idx]
    Lr = [log["L_ref"][i] if log["mode"][i] == 1 else math.nan for i in idx]
    ax.plot(t, [log["L"][i] for i in idx], color="0.6", lw=0.8, label="L (flight: on its stop)")
    ax.plot(t, Lr, "r--", lw=1.5, label="L_ref (stance)")
    ax.plot(t, Ls, "b", lw=1.0, label="L (stance, HOPFL)")
    shade_stance(ax, log, idx)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("leg length [m]")
    rms = runs[1]["leg_length_tracking_rms_m"]
    ax.set_title("forward run: leg length through stance (RMS error %.2g m)" % (rms or math.nan))
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "leg_length.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    for run, name, c in [("in_place", RUNS[0], "g"), ("forward", RUNS[1], "b"), ("constant_angle", RUNS[2], "r")]:
        ii = [i for i, r in enumerate(log["run"]) if r == run]
        ax.plot([log["t"][i] for i in ii], [math.degrees(log["phi"][i]) for i in ii], c, lw=0.8, label=name)
        ax.plot([log["t"][i] for i in ii], [math.degrees(log["theta"][i]) for i in ii], c + ":", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("angle [deg]")
    ax.set_title("body angle phi (solid) and leg angle theta (dotted), all runs")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "body_angle.png"), dpi=120)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    ax.plot(t, [log["u_leg"][i] for i in idx], "b", lw=1.0, label="u_leg (SEA)")
    ax.plot(t, [log["u_hip"][i] for i in idx], "r", lw=1.0, label="u_hip")
    ax.axhline(20, color="k", lw=0.5, ls="--")
    ax.axhline(-20, color="k", lw=0.5, ls="--")
    shade_stance(ax, log, idx)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("current [A]")
    ax.set_title("forward run: motor currents (limit +-20 A; saturated %.3g of ticks)"
                 % (runs[1]["current_saturated_fraction"] or 0))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "currents.png"), dpi=120)
    plt.close(fig)

    # Stick figures of one hop (touchdown to touchdown) of the forward run, every 25 ms.
    if len(hl) >= 2:
        a, b = hl[-2]["touchdown_s"], hl[-1]["touchdown_s"]
        ii = window(log, "forward", a, b)
        fig, ax = plt.subplots(figsize=(10, 3.2))
        l1 = s["parameters"]["robot"]["l1"] if "parameters" in s else 0.162
        last = -1.0
        for i in ii:
            if log["t"][i] - last < 0.025 - 1e-9 and i != ii[-1]:
                continue
            last = log["t"][i]
            x, y, th, ph, L = (log[k][i] for k in ("x", "y", "theta", "phi", "L"))
            hx, hy = x + L * math.sin(th), y + L * math.cos(th)
            bx, by = hx + l1 * math.sin(ph), hy + l1 * math.cos(ph)
            col = "b" if log["mode"][i] == 1 else "0.4"
            ax.plot([x, hx], [y, hy], color=col, lw=1.2)
            ax.plot([hx - 0.6 * (bx - hx), bx + 0.6 * (bx - hx)], [hy - 0.6 * (by - hy), by + 0.6 * (by - hy)],
                    color="k", lw=2.5)
            ax.plot(bx, by, "ko", ms=3)
        ax.axhline(0, color="k", lw=0.8)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title("one forward hop, every 25 ms (stance leg blue, flight grey; body with its CoM dot)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "stick_hop.png"), dpi=120)
        plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 3.5))
    for r, name, c in [(runs[0], RUNS[0], "g"), (runs[1], RUNS[1], "b"), (runs[2], RUNS[2], "r")]:
        ax.plot([h["touchdown_s"] for h in r["hop_list"]], [h["speed_mps"] for h in r["hop_list"]], c + "o-", ms=3,
                label=name)
    xr = s["parameters"]["xr_dot"] if "parameters" in s else 0.4
    ax.axhline(xr, color="k", lw=0.5, ls="--")
    ax.set_xlabel("touchdown time [s]")
    ax.set_ylabel("hop speed [m/s]")
    ax.set_title("forward speed per hop: Raibert's law (K = %.3g) and the constant touchdown angle"
                 % s["raibert_gain"])
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "speed.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/frank-hopping")
