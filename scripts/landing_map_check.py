#!/usr/bin/env python3
"""Checks that a `monopod sweep hosm-spring-failure` over touchdown_cx and touchdown_speed
gives, cell by cell and variant by variant, the classes of `monopod run hosm-landing-map`'s
own loop over the same grid: survived where the map says up, and the same fall times.

Usage: landing_map_check.py MAP_DIR SWEEP_DIR
(MAP_DIR/landing_map.csv from hosm-landing-map, SWEEP_DIR/runs.csv from the sweep, run with
--set stop_at=HORIZON --set rigid=false --set survival.enabled=false). Exit 0 when every cell agrees, 1 otherwise.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_map import classify  # noqa: E402


def main(map_dir, sweep_dir):
    with open(os.path.join(map_dir, "landing_map.csv"), newline="") as f:
        # Columns by name, the unit dropped ("cx [m]" is "cx").
        cells = [{k.split(" [")[0]: v for k, v in r.items()} for r in csv.DictReader(f)]
    with open(os.path.join(sweep_dir, "runs.csv"), newline="") as f:
        runs = list(csv.DictReader(f))
    # The paper's law's columns (law_*: the map's second landing law, not swept here).
    variants = [k[:-3] for k in cells[0] if k.endswith("_up") and not k.startswith("law_")]
    if len(cells) != len(runs):
        print("landing map has %d cells, the sweep %d runs" % (len(cells), len(runs)))
        return 1

    def same(a, b):
        return math.isclose(a, b, rel_tol=1e-7, abs_tol=1e-9)

    bad = 0
    for c in cells:
        cx, v = float(c["cx"]), float(c["speed"])
        match = [r for r in runs if same(float(r["touchdown_cx"]), cx) and same(float(r["touchdown_speed"]), v)]
        if len(match) != 1:
            print("cell cx = %g m, speed = %g m/s: %d sweep runs" % (cx, v, len(match)))
            bad += 1
            continue
        r = match[0]
        for name in variants:
            up = c[name + "_up"] == "1"
            cls = classify(r, "variants." + name)
            t_map, t_sweep = c[name + "_fell"], r["variants.%s.fell_time_s" % name]
            times_agree = (t_map == "") == (t_sweep == "") and (
                t_map == "" or same(float(t_map), float(t_sweep)))
            if up != (cls == "survived") or not times_agree:
                print("cell cx = %g m, speed = %g m/s, %s: landing map up = %d fell at %s s; sweep %s fell at %s s"
                      % (cx, v, name, up, t_map or "-", cls, t_sweep or "-"))
                bad += 1
    total = len(cells) * len(variants)
    print("%d cells x %d variants (%s): %d agree, %d differ" % (len(cells), len(variants), ", ".join(variants),
                                                               total - bad, bad))
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: landing_map_check.py MAP_DIR SWEEP_DIR")
    sys.exit(main(sys.argv[1], sys.argv[2]))
