#!/usr/bin/env bash
# One command for the benchmark figures of bench/README.md:
#   bench/run_benchmarks.sh [extra Google Benchmark flags]
# Builds monopod_bench in Release into build/ if needed (BUILD_DIR=... to choose another
# directory; SKIP_BUILD=1 to run the binary as it is), runs it with 10 repetitions in random interleaving (medians are reported;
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
[ "${SKIP_BUILD:-0}" = 1 ] || cmake --build "$build" --target monopod_bench -j2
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
def ns(name, field="real_time"):
    b = med.get(name)
    if b is None: return None
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b["time_unit"]]
    return b[field] * scale
def fmt(v): return "n/a" if v is None else (f"{v/1e6:.2f} ms" if v >= 1e6 else f"{v:.1f} ns")
ctx = data["context"]
print(f"machine: {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz; medians of "
      f"{med and next(iter(med.values())).get('repetitions', '?')} repetitions, random interleaving")
print("On a shared machine read the CPU-time ratios: wall time includes waiting for a core.")
pairs = [("BM_SpringyDipDynamics", "BM_MuJoCoForward", 25),
         ("BM_SpringyDipForwardDynamics", "BM_MuJoCoForward", None),
         ("BM_ClosedLoopStepRK4", "BM_MuJoCoStepRK4", 5),
         ("BM_ClosedLoopStepRK4PlantOnly", "BM_MuJoCoStepRK4PlantOnly", None),
         ("BM_BalanceTick", "BM_BalanceTickDynamicBaseline", None),
         ("BM_BalanceTickWindow64", "BM_BalanceTickDynamicBaselineWindow64", None)]
print(f"\n{'monopod':30s} {'CPU':>10s} {'wall':>10s} {'reference':38s} {'CPU':>10s} {'wall':>10s} "
      f"{'CPU ratio':>9s} {'wall ratio':>10s} {'goal':>10s}")
for a, b, goal in pairs:
    ca, cb, wa, wb = ns(a, "cpu_time"), ns(b, "cpu_time"), ns(a), ns(b)
    r = cb / ca if ca and cb else None
    rw = wb / wa if wa and wb else None
    g = "" if goal is None else (f">={goal}x " + ("ok" if r and r >= goal else "MISS"))
    print(f"{a:30s} {fmt(ca):>10s} {fmt(wa):>10s} {b:38s} {fmt(cb):>10s} {fmt(wb):>10s} "
          f"{('%.1fx' % r) if r else 'n/a':>9s} {('%.1fx' % rw) if rw else 'n/a':>10s} {g:>10s}")
t = ns("BM_BalanceTick", "cpu_time")
if t is not None:
    print(f"\nBM_BalanceTick (window 2048): {fmt(t)} CPU (goal <= 200 ns: {'ok' if t <= 200 else 'MISS'})")
print()
for name in ("BM_ScenarioSpringyLeg", "BM_ClosedLoopLanding2s", "BM_ClosedLoopLanding2sZeroOrderHold"):
    b = med.get(name)
    if b is None: continue
    goal = 1000 if name == "BM_ScenarioSpringyLeg" else None
    print(f"{name}: real_time_factor {b['real_time_factor']:.1f}x (simulated s per CPU s"
          + (f"; goal >= {goal}x: {'ok' if b['real_time_factor'] >= goal else 'MISS'}" if goal else "") + "), "
          f"CPU {fmt(ns(name, 'cpu_time'))}, wall {fmt(ns(name))}, accepted {b['accepted']:.0f}, "
          f"rejected {b['rejected']:.0f}, rhs_evals {b['rhs_evals']:.0f}")
print("\nallocations per iteration (median):")
for name, b in sorted(med.items()):
    if "allocs_per_iter" in b:
        c = cv.get(name)
        print(f"  {name:40s} {b['allocs_per_iter']:g}" + (f"   (cv of time {100*c['real_time']:.1f} %)" if c else ""))
PY
