#!/usr/bin/env bash
# Sweep throughput and scaling (bench/README.md, "Sweeps"): each scenario swept over a small
# grid, on 1 and 2 threads and under mpirun on 1 and 2 ranks (--mpi), the same runs each
# time. Prints one markdown row per scenario and mode: runs, wall s (the whole command, start
# to exit, GNU time), runs/s (wall), CPU s (user + sys of the whole process tree) and runs per CPU second (= per core).
# Usage: bash bench/sweep_scaling.sh [MONOPOD] [SCRATCH]   (default build/bin/monopod, /tmp/monopod-sweep-bench)
# MODES="t1 t2 np1 np2" (default), SCENARIOS="damped-oscillator ..." to run fewer.
set -euo pipefail
cli=$(realpath "${1:-build/bin/monopod}")
tmp=${2:-/tmp/monopod-sweep-bench}
mkdir -p "$tmp"
cd "$tmp"  # hosm-landing-map writes landing_map.csv into the working folder even in a sweep
modes=${MODES:-t1 t2 np1 np2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
declare -A grid=(
  [damped-oscillator]="--grid kp=10:100:2000"
  [springy-leg]="--grid robot.K=1990:2010:8"
  [hosm-spring-failure]="--grid touchdown_cx=-0.0005:0.0005:8"
  [hosm-landing-cell]="--grid touchdown_cx=-0.005:0.005:21 --grid touchdown_speed=4.5:5:2 --set stop_at=2 --set rigid=false"
  [hosm-landing-map]="--grid horizon=1.9:2:2 --set cx_steps=3 --set speed_steps=2"
  [frank-hopping]="--grid K_raibert=0.24:0.26:2"
)
# hosm-landing-cell: one cell of the HOSM landing map (docs/maps.md), hosm-spring-failure to t = 2 s.
scenario_of() { [ "$1" = hosm-landing-cell ] && echo hosm-spring-failure || echo "$1"; }
list=${SCENARIOS:-damped-oscillator springy-leg hosm-spring-failure hosm-landing-cell hosm-landing-map frank-hopping}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores; $(date -u '+%F %H:%M UTC')"
echo "| scenario | mode | runs | wall s | runs/s | CPU s | runs per CPU s |"
echo "|---|---|---:|---:|---:|---:|---:|"
for name in $list; do
  s=$(scenario_of "$name")
  for m in $modes; do
    rm -rf "$tmp/$name-$m"
    case $m in
      t*) cmd=("$cli" sweep "$s" ${grid[$name]} --threads "${m#t}" --quiet --out "$tmp/$name-$m") ;;
      np*) cmd=(mpirun --oversubscribe -np "${m#np}" "$cli" sweep "$s" ${grid[$name]} --mpi --quiet --out "$tmp/$name-$m") ;;
    esac
    line=$(/usr/bin/time -f "CPU %U %S %e" "${cmd[@]}" 2>&1 | grep -E "^sweep|^CPU" | tr '\n' ' ')
    runs=$(sed -E 's/.*: ([0-9]+) runs \(.*/\1/' <<<"$line")
    wall=$(awk '{for (i = 1; i <= NF; ++i) if ($i == "CPU") print $(i + 3)}' <<<"$line")
    cpu=$(awk '{for (i = 1; i <= NF; ++i) if ($i == "CPU") print $(i + 1) + $(i + 2)}' <<<"$line")
    awk -v n="$name" -v m="$m" -v r="$runs" -v w="$wall" -v c="$cpu" \
      'BEGIN { printf "| %s | %s | %d | %.2f | %.3g | %.2f | %.3g |\n", n, m, r, w, (w > 0 ? r / w : 0), c, (c > 0 ? r / c : 0) }'
  done
  # The rank count and thread count give the same rows.
  for m in $modes; do
    cmp -s "$tmp/$name-${modes%% *}/runs.csv" "$tmp/$name-$m/runs.csv" ||
      echo "WARNING: $name: runs.csv of $m differs from ${modes%% *}'s (a figure that is not reproducible, e.g. a wall time?)"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
