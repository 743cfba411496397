#!/usr/bin/env python3
"""Figures of the hosm-spring-failure scenario, mirroring Figs. 4-7 of Gamba, Leite &
Featherstone (HOSM observer paper). Usage: hosm-spring-failure.py OUT_DIR
(reads hosm.csv, unbroken.csv, measured.csv, rigid.csv, summary.json; writes
fig4_landing_states.png, fig5_estimates.png, fig6_tracking.png, fig7_spring.png,
fig_variants.png into OUT_DIR)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Columns by name, the unit dropped: the header "q2 [m]" is the key "q2"; an empty field
    (a figure that does not apply, e.g. the observer's columns in unbroken.csv) is NaN."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    return {k.split(" [")[0]: [float(r[k]) if r[k] != "" else math.nan for r in rows] for k in rows[0]}


def shade_flights(ax, flights):
    lo, hi = ax.get_xlim()
    for f in flights:
        a, b = f.get("liftoff_s"), f.get("touchdown_s")
        if b is None:
            b = hi
        if a < hi and b > lo:
            ax.axvspan(a, b, color="0.85", zorder=0)
    ax.set_xlim(lo, hi)


def window(log, t0, t1):
    return [i for i, t in enumerate(log["t"]) if t0 <= t <= t1]


def main(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    t_track = s["tracking_start_s"]  # track_start = settled: when the robot came to rest
    h = read_csv(os.path.join(out, "hosm.csv"))
    flights = s["variants"]["hosm"]["flights"]
    land = window(h, 0.0, t_track)
    tl = [h["t"][i] for i in land]

    # Fig. 4: the controller's state variables from touchdown until tracking starts.
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(tl, [h["L"][i] for i in land], lw=1, label="L [N m s]")
    ax.plot(tl, [h["Ld"][i] for i in land], lw=1, label="L' [N m]")
    ax.plot(tl, [h["Ldd"][i] / 10 for i in land], lw=1, label="L''/10 [N m/s]")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("L, L', L''/10")
    ax.set_xlim(0, t_track)
    shade_flights(ax, flights)
    ax2 = ax.twinx()
    ax2.plot(tl, [h["qa"][i] for i in land], "k-", lw=1.5, label="qa [rad]")
    ax2.set_ylabel("qa = q1 + q3 [rad]")
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper right", fontsize=8)
    ax.set_title("Fig. 4: controller state from touchdown (flights shaded)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_landing_states.png"), dpi=110)
    plt.close(fig)

    # Fig. 5: the observer's estimates and its error e.
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(tl, [h["Ks_hat"][i] for i in land], "b-", lw=1, label="Ks_hat [N/m]")
    ax.plot(tl, [100 * h["Ds_hat"][i] for i in land], "g-", lw=1, label="100 Ds_hat [N s/m]")
    kt = s["Ks_true"]
    ax.axhline(kt, color="b", ls=":", lw=0.8)
    ax.axhline(100 * s["Ds_true"], color="g", ls=":", lw=0.8)
    fail = s.get("spring_failure_time_s")
    if fail is not None:
        ax.axvline(fail, color="r", ls="--", lw=0.8, label="spring failure %.4f s" % fail)
    ax.set_xlim(0, t_track)
    ax.set_ylim(-500, 3000)
    shade_flights(ax, flights)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("estimates")
    ax2 = ax.twinx()
    ax2.plot(tl, [h["e"][i] for i in land], "m-", lw=0.6, label="e [rad/s]")
    ax2.set_ylabel("e = qa'_hat - qa' [rad/s]")
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], loc="upper right", fontsize=8)
    ax.set_title("Fig. 5: HOSM estimates (true values dotted)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_estimates.png"), dpi=110)
    plt.close(fig)

    # Fig. 6: tracking, springy (HOSM) against rigid and the linear theory.
    rig = read_csv(os.path.join(out, "rigid.csv"))
    fig, ax = plt.subplots(figsize=(9, 4.5))
    tr = window(h, t_track, 1e9)
    ax.plot([h["t"][i] for i in tr], [h["qc"][i] for i in tr], "k:", lw=1, label="qc")
    if rig is not None:
        ax.plot(rig["t"], rig["q_t"], "g-", lw=1, label="q_t (theory)")
        ax.plot(rig["t"], rig["qa"], "r-", lw=1, label="qa rigid")
    ax.plot([h["t"][i] for i in tr], [h["qa"][i] for i in tr], "b-", lw=1, label="qa springy (HOSM)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("[rad]")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 6: absolute-angle tracking")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6_tracking.png"), dpi=110)
    plt.close(fig)

    # Fig. 7: the spring over the whole run.
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(h["t"], [1000 * v for v in h["q2"]], "b-", lw=1, label="q2 [mm]")
    ax.axhline(-1000 * s["parameters"]["failure_compression"], color="r", ls="--", lw=0.8, label="failure threshold")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("q2 [mm]")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7: spring motion, landing and tracking")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_spring.png"), dpi=110)
    plt.close(fig)

    # The three spring-force variants: qa until each falls or the run ends.
    fig, ax = plt.subplots(figsize=(9, 3.8))
    for name, style in (("hosm", "b-"), ("unbroken", "r-"), ("measured", "g-")):
        v = read_csv(os.path.join(out, name + ".csv"))
        if v is None:
            continue
        vs = s["variants"][name]
        lab = name + (" (fell %.2f s)" % vs["fell_time_s"] if vs["fell"] else " (stays up)")
        ax.plot(v["t"], v["qa"], style, lw=1, label=lab)
    ax.set_xlim(0, min(4.0, h["t"][-1]))
    ax.set_ylim(-2, 2)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("qa [rad]")
    ax.legend(fontsize=8)
    ax.set_title("Spring-force variants of the torque map")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_variants.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: hosm-spring-failure.py OUT_DIR")
    main(sys.argv[1])
