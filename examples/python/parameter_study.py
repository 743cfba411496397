"""Springy-leg landing: peak spring compression and survival against K and touchdown speed.
Usage: PYTHONPATH=build/python python3 examples/python/parameter_study.py [FIGURE.png]"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import monopod

# 4 stiffnesses x 5 touchdown speeds, every core; the rows are those of `monopod sweep`.
s = monopod.sweep("springy-leg", grid={"robot.K": (1500, 3000, 4), "touchdown_speed": (1.0, 2.6, 5)})
K, v, peak, cls = s["robot.K"], s["touchdown_speed"], s["landing_peak_compression_m"], s["class"]
fig, ax = plt.subplots(figsize=(6, 4))
for k in sorted(set(K)):
    at = K == k
    ax.plot(v[at], 1e3 * peak[at], "o-", label="K = %g N/m" % k)
failed = cls == "failed"  # a later phase failed; a landing that did not complete has no peak (NaN: not drawn)
ax.plot(v[failed], 1e3 * peak[failed], "kx", ms=11, mew=2, label="run failed")
ax.set(xlabel="touchdown speed [m/s]", ylabel="landing peak compression [mm]",
       title="springy leg: %(survived)d survived, %(failed)d failed" % s.counts())
ax.legend()
out = sys.argv[1] if len(sys.argv) > 1 else "parameter_study.png"
fig.savefig(out, dpi=110, bbox_inches="tight")
print("figure:", out)
