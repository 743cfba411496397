#!/usr/bin/env python3
"""Figures of the springy-leg scenario, mirroring Figs. 3, 4 and 5 of Gamba & Featherstone
(ICRA 2021). Usage: springy-leg.py OUT_DIR   (reads log.csv, rigid.csv, summary.json)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    """Columns by name, the unit dropped: the header "q2 [m]" is the key "q2"."""
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k.split(" [")[0]: [float(r[k]) for r in rows] for k in rows[0]}


def shade_bounce(ax, s):
    """Shades every flight of the summary (located lift-off to touchdown) inside the axis."""
    lo, hi = ax.get_xlim()
    for f in s.get("flights", []):
        a, b = f.get("liftoff_s"), f.get("touchdown_s")
        if a is not None and b is not None and a < hi and b > lo:
            ax.axvspan(a, b, color="0.85", zorder=0)
    ax.set_xlim(lo, hi)


def main(out):
    log = read_csv(os.path.join(out, "log.csv"))
    rig = read_csv(os.path.join(out, "rigid.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    t = log["t"]
    t_track = rig["t"][0]
    # The springy rows from t_track on line up tick for tick with the rigid rows.
    first = next(i for i, ti in enumerate(t) if ti >= t_track - 1e-9)
    qa_springy = log["qa"][first:first + len(rig["t"])]
    landing = [i for i, ti in enumerate(t) if ti < t_track]

    # Fig. 3: controller state variables from landing until settled.
    fig, axes = plt.subplots(4, 1, figsize=(7, 8), sharex=True)
    series = [("L", "L  [N m s]"), ("L'", "L'  [N m]"), ("L''", "L''  [N m/s]"), ("q3", "q3 = qa  [rad]")]
    for ax, (key, label) in zip(axes, series):
        ax.plot([t[i] for i in landing], [log[key][i] for i in landing], "b-", lw=1)
        shade_bounce(ax, s)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
    axes[-1].set_xlabel("t  [s]")
    axes[0].set_title("Controller state variables through landing (shaded: every located flight)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig3_landing_state.png"), dpi=110)
    plt.close(fig)

    # Fig. 4: tracking, qc, theory, springy, rigid.
    fig, ax = plt.subplots(figsize=(9, 4.5))
    ax.plot(rig["t"], rig["qc"], "k:", lw=1.2, label="qc (command)")
    ax.plot(rig["t"], rig["q_t"], "g-", lw=1.2, label="q_t (theory, 1/(1 - s/l1))")
    ax.plot(rig["t"][:len(qa_springy)], qa_springy, "b-", lw=1.0, label="qa springy")
    ax.plot(rig["t"], rig["qa"], "r--", lw=1.0, label="qa rigid")
    ax.set_xlabel("t  [s]")
    ax.set_ylabel("angle  [rad]")
    ax.set_title("Tracking: springy leg RMS %.3f rad, rigid %.3f rad from theory; springy vs rigid RMS %.3f rad"
                 % (s["tracking_rms_springy_vs_theory_rad"], s["tracking_rms_rigid_vs_theory_rad"],
                    s["tracking_rms_springy_vs_rigid_rad"]), fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig4_tracking.png"), dpi=110)
    plt.close(fig)

    # Fig. 5: spring motion from landing to the end of tracking.
    fig, ax = plt.subplots(figsize=(9, 3.5))
    ax.axvspan(t[0], t_track, color="0.9", zorder=0, label="landing and settling")
    ax.plot(t, [100 * v for v in log["q2"]], "b-", lw=0.8)
    ax.set_xlabel("t  [s]")
    ax.set_ylabel("q2 (spring)  [cm]")
    ax.set_title("Spring motion: peak compression %.1f cm at landing, %.1f cm range during tracking"
                 % (100 * s["landing_peak_compression_m"], 100 * s["tracking_spring_range_m"]), fontsize=9)
    ax.grid(True, lw=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig5_spring.png"), dpi=110)
    plt.close(fig)
    print("figures written to", out)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out/springy-leg")
