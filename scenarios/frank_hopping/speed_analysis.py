#!/usr/bin/env python3
"""Where frank-hopping's forward speed comes from, per hop, from DIR/log.csv and DIR/events.csv.

Usage: speed_analysis.py DIR [--hops N] [--run forward]

Over the last N forward hops (default 20): the hop's average speed (step / period), the CoM's
forward speed in flight (ballistic, constant), the hip's forward speed in flight (what eq. 22
reads) averaged over the flight and at touchdown, eq. (22)'s commanded touchdown angle and the
leg angle reached at touchdown. Model constants are FRANK's Table I (robots/frank/params.hpp).
"""
import argparse
import csv
import math
import sys

mB, ml, d, l1 = 7.59, 0.548, 0.2715, 0.162
m = mB + ml


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--hops", type=int, default=20)
    ap.add_argument("--run", default="forward")
    a = ap.parse_args()
    rows = [r for r in csv.DictReader(open(a.dir + "/log.csv")) if r["run [-]"] == a.run]
    ev = [e for e in csv.DictReader(open(a.dir + "/events.csv")) if e["run [-]"] == a.run]
    td = [e for e in ev if e["name [-]"] == "touchdown"]
    to = [e for e in ev if e["name [-]"] == "takeoff"]
    f = lambda r, k: float(r[k])
    out = []
    for k in range(len(td) - 1):
        t0, t1 = f(td[k], "t [s]"), f(td[k + 1], "t [s]")
        tos = [f(e, "t [s]") for e in to if t0 < f(e, "t [s]") < t1]
        if not tos:
            continue
        tt = tos[0]
        step = f(td[k + 1], "x_after [m]") - f(td[k], "x_after [m]")
        fl = [r for r in rows if tt < f(r, "t [s]") < t1]
        if not fl:
            continue
        def hip_vx(r):
            th, L = f(r, "theta [rad]"), f(r, "L [m]")
            return f(r, "dx [m/s]") + L * math.cos(th) * f(r, "dtheta [rad/s]") + math.sin(th) * f(r, "dL [m/s]")
        def com_vx(r):
            th, ph, L = f(r, "theta [rad]"), f(r, "phi [rad]"), f(r, "L [m]")
            dth, dph, dL = f(r, "dtheta [rad/s]"), f(r, "dphi [rad/s]"), f(r, "dL [m/s]")
            vx = f(r, "dx [m/s]")
            leg = vx + d * math.cos(th) * dth
            body = vx + L * math.cos(th) * dth + math.sin(th) * dL + l1 * math.cos(ph) * dph
            return (ml * leg + mB * body) / m
        hv = sum(hip_vx(r) for r in fl) / len(fl)
        out.append(dict(avg=step / (t1 - t0), com_fl=sum(com_vx(r) for r in fl) / len(fl), hip_fl=hv,
                        hip_td=hip_vx(fl[-1]), cmd=f(fl[-1], "theta_td [rad]"),
                        th_td=f(td[k + 1], "theta_before [rad]"), t_st=tt - t0, t_fl=t1 - tt))
    out = out[-a.hops:]
    if not out:
        sys.exit("no hops")
    mean = lambda k: sum(o[k] for o in out) / len(out)
    deg = 180 / math.pi
    print("hops %d" % len(out))
    sd = math.sqrt(sum((o["avg"] - mean("avg")) ** 2 for o in out) / len(out))
    print("speed (step / period)        %.4f m/s +- %.4f (std over the hops)" % (mean("avg"), sd))
    print("CoM forward speed, flight    %.4f m/s" % mean("com_fl"))
    print("hip forward speed, flight    %.4f m/s (mean over the flight)" % mean("hip_fl"))
    print("hip forward speed, at TD     %.4f m/s" % mean("hip_td"))
    print("eq. (22) command at TD       %.3f deg" % (mean("cmd") * deg))
    print("leg angle at TD              %.3f deg" % (mean("th_td") * deg))
    print("stance / flight time         %.4f / %.4f s" % (mean("t_st"), mean("t_fl")))


if __name__ == "__main__":
    main()
