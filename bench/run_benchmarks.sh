#!/usr/bin/env bash
# One command for the benchmark figures of bench/README.md:
#   bench/run_benchmarks.sh [extra Google Benchmark flags]
# Builds monopod_bench in Release into build/ if needed (BUILD_DIR=... to choose another
# directory), runs it with 10 repetitions in random interleaving (medians are reported;
# the program's own defaults), writes bench/results/latest.json and prints the ratios.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
build="${BUILD_DIR:-$root/build}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
type=$(sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$build/CMakeCache.txt")
if [ "$type" != "Release" ]; then
  echo "run_benchmarks.sh: $build is configured as '$type'; benchmarks need Release." >&2
  echo "  use BUILD_DIR=<another dir>, or reconfigure with -DCMAKE_BUILD_TYPE=Release" >&2
  exit 1
fi
cmake --build "$build" --target monopod_bench -j2
mkdir -p "$here/results"
out="$here/results/latest.json"
"$build/bin/monopod_bench" --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out="$out" --benchmark_out_format=json "$@"
echo
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
# Strip decorations such as "/iterations:1" so that every benchmark is found by its name.
def key(b): return b["run_name"].split("/")[0]
med = {key(b): b for b in data["benchmarks"] if b.get("aggregate_name") == "median"}
cv = {key(b): b for b in data["benchmarks"] if b.get("aggregate_name") == "cv"}
def ns(name):
    b = med.get(name)
    if b is None: return None
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b["real_time"] * scale
def fmt(v): return "n/a" if v is None else (f"{v/1e6:.2f} ms" if v >= 1e6 else f"{v:.1f} ns")
ctx = data["context"]
print(f"machine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz; medians of "
      f"{med and next(iter(med.values())).get('repetitions', '?')} repetitions, random interleaving")
pairs = [("BM_SpringyDipDynamics", "BM_MuJoCoForward", 10),
         ("BM_ClosedLoopStepRK4", "BM_MuJoCoStepRK4", 10),
         ("BM_ClosedLoopStepRK4PlantOnly", "BM_MuJoCoStepRK4PlantOnly", None),
         ("BM_BalanceTick", "BM_BalanceTickDynamicBaseline", 5),
         ("BM_BalanceTickWindow64", "BM_BalanceTickDynamicBaselineWindow64", None)]
print(f"\n{'monopod':32s} {'median':>11s} {'reference':40s} {'median':>11s} {'speed-up':>9s} {'goal':>6s}")
for a, b, goal in pairs:
    ta, tb = ns(a), ns(b)
    r = tb / ta if ta and tb else None
    g = "" if goal is None else (f">={goal}x " + ("ok" if r and r >= goal else "MISS"))
    print(f"{a:32s} {fmt(ta):>11s} {b:40s} {fmt(tb):>11s} {('%.1fx' % r) if r else 'n/a':>9s} {g:>6s}")
print()
for name in ("BM_ScenarioSpringyLeg", "BM_ClosedLoopLanding2s", "BM_ClosedLoopLanding2sZeroOrderHold"):
    b = med.get(name)
    if b is None: continue
    print(f"{name}: real_time_factor {b['real_time_factor']:.1f}x (goal >= 500x: {'ok' if b['real_time_factor'] >= 500 else 'MISS'}), "
          f"wall {fmt(ns(name))}, accepted {b['accepted']:.0f}, rejected {b['rejected']:.0f}, rhs_evals {b['rhs_evals']:.0f}")
print("\nallocations per iteration (median):")
for name, b in sorted(med.items()):
    if "allocs_per_iter" in b:
        c = cv.get(name)
        print(f"  {name:40s} {b['allocs_per_iter']:g}" + (f"   (cv of time {100*c['real_time']:.1f} %)" if c else ""))
PY
