#!/usr/bin/env python3
"""Compares two `monopod run all --out DIR` folders figure by figure.

Usage: compare_runs.py REFERENCE_DIR NEW_DIR
Every scenario folder of REFERENCE_DIR must be in NEW_DIR with the same summary.json (every
field to the last digit, except the measured wall-clock figures: wall_time_s,
real_time_factor, planner_time_*_us) and byte-identical CSV logs (except *_times.csv, the
measured CPU times). Prints one line per scenario; exits 1 on the first difference found in
each file, naming the field or the file.
"""
import json
import os
import re
import sys

MEASURED = re.compile(r"^(wall_time_s|real_time_factor|planner_time_[a-z]+_us)$")


def strip(value):
    if isinstance(value, dict):
        return {k: strip(v) for k, v in value.items() if not MEASURED.match(k)}
    if isinstance(value, list):
        return [strip(v) for v in value]
    return value


def first_difference(a, b, path=""):
    if type(a) is not type(b):
        return "%s: %r vs %r" % (path or "/", a, b)
    if isinstance(a, dict):
        for k in list(a) + [k for k in b if k not in a]:
            if k not in a or k not in b:
                return "%s/%s: only in %s" % (path, k, "the reference" if k in a else "the new run")
            d = first_difference(a[k], b[k], path + "/" + k)
            if d:
                return d
        return None
    if isinstance(a, list):
        if len(a) != len(b):
            return "%s: %d vs %d entries" % (path, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, "%s[%d]" % (path, i))
            if d:
                return d
        return None
    return None if a == b else "%s: %r vs %r" % (path, a, b)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    ref, new = sys.argv[1:]
    failed = 0
    scenarios = sorted(d for d in os.listdir(ref) if os.path.isfile(os.path.join(ref, d, "summary.json")))
    if not scenarios:
        sys.exit("compare_runs: no scenario folder with a summary.json in %s" % ref)
    for s in scenarios:
        problems = []
        files = sorted(f for f in os.listdir(os.path.join(ref, s))
                       if (f.endswith(".csv") and not f.endswith("_times.csv")) or f == "summary.json")
        for f in files:
            pa, pb = os.path.join(ref, s, f), os.path.join(new, s, f)
            if not os.path.isfile(pb):
                problems.append("%s missing" % f)
                continue
            if f.endswith(".json"):
                with open(pa) as fa, open(pb) as fb:
                    d = first_difference(strip(json.load(fa)), strip(json.load(fb)))
                if d:
                    problems.append("summary.json %s" % d)
            else:
                with open(pa, "rb") as fa, open(pb, "rb") as fb:
                    if fa.read() != fb.read():
                        problems.append("%s differs" % f)
        if problems:
            failed += 1
            print("%s: DIFFERS: %s" % (s, "; ".join(problems)))
        else:
            print("%s: identical (summary.json and %d CSV files)" % (s, len(files) - 1))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
