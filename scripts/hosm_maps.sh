#!/usr/bin/env bash
# The HOSM landing robustness maps (docs/maps.md), made with `monopod sweep`: touchdown CoM
# offset from the foot's vertical (-5..+5 mm, 21 values) by touchdown speed (3..6 m/s, 7
# values), each run the hosm-spring-failure landing until t = 2 s (stop_at, no rigid run),
# one map per spring-force variant, with the area of its survival region.
#
# Usage: bash scripts/hosm_maps.sh [OUT]   (default out/hosm-maps; the PNGs and maps.json go
#        to docs/maps/, or $DOCS). MONOPOD=path/to/monopod (default build/bin/monopod),
#        SWEEP="mpirun -np 4 --oversubscribe" to sweep across ranks (adds --mpi),
#        CHECK=1 to also run hosm-landing-map's own loop over the grid and compare classes.
#
# One line per map below: `map NAME VARIANT [NAME=VALUE ...]`. VARIANT is the summary prefix
# whose fell/faults classify the run (variants.hosm, ...: a new variant of the scenario is a
# new prefix); the NAME=VALUE assignments select what the run does (a scenario parameter,
# e.g. a landing-controller choice) and go to the sweep as --set, its folder named after them. Maps that share their --set values
# share one sweep (a sweep restarted in its folder with the same arguments does nothing).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/hosm-maps}
docs=${DOCS:-docs/maps}
cli=${MONOPOD:-build/bin/monopod}
python=${PYTHON:-/usr/bin/python3}
horizon=2
grid=(--grid touchdown_speed=3:6:7 --grid touchdown_cx=-0.005:0.005:21)
mkdir -p "$out" "$docs"
maps=()

map() {
  local name=$1 variant=$2
  shift 2
  local sets=("$@") key="default"
  [ ${#sets[@]} -gt 0 ] && key=$(printf '%s' "${sets[*]}" | tr -c 'A-Za-z0-9_.=-' '_')
  local dir="$out/sweep-$key"
  local args=()
  for s in "${sets[@]}"; do [ "$s" = --set ] || args+=(--set "$s"); done
  if [ -n "${SWEEP:-}" ]; then
    $SWEEP "$cli" sweep hosm-spring-failure "${grid[@]}" --set stop_at=$horizon --set rigid=false --set survival.enabled=false "${args[@]}" \
      --mpi --out "$dir" --quiet
  else
    "$cli" sweep hosm-spring-failure "${grid[@]}" --set stop_at=$horizon --set rigid=false --set survival.enabled=false "${args[@]}" \
      --out "$dir" --quiet
  fi
  "$python" scripts/sweep_map.py "$dir" --x touchdown_cx --y touchdown_speed --variant "$variant" \
    --figure fell_time_s --x-scale 1000 --x-label "touchdown CoM offset [mm]" --y-label "touchdown speed [m/s]" \
    --title "HOSM landing map, $name (up at t = $horizon s: survived)" \
    --png "$docs/$name.png" --json "$out/$name.json"
  maps+=("$name")
  if [ "${CHECK:-0}" = 1 ] && [ ${#sets[@]} -eq 0 ]; then
    if [ ! -f "$out/landing-map/landing_map.csv" ]; then
      mkdir -p "$out/landing-map"
      "$cli" run hosm-landing-map --out "$out/landing-map" --quiet --set horizon=$horizon
    fi
    "$python" scripts/landing_map_check.py "$out/landing-map" "$dir"
  fi
}

map hosm     variants.hosm
map unbroken variants.unbroken
map measured variants.measured
map hosm-takeoff variants.hosm landing_law=takeoff_stance_effort
map hosm-spring-damping variants.hosm landing_law=takeoff_spring_damping

# Every map's counts and survival area in one file.
"$python" - "$out" "$docs/maps.json" "${maps[@]}" <<'EOF'
import json, sys
out, dest, names = sys.argv[1], sys.argv[2], sys.argv[3:]
maps = {n: json.load(open("%s/%s.json" % (out, n))) for n in names}
json.dump(maps, open(dest, "w"), indent=2)
for n, m in maps.items():
    print("%-10s survived %3d  fell %3d  failed %3d  of %d;  survived area %.4g %s"
          % (n, m["survived"], m["fell"], m["failed"], m["runs"], m["survived_area"], m["area_unit"]))
EOF
