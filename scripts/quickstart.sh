#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs every scenario into out/NAME/
# (log.csv, summary.json, PNG figures and report.html). Usage: bash scripts/quickstart.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
bash scripts/build.sh "$build"
for scenario in $("$build/bin/monopod" list | awk '/^[^ ]/ {print $1}'); do
  echo "== monopod run $scenario --out out/$scenario"
  "$build/bin/monopod" run "$scenario" --out "out/$scenario"
  if [ -f "scenarios/plots/$scenario.py" ]; then
    /usr/bin/python3 "scenarios/plots/$scenario.py" "out/$scenario"
  fi
  /usr/bin/python3 scenarios/plots/report.py "out/$scenario"
done
echo "results in out/"
