#!/usr/bin/env bash
# Instruction counts per tick under valgrind's callgrind (deterministic, unlike timings):
# for each path, run the tick driver with K ticks and with 0 ticks, and divide the
# difference by K, so that setup (Tc tables, priming, process start) cancels out.
#   bench/callgrind.sh [BUILD_DIR] [K]        default: build, 2000
# Paths: balance = one BalanceTick (window 2048, 1 kHz); rk4 = one BM_ClosedLoopStepRK4
# step (RK4, dt 1e-4, controller in ControllerEvaluation::continuous); rk4plant = the same step with a
# constant torque (BM_ClosedLoopStepRK4PlantOnly). Set ANNOTATE=1 to also print the
# functions with the most inclusive instructions for the K-tick run.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$here")"
build="${1:-$root/build}"
K="${2:-2000}"
command -v valgrind >/dev/null || { echo "callgrind.sh: valgrind is not installed (apt-get install valgrind)" >&2; exit 1; }
if [ ! -x "$build/bin/monopod_tick_driver" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" --target monopod_tick_driver -j2 >/dev/null
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
count() {  # path ticks -> total instructions (Ir)
  valgrind --tool=callgrind --callgrind-out-file="$out/cg.$1.$2" "$build/bin/monopod_tick_driver" "$1" "$2" \
    >/dev/null 2>"$out/log.$1.$2"
  sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out/cg.$1.$2"
}
printf '%-10s %14s %14s %8s %16s\n' path "Ir(K ticks)" "Ir(0 ticks)" K "Ir per tick"
for path in balance rk4 rk4plant; do
  full=$(count "$path" "$K")
  base=$(count "$path" 0)
  per=$(( (full - base) / K ))
  printf '%-10s %14d %14d %8d %16d\n' "$path" "$full" "$base" "$K" "$per"
  if [ "${ANNOTATE:-0}" = 1 ]; then
    callgrind_annotate --inclusive=yes "$out/cg.$path.$K" 2>/dev/null | sed -n '1,40p' | grep -v '^$' | cut -c1-160
  fi
done
