#!/usr/bin/env python3
"""Figures of the frank-step-length scenario. Usage: frank-step-length.py OUT_DIR (reads
log.csv, hops.csv, raibert_hops.csv, slip_series.csv, approx.csv, summary.json; writes
fig3_slip_series.png, fig4_body_approx.png, fig5_step_length.png)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = {}
    if not rows:
        return out
    for k in rows[0]:
        vals = []
        for r in rows:
            try:
                vals.append(float(r[k]) if r[k] != "" else math.nan)  # empty: not applicable
            except ValueError:
                vals.append(r[k])
        out[k.split(" [")[0]] = vals  # "step [m]" is read as step
    return out


def fig3(d):
    s = read_csv(os.path.join(d, "slip_series.csv"))
    if not s:
        return
    deg = 180.0 / math.pi
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(s["t"], [x * deg for x in s["theta_numerical"]], "b-", lw=2, label="active SLIP model, eqs. 1-2 under eq. 13 (RK4)")
    for n, st in ((0, "k:"), (1, "g--"), (2, "r-.")):
        a1.plot(s["t"], [x * deg for x in s[f"theta_series{n}"]], st, label=f"series, order {n} (eq. 12)")
    a1.set_ylabel("leg angle theta [deg]")
    a1.legend(fontsize=8)
    a1.set_title("SLIP stance: perturbation series vs the active SLIP model")
    for n, st in ((0, "k:"), (1, "g--"), (2, "r-.")):
        a2.semilogy(s["t"], [max(1e-9, abs(x - y) * deg) for x, y in zip(s[f"theta_series{n}"], s["theta_numerical"])],
                    st, label=f"order {n}")
    a2.set_ylabel("|error| [deg]")
    a2.set_xlabel("time since touchdown [s]")
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig3_slip_series.png"), dpi=120)
    plt.close(fig)


def fig4(d):
    a = read_csv(os.path.join(d, "approx.csv"))
    log = read_csv(os.path.join(d, "log.csv"))
    if not a or not log:
        return
    deg = 180.0 / math.pi
    t0, t1 = min(a["t"]), max(a["t"])
    idx = [i for i, t in enumerate(log["t"]) if t0 - 0.02 <= t <= t1 + 0.02]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for ax, key, col in ((a1, "theta", "theta_approx"), (a2, "phi", "phi_approx")):
        ax.plot([log["t"][i] for i in idx], [log[key][i] * deg for i in idx], "b-", lw=2, label="full simulation")
        for phase, st in (("stance", "go--"), ("flight", "g--")):
            j = [k for k, p in enumerate(a["phase"]) if p == phase]
            lab = {"stance": "stance approx. (eqs. 12, 20, 21 about the stance)",
                   "flight": "flight approx. (phi: eq. 16 along the simulated theta)"}[phase]
            ax.plot([a["t"][k] for k in j], [a[col][k] * deg for k in j], st, ms=3, label=lab)
        ax.set_ylabel(f"{key} [deg]")
        ax.legend(fontsize=7, loc="upper right" if key == "theta" else "upper left")
    a1.set_title("Leg and body angles: approximations vs full simulation (one hop)")
    a2.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig4_body_approx.png"), dpi=120)
    plt.close(fig)


def fig5(d):
    h = read_csv(os.path.join(d, "hops.csv"))
    r = read_csv(os.path.join(d, "raibert_hops.csv")) if os.path.exists(os.path.join(d, "raibert_hops.csv")) else {}
    log = read_csv(os.path.join(d, "log.csv"))
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    warm = s["parameters"]["warmup_hops"]
    fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(8, 9))
    a1.fill_between(h["hop"], h["step_range_min"], h["step_range_max"], step="mid", color="tab:green", alpha=0.15,
                    label="feasible range at the take-off before (body filter passed)")
    a1.step(h["hop"], h["step_ref"], "k-", where="mid", label="reference S_r")
    a1.plot(h["hop"], h["step"], "bo-", ms=4, label="achieved (planner)")
    a1.plot(h["hop"], h["step_predicted"], "g^", ms=4, label="planner's prediction")
    if r:
        a1.plot(r["hop"], r["step"], "rs:", ms=3, label="Raibert's law alone")
    a1.axvspan(-0.5, warm - 0.5, color="0.9", zorder=0)
    a1.set_ylabel("step length [m]")
    a1.legend(fontsize=7)
    mean = s["summary"].get("step_length_error_mean_pct") if "summary" in s else s.get("step_length_error_mean_pct")
    mx = s["summary"].get("step_length_error_max_pct") if "summary" in s else s.get("step_length_error_max_pct")
    a1.set_title(f"Step-length regulation: error mean {mean if mean is None else round(mean, 2)} %, "
                 f"max {mx if mx is None else round(mx, 2)} % (paper: 1.4 %, 3.5 %)", fontsize=9)
    a2.plot(h["hop"], h["error"], "bo-", ms=4, label="planner: |S - S_r| / S_r")
    a2.plot(h["hop"], [100 * abs(a - b) / c for a, b, c in zip(h["step"], h["step_predicted"], h["step_ref"])],
            "g^-", ms=3, label="planner: |S - S_predicted| / S_r")
    if r:
        a2.plot(r["hop"], r["error"], "rs:", ms=3, label="Raibert alone")
    a2.set_ylabel("error [%]")
    a2.set_xlabel("hop")
    a2.legend(fontsize=7)
    a3.plot(h["hop"], h["phi_td"], "bo-", ms=4, label="achieved")
    a3.plot(h["hop"], h["phi_td_predicted"], "g^", ms=4, label="predicted at the take-off before")
    a3.plot(h["hop"], h["phi_td_target"], "k_", ms=8, label="target (bias correction)")
    thr = s["parameters"]["planner"]["phi_thresh"] * 180.0 / math.pi
    a3.axhline(thr, color="r", lw=0.8, ls="--", label="body filter +-phi_thresh")
    a3.axhline(-thr, color="r", lw=0.8, ls="--")
    a3.axvspan(-0.5, warm - 0.5, color="0.9", zorder=0)
    a3.set_ylabel("body angle at touchdown [deg]")
    a3.set_xlabel("hop")
    a3.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "fig5_step_length.png"), dpi=120)
    plt.close(fig)


def main():
    d = sys.argv[1]
    fig3(d)
    fig4(d)
    fig5(d)


if __name__ == "__main__":
    main()
